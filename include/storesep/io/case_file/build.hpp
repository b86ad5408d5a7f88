#pragma once
/// @file
/// From a `case_spec` to the pieces a simulator is made of: mass properties, flight condition,
/// carriage state, the aero model and the ejector (held type-erased, `io/erased_policy.hpp`, so
/// that a runner compiles one simulator per integrator × controller pair only), the constraint
/// and the run options. Integrators and controllers are made by `make_integrator<I>` and
/// `make_controller<C>` where the concrete types are known (`run_with.hpp`).
///
/// `load_case_file` = parse + build: every check of the case (the JSON, the ranges, and the
/// library constructors' own checks: inertia tensor, flight condition, tables, pistons,
/// controller settings) is done when it returns, before anything is run or written.

#include <filesystem>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "storesep/core/config.hpp"
#include "storesep/constraints/dof_hold.hpp"
#include "storesep/core/state.hpp"
#include "storesep/dynamics/mass_properties.hpp"
#include "storesep/environment/flight_condition.hpp"
#include "storesep/io/case_file/case_spec.hpp"
#include "storesep/io/case_file/parse.hpp"
#include "storesep/io/erased_policy.hpp"
#include "storesep/io/case_file/controller_list.hpp"
#include "storesep/simulator/policies.hpp"
#include "storesep/simulator/run_options.hpp"

namespace storesep::io::case_file {

/// Everything but the integrator and the controller, built and validated.
struct case_setup {
  mass_properties<double> store;
  flight_condition<double> flight;
  rigid_body_state<double> carriage;  ///< at W's origin, at rest in W
  any_aero_model<double> aero;
  any_ejector<double> ejector;
  constraints::dof_hold<double> constraint;
  run_options options;
  integrator_spec integrator;
  std::optional<controller_spec> step_controller;  ///< none with a self-controlled integrator
  /// Warnings about the model's validity (the critical-Mach check), for stderr and the summary.
  std::vector<std::string> warnings{};
  /// How the aero model was built (slender body: its flowfield), empty for the others.
  std::string aero_description{};
  std::optional<double> critical_mach{};  ///< the configuration's estimate, aircraft flowfields
};

namespace detail {

template <class>
inline constexpr bool always_false = false;
}  // namespace detail

/// Mass properties with the nose as reference point (`cg_from_reference_B` = (−x_cg, 0, 0)).
/// @throws invalid_input ("store.inertia") for a tensor that is not positive definite or, unless
///         `mathematical_body`, violates the triangle inequality.
STORESEP_DECL mass_properties<double> build_store(const store_spec& s);

/// @throws invalid_input naming "flight.<field>" (the case's keys).
STORESEP_DECL flight_condition<double> build_flight(const flight_spec& f);

STORESEP_DECL flight_condition<double> build_flight_condition(const flight_spec& f);

/// The store at carriage: at W's origin, at rest, attitude q_WB = C_WA(α, β) q_AB(ψ, θ, φ) with
/// the aircraft's incidence and sideslip (aero/flowfield/aircraft_axes.hpp).
STORESEP_DECL rigid_body_state<double> build_carriage(const carriage_spec& c, const flight_spec& f);

/// @throws invalid_input naming "ejector.…" (pistons, force curves, the prescribed table) by
///         the case file's keys.
STORESEP_DECL any_ejector<double> build_ejector(const ejector_spec& e);

STORESEP_DECL any_ejector<double> build_ejector_policy(const ejector_spec& e);

/// What building an aero model produced: the model, and for the slender body what its
/// flowfield's setup found (aero_list.hpp descriptors' `build`).
struct aero_build {
  any_aero_model<double> aero;
  std::vector<std::string> warnings{};       ///< e.g. the critical-Mach warning
  std::optional<double> critical_mach{};     ///< the configuration's estimate (aircraft flowfields)
  std::string description{};                 ///< how it was built (slender body), empty for the others
};

/// The case's aero model, by its entry of `aero_list`, at the built flight condition.
/// @throws invalid_input naming "aero.…" (tables, derivatives, reference geometry, flowfield).
STORESEP_DECL aero_build build_aero(const case_spec& c, const flight_condition<double>& fc);

STORESEP_DECL constraints::dof_hold<double> build_constraint(const std::optional<constraint_spec>& c);

/// @throws invalid_input naming "termination.…".
STORESEP_DECL run_options build_options(const termination_spec& t);

/// The integrator of type I from its spec (a self-controlled one from its settings).
template <class I>
I make_integrator(const integrator_spec& s) {
  if constexpr (SelfControlled<I>)
    return I(s.self_control.value_or(self_control_settings{}));
  else
    return I{};
}

/// The controller of type C from its settings (C = void: a self-controlled integrator's
/// nothing). The registry files the runner under C's name, so the spec holds C's settings.
/// @throws invalid_input naming "step_controller.…" for settings the controller rejects.
template <class C>
auto make_controller(const std::optional<controller_spec>& s) {
  if constexpr (std::is_void_v<C>)
    return storesep::detail::no_step_controller{};
  else
    return C(std::get<typename C::settings_type>(s.value()));
}

/// Constructs the controller the spec names once, so that its own checks run at load time.
STORESEP_DECL void validate_controller(const std::optional<controller_spec>& s);

/// The store clear of the aircraft's surfaces at its starting pose too: the initial-separation
/// form starts it displaced from carriage (Pylon axes = the store's axes at carriage, report
/// 003 appendix G), which must not put it into the pylon or the wing.
/// @throws invalid_input naming "ejector.offset".
STORESEP_DECL void check_starting_clearance(const case_spec& c);

/// Builds (and so validates) every piece of a parsed case.
/// @throws invalid_input naming the key path of the offending field.
STORESEP_DECL case_setup build_case(const case_spec& c);

/// A case read, checked and built.
struct loaded_case {
  std::filesystem::path file;
  case_spec spec;
  case_setup setup;
};

/// parse + build: when this returns, the whole case has been checked.
/// @throws invalid_input naming the key path of the first bad or missing field (or the file).
STORESEP_DECL loaded_case load_case_file(const std::filesystem::path& file);

}  // namespace storesep::io::case_file

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/io/case_file/impl/build.ipp"
#  include "storesep/io/case_file/impl/build_synthesis.ipp"
#endif
