#pragma once
/// @file
/// Boost.Odeint steppers as storesep integrators (STYLE section 5).
///
/// This is the only file of storesep that includes Boost.Odeint and odeint's Eigen adapter
/// (`external/eigen/eigen.hpp` adds operators to namespace Eigen), and the umbrella header
/// `storesep.hpp` does not include it: include it on purpose.
///
/// odeint sees the flat 13-vector `flat_state<S>` (`core/state.hpp`, offsets in
/// `state_layout`) with `vector_space_algebra`, and a right-hand side of odeint's System shape
/// `rhs(x, dxdt, t)` built from the composed system's `rate(t, x)`. As in
/// `explicit_runge_kutta.hpp`, the loads are evaluated at a unit-normalised copy of the stage
/// attitude while the attitude rate ½ q ⊗ (0, ω_B) uses the stage quaternion as it is (flat
/// chart), and the quaternion is renormalised after every step. storesep owns the loop: the
/// adapter calls `do_step`/`try_step` directly, never `integrate_*`.
///
/// `odeint_stepper<Stepper>` dispatches on `Stepper::stepper_category`:
///
/// | odeint category                     | example                       | storesep category, traits | one attempt |
/// |-------------------------------------|-------------------------------|-----------------|-----------------------|
/// | `stepper_tag`                       | `runge_kutta4`                | stepper         | `step`: `do_step`, exactly dt |
/// | `explicit_error_stepper_tag`        | `runge_kutta_cash_karp54`     | stepper, `has_error_estimate` | `step`: `do_step` with xerr, exactly dt |
/// | `explicit_error_stepper_fsal_tag`   | `runge_kutta_dopri5`          | stepper, `has_error_estimate` | ditto, the last derivative reused (FSAL) |
/// | `explicit_controlled_stepper_tag`, `..._fsal_tag` | `make_controlled(abs, rel, stepper)` | self-controlled | `try_step`: one odeint `try_step`, accepted or not, next dt |
/// | `dense_output_stepper_tag`          | `make_dense_output(abs, rel, dopri5)` | self-controlled | `try_step`: `do_step` when needed, at most dt, `interpolate(t)` |
///
/// Error steppers report the 13-vector error as a `state_error<S>` (the attitude part as a
/// rotation vector, `flat_quaternion_chart::error_angle`) for `stepping::error_controlled`.
/// Controlled and dense-output steppers are self-controlled integrators
/// (`self_controlled_stepper_tag`, integrators/concepts.hpp): the engine accepts what odeint
/// accepted and tries odeint's next step, and the policy set has no step controller
/// (`using step_controller = void;`). They take `self_control_settings` (odeint's tolerances
/// and the first step).
///
/// Restarts from a different state. The engine restarts steps from states the stepper did not
/// produce: after a rejection (it restores its copy of the integrator), at an event (the
/// policies may change the state, and the engine calls `reset()`), from a restart file. odeint's
/// FSAL steppers keep the derivative at the end of the last step; the adapter therefore never
/// uses odeint's internal FSAL memory and passes the start derivative explicitly
/// (`do_step(sys, in, dxdt_in, t, out, dxdt_out, dt, xerr)`). It remembers the derivative at the
/// end of its last step, keyed by (t, x) after renormalisation, and reuses it only when the next
/// step starts from exactly that (t, x) bit for bit; otherwise it evaluates the derivative anew.
/// After renormalising q by its norm n, the remembered derivative is the one at the normalised
/// state: loads see a normalised copy anyway, and ½ (q/n) ⊗ ω = (½ q ⊗ ω)/n, so only the
/// attitude rate is divided by n. The memory is written to restart files (`serialize_state`),
/// so a continued run is bit-identical to one that never stopped, and cleared by `reset()`.
///
/// Dense output and the end time. A dense-output stepper chooses its own internal steps and may
/// step past the time the engine asked for (the end time, `run_options::max_step`, an event).
/// `try_step(sys, x, t, dt)` treats dt as an upper bound: it returns the state at
/// min(t + dt, t_internal) and keeps the internal step, so the next call continues from it by
/// interpolation without new derivative evaluations, and `interpolate(τ)` (odeint's
/// `calc_state`) gives the state anywhere in the last internal step (the engine locates events
/// with it). The engine lands on the end time because it asks for at most end − t (and counts
/// a step as landing there only when `dt_taken` reaches it): the state there is interpolated (to the interpolant's order, 4 for Dormand–Prince) and the internal
/// stepper's look-ahead past the end is never used. A `step` from a state other than the one it
/// last returned (an event, `reset()`, a restart) re-initialises the stepper there. Internal
/// states are not renormalised (odeint keeps them private), but every state handed out is.
/// For a given step sequence that yields the same unit quaternions as renormalising every
/// step: the equations are homogeneous of degree one in q (loads see q/|q|, q̇ = ½ q ⊗ ω), and
/// so is every Runge–Kutta stage; only odeint's error norm sees |q|, which stays within the
/// accumulated local errors of 1. A restart file does not hold odeint's dense-output state: a
/// continued run re-initialises the dense stepper at the restart point (correct to the
/// tolerance, not bit-identical to an uninterrupted run).
///
/// Value semantics: the engine copies the integrator before each attempt and restores it on
/// rejection, so the adapter holds its odeint stepper by value (odeint steppers are copyable).
/// Scalars: `double` (what the tests cover); odeint's algebra and error checker are not written
/// for dual numbers.

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

#include <boost/numeric/odeint/algebra/vector_space_algebra.hpp>
#include <boost/numeric/odeint/integrate/integrate_const.hpp>
#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/controlled_step_result.hpp>
#include <boost/numeric/odeint/stepper/dense_output_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/generation/generation_controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/generation/generation_dense_output_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/generation/generation_runge_kutta_cash_karp54.hpp>
#include <boost/numeric/odeint/stepper/generation/generation_runge_kutta_dopri5.hpp>
#include <boost/numeric/odeint/stepper/generation/make_controlled.hpp>
#include <boost/numeric/odeint/stepper/generation/make_dense_output.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_cash_karp54.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>
#include <boost/numeric/odeint/stepper/stepper_categories.hpp>
#include <boost/numeric/odeint/util/odeint_error.hpp>
// odeint's Eigen adapter specialises templates of the headers above: it comes last.
#include <boost/numeric/odeint/external/eigen/eigen.hpp>

#include "storesep/core/error.hpp"
#include "storesep/core/state.hpp"
#include "storesep/integrators/attitude_chart.hpp"
#include "storesep/integrators/concepts.hpp"

// odeint's steppers hold scratch states that Eigen leaves uninitialised until the first step
// writes them. Copying such a stepper (the engine copies the integrator before every attempt)
// is harmless, but GCC's middle end warns wherever the copy is inlined; these two macros
// silence exactly that around the copies made here.
#if defined(__GNUC__) && !defined(__clang__)
#define STORESEP_ODEINT_COPIES_SCRATCH_BEGIN                      \
  _Pragma("GCC diagnostic push")                                  \
  _Pragma("GCC diagnostic ignored \"-Wuninitialized\"")          \
  _Pragma("GCC diagnostic ignored \"-Wmaybe-uninitialized\"")
#define STORESEP_ODEINT_COPIES_SCRATCH_END _Pragma("GCC diagnostic pop")
#else
#define STORESEP_ODEINT_COPIES_SCRATCH_BEGIN
#define STORESEP_ODEINT_COPIES_SCRATCH_END
#endif

namespace storesep::integrators {

namespace odeint = boost::numeric::odeint;

/// A storesep system as odeint's System: `rhs(x, dxdt, t)` on the flat 13-vector, loads at the
/// normalised attitude, q̇ = ½ q ⊗ (0, ω_B) at the quaternion as given (flat chart). odeint
/// passes systems by value, so this holds a pointer: the system must outlive it.
template <class Scalar, class System>
struct odeint_rhs {
  System* system;

  void operator()(const flat_state<Scalar>& x, flat_state<Scalar>& dxdt, const Scalar& t) const {
    rigid_body_state<Scalar> s = from_flat(x);
    const quaternion<Scalar> q_stage = s.q_WB;
    s.q_WB.normalize();                                  // loads at a unit attitude
    dxdt = to_flat_rate(q_stage, system->rate(t, s));    // q̇ = ½ q_stage ⊗ ω (flat chart)
  }
};

/// The right-hand side of a storesep system (e.g. `simulator::make_system()`) for odeint's own
/// functions, e.g. `odeint::integrate_const(stepper, make_odeint_rhs<double>(sys), x, t0, t1, dt)`
/// (no renormalisation between steps there: a baseline, not a storesep run).
template <class Scalar, class System>
odeint_rhs<Scalar, System> make_odeint_rhs(System& sys) {
  return {&sys};
}

namespace detail {

enum class odeint_kind { plain, error, error_fsal, controlled, controlled_fsal, dense };

template <class Stepper>
constexpr odeint_kind odeint_kind_of() {
  using category = typename Stepper::stepper_category;
  if constexpr (std::is_same_v<category, odeint::explicit_error_stepper_fsal_tag>)
    return odeint_kind::error_fsal;
  else if constexpr (std::is_base_of_v<odeint::error_stepper_tag, category>)
    return odeint_kind::error;
  else if constexpr (std::is_same_v<category, odeint::stepper_tag>)
    return odeint_kind::plain;
  else if constexpr (std::is_same_v<category, odeint::explicit_controlled_stepper_fsal_tag>)
    return odeint_kind::controlled_fsal;
  else if constexpr (std::is_base_of_v<odeint::controlled_stepper_tag, category>)
    return odeint_kind::controlled;
  else {
    static_assert(std::is_same_v<category, odeint::dense_output_stepper_tag>,
                  "odeint_stepper: the stepper_category is not one of odeint's stepper, error "
                  "stepper, controlled stepper or dense-output stepper tags");
    return odeint_kind::dense;
  }
}

/// Order of the propagated solution of a one-step method.
template <class Method>
constexpr int odeint_method_order() {
  if constexpr (requires { Method::stepper_order_value; })
    return Method::stepper_order_value;
  else
    return Method::order_value;
}

template <class Stepper, odeint_kind Kind = odeint_kind_of<Stepper>()>
constexpr int odeint_order() {
  if constexpr (Kind == odeint_kind::plain || Kind == odeint_kind::error ||
                Kind == odeint_kind::error_fsal)
    return odeint_method_order<Stepper>();
  else
    return odeint_method_order<typename Stepper::stepper_type>();  // controlled, dense
}

/// Formats a flat state for error messages (state_layout order).
template <class Scalar>
std::string flat_text(const flat_state<Scalar>& x) {
  std::string s = "[";
  for (int i = 0; i < state_layout::size; ++i) {
    if (i > 0) s += ' ';
    s += storesep::detail::to_text(value_of(x(i)));
  }
  s += ']';
  return s;
}

}  // namespace detail

/// A Boost.Odeint stepper as a storesep `Integrator` (see the file comment for the kinds).
///
/// @tparam Stepper an odeint stepper on `flat_state<S>` with `vector_space_algebra`, e.g.
///         `odeint::runge_kutta_dopri5<flat_state<double>, double, flat_state<double>, double,
///         odeint::vector_space_algebra>`, or a `controlled_runge_kutta` / `dense_output_runge_kutta`
///         of one (what `make_controlled` / `make_dense_output` return).
///
/// | member                      | kinds             | meaning |
/// |-----------------------------|-------------------|---------|
/// | `order`                     | all               | order of the propagated solution (the underlying method's for controlled / dense) |
/// | `step(sys, x, t, dt)`       | plain, error      | one attempt of exactly dt |
/// | `initial_step()`, `try_step(sys, x, t, dt)` | controlled, dense | the first step; one self-controlled attempt (see the file comment) |
/// | `step_exact(sys, x, t, dt)` | controlled        | exactly dt with the underlying stepper, no error control (event location) |
/// | `interpolate(t)`            | dense             | state at t in the last internal step [t_prev, t_now] |
/// | `reset()`                   | all               | forget the remembered derivative / dense-output state |
/// | `serialize_state(ar)`       | all but dense     | restart files |
///
/// Class invariant: the remembered derivative, when valid, is the derivative of the system at
/// the remembered (t, x), with x's quaternion of unit norm.
template <class Stepper>
class odeint_stepper {
  using S = typename Stepper::value_type;

 public:
  using policy_kind = integrator_tag;
  using stepper_type = Stepper;
  using scalar_type = S;
  using state_type = flat_state<scalar_type>;
  static_assert(std::is_same_v<typename Stepper::state_type, state_type>,
                "odeint_stepper: the odeint stepper's state_type must be storesep::flat_state<S> "
                "(Eigen::Matrix<S, 13, 1>)");

  static constexpr detail::odeint_kind kind = detail::odeint_kind_of<Stepper>();
  static constexpr bool is_controlled =
      kind == detail::odeint_kind::controlled || kind == detail::odeint_kind::controlled_fsal;
  static constexpr bool is_dense = kind == detail::odeint_kind::dense;
  static constexpr bool is_fsal =
      kind == detail::odeint_kind::error_fsal || kind == detail::odeint_kind::controlled_fsal;

  static constexpr int order = detail::odeint_order<Stepper>();
  static constexpr bool has_error_estimate =
      kind == detail::odeint_kind::error || kind == detail::odeint_kind::error_fsal;
  /// Controlled and dense-output steppers control their own step (integrators/concepts.hpp).
  using stepper_category =
      std::conditional_t<is_controlled || is_dense, self_controlled_stepper_tag, storesep::stepper_tag>;
  using settings_type = self_control_settings;

  /// A default-constructed stepper (odeint's default tolerances, 1e-6 absolute and relative,
  /// for controlled and dense-output steppers; first step 1e-4 s).
  odeint_stepper() = default;

  // Copyable: the engine copies the integrator before each attempt to restore it on rejection.
  STORESEP_ODEINT_COPIES_SCRATCH_BEGIN
  odeint_stepper(const odeint_stepper&) = default;
  odeint_stepper(odeint_stepper&&) = default;
  odeint_stepper& operator=(const odeint_stepper&) = default;
  odeint_stepper& operator=(odeint_stepper&&) = default;
  STORESEP_ODEINT_COPIES_SCRATCH_END

  /// Wraps a configured stepper, e.g. `make_controlled(abs, rel, stepper)`.
  explicit odeint_stepper(Stepper stepper) : stepper_(std::move(stepper)) {}

  /// Controlled or dense-output stepper with odeint's error checker: a step is accepted when
  /// |err_i| ≤ abs + rel (|x_i| + dt |ẋ_i|) for every component of the flat state (units of
  /// each component: m, m/s, 1 for the quaternion, rad/s).
  /// @throws invalid_input unless both tolerances are finite and > 0.
  /// @param initial_dt  the first step tried [s]
  /// @throws invalid_input unless both tolerances and the first step are finite and > 0.
  odeint_stepper(double absolute_tolerance, double relative_tolerance, double initial_dt = 1e-4)
    requires(is_controlled || is_dense)
      : stepper_(make(absolute_tolerance, relative_tolerance)), initial_dt_(initial_dt) {
    require(std::isfinite(initial_dt) && initial_dt > 0.0, "integrator.initial_dt", initial_dt,
            "a step > 0 s");
  }
  /// From the case-file settings (`self_control_settings`).
  explicit odeint_stepper(const self_control_settings& s)
    requires(is_controlled || is_dense)
      : odeint_stepper(s.tolerance.absolute, s.tolerance.relative, s.initial_dt) {}

  void reset() {
    known_ = false;
    started_ = false;
  }

  /// One attempt of exactly dt (plain and error steppers).
  template <class System>
  step_outcome<S> step(System& sys, const rigid_body_state<S>& x, const S& t, const S& dt)
    requires(!is_controlled && !is_dense)
  {
    return fixed_step(stepper_, sys, x, t, dt);
  }

  /// The first step tried [s] (self-controlled).
  S initial_step() const
    requires(is_controlled || is_dense)
  {
    return S(initial_dt_);
  }

  /// One attempt of at most dt, judged by odeint (self-controlled: controlled, dense output).
  template <class System>
  controlled_step_outcome<S> try_step(System& sys, const rigid_body_state<S>& x, const S& t, const S& dt)
    requires(is_controlled || is_dense)
  {
    if constexpr (is_dense)
      return dense_step(sys, x, t, dt);
    else
      return controlled_step(sys, x, t, dt);
  }

  /// Exactly dt with the underlying error stepper, without error control: the engine uses it
  /// to re-take a shortened step that ends on an event.
  template <class System>
  step_outcome<S> step_exact(System& sys, const rigid_body_state<S>& x, const S& t, const S& dt)
    requires is_controlled
  {
    return fixed_step(stepper_.stepper(), sys, x, t, dt);
  }

  /// State at time t within the last internal step (odeint `calc_state`), quaternion unit.
  /// @pre a `step` was taken and t lies in [previous_time, current_time] of the stepper.
  rigid_body_state<S> interpolate(const S& t) const
    requires is_dense
  {
    state_type xt;
    if (t == stepper_.current_time())
      xt = stepper_.current_state();
    else
      stepper_.calc_state(t, xt);
    return normalised(xt);
  }

  template <class Archive>
  void serialize_state(Archive& ar)
    requires(!is_dense)
  {
    ar.value("odeint.derivative.known", known_);
    ar.value("odeint.derivative.t", known_t_);
    ar.vector("odeint.derivative.x", known_x_);
    ar.vector("odeint.derivative.dxdt", known_dxdt_);
  }

  const Stepper& stepper() const { return stepper_; }

 private:
  static Stepper make(double abs, double rel) {
    require(abs > 0.0 && std::isfinite(abs), "integrator.absolute_tolerance", abs,
            "a tolerance > 0");
    require(rel > 0.0 && std::isfinite(rel), "integrator.relative_tolerance", rel,
            "a tolerance > 0");
    using method = typename Stepper::stepper_type;
    STORESEP_ODEINT_COPIES_SCRATCH_BEGIN
    if constexpr (is_dense)
      return odeint::make_dense_output(S(abs), S(rel), method());
    else
      return odeint::make_controlled(S(abs), S(rel), method());
    STORESEP_ODEINT_COPIES_SCRATCH_END
  }

  static rigid_body_state<S> normalised(const state_type& v) {
    rigid_body_state<S> s = from_flat(v);
    s.q_WB.normalize();
    return s;
  }

  /// The derivative at (t, x): the remembered one when (t, x) is where it was taken, else a
  /// fresh evaluation (remembered in turn, so a retry after a rejection reuses it).
  template <class Rhs>
  const state_type& derivative_at(const Rhs& rhs, const S& t, const state_type& x) {
    const bool same = known_ && t == known_t_ && x == known_x_;
    if (!(same && std::is_floating_point_v<S>)) {
      rhs(x, known_dxdt_, t);
      known_t_ = t;
      known_x_ = x;
      known_ = true;
    }
    return known_dxdt_;
  }

  /// Renormalises the quaternion of `out` and, for FSAL steppers, remembers the end derivative
  /// at the normalised state: (½ q ⊗ ω)/n for q/n (see the file comment).
  step_outcome<S> finish(const S& t_end, const S& dt, state_type& out,
                         state_type* dxdt_out) {
    const S n = out.template segment<4>(state_layout::attitude).norm();
    out.template segment<4>(state_layout::attitude) /= n;
    if (dxdt_out) {
      dxdt_out->template segment<4>(state_layout::attitude) /= n;
      known_t_ = t_end;
      known_x_ = out;
      known_dxdt_ = *dxdt_out;
      known_ = true;
    }
    step_outcome<S> o;
    o.state = from_flat(out);
    o.dt_taken = dt;
    return o;
  }

  static state_error<S> to_state_error(const quaternion<S>& q, const state_type& e) {
    state_error<S> err;
    err.position = e.template segment<3>(state_layout::position);
    err.velocity = e.template segment<3>(state_layout::velocity);
    err.attitude = flat_quaternion_chart::error_angle(
        q, flat_quaternion_chart::increment<S>(e.template segment<4>(state_layout::attitude)));
    err.angular_velocity = e.template segment<3>(state_layout::angular_velocity);
    return err;
  }

  /// One step of exactly dt with a plain or error stepper (`method` is the stepper itself, or
  /// the error stepper inside a controlled one).
  template <class Method, class System>
  step_outcome<S> fixed_step(Method& method, System& sys, const rigid_body_state<S>& x,
                             const S& t, const S& dt) {
    const auto rhs = make_odeint_rhs<S>(sys);
    const state_type in = to_flat(x);
    const state_type dxdt = derivative_at(rhs, t, in);
    state_type out;
    constexpr detail::odeint_kind method_kind = detail::odeint_kind_of<Method>();
    if constexpr (method_kind == detail::odeint_kind::error_fsal) {
      state_type dxdt_out, err;
      if constexpr (has_error_estimate) {
        method.do_step(rhs, in, dxdt, t, out, dxdt_out, dt, err);
      } else {
        method.do_step(rhs, in, dxdt, t, out, dxdt_out, dt);
      }
      step_outcome<S> o = finish(S(t + dt), dt, out, &dxdt_out);
      if constexpr (has_error_estimate) o.error = to_state_error(x.q_WB, err);
      return o;
    } else if constexpr (has_error_estimate) {
      state_type err;
      method.do_step(rhs, in, dxdt, t, out, dt, err);
      step_outcome<S> o = finish(S(t + dt), dt, out, nullptr);
      o.error = to_state_error(x.q_WB, err);
      return o;
    } else {
      method.do_step(rhs, in, dxdt, t, out, dt);
      return finish(S(t + dt), dt, out, nullptr);
    }
  }

  /// One `try_step`: accepted with dt (and odeint's next step), or rejected with a smaller one.
  template <class System>
  controlled_step_outcome<S> controlled_step(System& sys, const rigid_body_state<S>& x, const S& t,
                                             const S& dt) {
    const auto rhs = make_odeint_rhs<S>(sys);
    const state_type in = to_flat(x);
    const state_type dxdt = derivative_at(rhs, t, in);
    S t_now = t, dt_next = dt;
    state_type out, dxdt_out;
    odeint::controlled_step_result r;
    if constexpr (is_fsal)
      r = stepper_.try_step(rhs, in, dxdt, t_now, out, dxdt_out, dt_next);
    else
      r = stepper_.try_step(rhs, in, dxdt, t_now, out, dt_next);
    if (r == odeint::fail) return {x, dt, false, dt_next};
    const step_outcome<S> o = finish(t_now, dt, out, is_fsal ? &dxdt_out : nullptr);
    return {o.state, o.dt_taken, true, dt_next};
  }

  /// True when (t, x) is the last state this stepper returned (up to rounding of t by the
  /// engine's time accumulation), so the dense stepper can go on from its internal state.
  bool continues_from(const S& t, const rigid_body_state<S>& x) const {
    if (!started_) return false;
    const double tol = 1e-12 * std::max(1.0, std::abs(value_of(t)));
    return std::abs(value_of(t - returned_t_)) <= tol && to_flat(x) == returned_x_;
  }

  template <class System>
  controlled_step_outcome<S> dense_step(System& sys, const rigid_body_state<S>& x, const S& t,
                                        const S& dt) {
    const auto rhs = make_odeint_rhs<S>(sys);
    S from = t;
    if (continues_from(t, x)) {
      from = returned_t_;  // the stepper's own time for this state
    } else {
      stepper_.initialize(to_flat(x), t, dt);
      started_ = true;
    }
    if (!(stepper_.current_time() > from)) {
      try {
        stepper_.do_step(rhs);
      } catch (const odeint::odeint_error& e) {
        throw integration_error(integration_failure::too_many_rejections, value_of(t),
                                value_of(dt), detail::flat_text(to_flat(x)),
                                std::string("odeint dense-output stepper: ") + e.what());
      }
    }
    // dt is an upper bound: interpolate back when the internal step went past t + dt; snap to
    // the internal step's end when t + dt is within rounding of it.
    const S t_now = stepper_.current_time();
    const S snap = S(1e-12) * (t_now - stepper_.previous_time());
    const S t_end = (from + dt >= t_now - snap) ? t_now : S(from + dt);
    controlled_step_outcome<S> o;
    o.state = interpolate(t_end);
    o.dt_taken = t_end - t;
    o.next_dt = t_end < t_now ? S(t_now - t_end) : S(stepper_.current_time_step());
    returned_t_ = t_end;
    returned_x_ = to_flat(o.state);
    return o;
  }

  Stepper stepper_{};
  double initial_dt_ = 1e-4;  ///< first step of a self-controlled stepper [s]
  // The derivative at the end of the last step or at the last start point (not dense).
  bool known_ = false;
  S known_t_ = S(0);
  state_type known_x_ = state_type::Zero();
  state_type known_dxdt_ = state_type::Zero();
  // Dense output: the stepper was initialised, and the last state handed out.
  bool started_ = false;
  S returned_t_ = S(0);
  state_type returned_x_ = state_type::Zero();
};

// ---------------------------------------------------------------------------------------------
// The odeint methods on the flat state, and their storesep integrators.
// ---------------------------------------------------------------------------------------------

template <class Scalar>
using odeint_rk4_stepper = odeint::runge_kutta4<flat_state<Scalar>, Scalar, flat_state<Scalar>,
                                                Scalar, odeint::vector_space_algebra>;
template <class Scalar>
using odeint_cash_karp54_stepper =
    odeint::runge_kutta_cash_karp54<flat_state<Scalar>, Scalar, flat_state<Scalar>, Scalar,
                                    odeint::vector_space_algebra>;
template <class Scalar>
using odeint_dopri5_stepper =
    odeint::runge_kutta_dopri5<flat_state<Scalar>, Scalar, flat_state<Scalar>, Scalar,
                               odeint::vector_space_algebra>;

/// Classic RK4 (odeint `runge_kutta4`): the same method as `classic_rk4`, order 4.
template <class Scalar>
using odeint_rk4 = odeint_stepper<odeint_rk4_stepper<Scalar>>;
/// Cash–Karp 5(4) with its embedded error estimate, for `stepping::error_controlled`; order 5.
template <class Scalar>
using odeint_cash_karp54 = odeint_stepper<odeint_cash_karp54_stepper<Scalar>>;
/// Dormand–Prince 5(4), FSAL, with its embedded error estimate; order 5.
template <class Scalar>
using odeint_dopri5 = odeint_stepper<odeint_dopri5_stepper<Scalar>>;
/// odeint's own step control around Dormand–Prince 5(4), self-controlled: construct with
/// (abs, rel[, initial_dt]) and use with `using step_controller = void;`.
template <class Scalar>
using odeint_controlled_dopri5 =
    odeint_stepper<typename odeint::result_of::make_controlled<odeint_dopri5_stepper<Scalar>>::type>;
/// odeint's own step control around Cash–Karp 5(4) (not FSAL).
template <class Scalar>
using odeint_controlled_cash_karp54 = odeint_stepper<
    typename odeint::result_of::make_controlled<odeint_cash_karp54_stepper<Scalar>>::type>;
/// Controlled Dormand–Prince 5(4) with its 4th-order dense output, self-controlled; construct
/// with (abs, rel[, initial_dt]).
template <class Scalar>
using odeint_dense_dopri5 = odeint_stepper<
    typename odeint::result_of::make_dense_output<odeint_dopri5_stepper<Scalar>>::type>;

}  // namespace storesep::integrators

#undef STORESEP_ODEINT_COPIES_SCRATCH_BEGIN
#undef STORESEP_ODEINT_COPIES_SCRATCH_END
