#pragma once
/// @file
/// Aero model "full_potential" of a case file: the store's loads from report 000's coupled
/// full-potential method (aero/full_potential/full_potential_aero.hpp): the store and the aircraft
/// paneled and solved together at every pose with the field's nonlinear volume sources, the loop
/// warm-started from the carriage solution, the surface pressure integrated over the store's
/// panels about the CG, plus the axial force from `"CA"`. The panel keys are the model "panel"'s
/// (`panel_solver_spec`, aero/panel.hpp), the field's the `"full_potential"` block of the
/// slender-body flowfield (`full_potential_spec`, aero/slender_body.hpp: one listing), and the
/// store-path keys of the default box the grid's. Wrap it in the held aero step (the case's
/// `"step"`, aero/held_aero_step.hpp) as the panel model: a query costs a coupled solve. Built by
/// impl/build_full_potential.ipp.
///
/// JSON:
///   "aero": {"model": "full_potential", "CA": 0.135,
///            "paneling": {...}, "far_field_factor": 5, "cp": "isentropic", "threads": 0,
///            "drop_distance": 1.0, "lateral_half_width": 0.3, "aft_drift": 0.5,
///            "full_potential": {"box": {...}, "margin": 1.0, "spacing": 0.25, "max_cells": 1e6,
///                               "bias": {...}, "nonlinear": true, "relaxation": 0.6,
///                               "max_outer_iterations": 30, "load_tolerance": 1e-4,
///                               "unconverged": "error"},
///            "step": 0.005}
/// every key but "CA" optional. The default box: the bounding box in the solver frame of the
/// aircraft's panels and of the store path's box (drop_distance, lateral_half_width, aft_drift,
/// as the grid flowfield), padded by full_potential.margin. `load_tolerance` is on the store's
/// loads here; `unconverged` applies to the carriage solve and to every query.
/// Refused before any work, besides each key's range (H25, tests/case_file/hostile_fp_inputs_test.cpp
/// "[hostile_fp]"): a given `box` whose upper corner is not above its lower one in every
/// coordinate, or that does not hold the store at carriage (its nose and base on the axis); a
/// `spacing` above the store's length (such cells resolve nothing of its flow: a 30 km cell ran,
/// its carriage max local Mach the freestream's); drop_distance, lateral_half_width, aft_drift and
/// full_potential.margin above 100 m. A query whose loop fails mid-run ends the run as a failure
/// with its files written, marked partial (io/output/run_case.hpp).

#include <iosfwd>
#include <optional>

#include "storesep/io/case_file/aero/panel.hpp"
#include "storesep/io/case_file/aero/shared.hpp"
#include "storesep/io/case_file/aero/slender_body.hpp"

namespace storesep::io::case_file {

struct full_potential_aero_spec {
  double axial_force_coefficient = 0;  ///< CA
  panel_solver_spec solver{};
  panel_cp_rule cp = panel_cp_rule::isentropic;
  double drop_distance = 1.0, lateral_half_width = 0.3, aft_drift = 0.5;  ///< the default box's store path [m]
  std::optional<full_potential_spec> full_potential{};
  bool operator==(const full_potential_aero_spec&) const = default;
  full_potential_spec full_potential_settings() const { return full_potential.value_or(full_potential_spec{}); }

  template <class Archive>
  void serialize(Archive& a) {
    using schema::dimension;
    a.required("CA", axial_force_coefficient, dimension::dimensionless, schema::finite,
               "the axial-force coefficient CA (the one aerodynamic input, as report 002), finite");
    solver.serialize(a);  // the panel model's keys at the model's own level
    a.choice("cp", cp, {{"isentropic", panel_cp_rule::isentropic}, {"linear", panel_cp_rule::linear}});
    // The default box's store path: at most 100 m each (a store-separation distance; beyond it a
    // slip of units, which would otherwise surface as a cell-count refusal of "spacing").
    const auto path_length = [](bool zero_ok) {
      return [zero_ok](double v) { return std::isfinite(v) && (zero_ok ? v >= 0.0 : v > 0.0) && v <= 100.0; };
    };
    a.optional("drop_distance", drop_distance, dimension::length, path_length(false), "a drop distance > 0 and <= 100 m");
    a.optional("lateral_half_width", lateral_half_width, dimension::length, path_length(true),
               "a half-width >= 0 and <= 100 m");
    a.optional("aft_drift", aft_drift, dimension::length, path_length(true), "an aft drift >= 0 and <= 100 m");
    a.maybe_object("full_potential", full_potential,
                   "an object of full-potential settings {\"box\", \"spacing\", \"bias\", \"relaxation\", ...}");
  }
};

struct full_potential_model {
  using settings_type = full_potential_aero_spec;
  STORESEP_DECL static aero_build build(const settings_type& s, const case_spec& c, const flight_condition<double>& fc);
  /// The store's geometry, the aircraft and the carriage CG.
  STORESEP_DECL static void check(const settings_type& s, const case_spec& c);
  /// ", CA ..." on the summary line.
  STORESEP_DECL static void describe(std::ostream& out, const settings_type& s);
};

}  // namespace storesep::io::case_file
