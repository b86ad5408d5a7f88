#pragma once
/// @file
/// The composition point: `simulator<Policies>` composes an integrator, a time-step controller,
/// an aero model, an ejector, a constraint and user loads (see `simulator/policies.hpp`), checks
/// each with a plain-words `static_assert`, and owns the time loop.
///
/// One step of the loop (the engine owns it, STYLE section 5):
///  1. the controller's proposal, clipped to the step bounds and to the end time;
///  2. one attempt with the integrator; NaN/Inf in the result is an `integration_error`;
///  3. the controller accepts or rejects it (a rejection restores the integrator and retries;
///     a step below `min_step` is a step-size underflow); an integrator that controls its own
///     step (odeint controlled or dense output) gives its own verdict and next step instead,
///     and the policy set has no controller (`using step_controller = void;`);
///  4. divergence limits are checked;
///  5. events: every event function g_i(t, x) of the policies (and the distance criterion) is
///     evaluated at both ends; where one goes from > 0 to ≤ 0 the step is shortened to the
///     earliest root, located by the Illinois method on re-integrated trial steps to
///     `event_tolerance`, so a step never jumps over a discontinuity. The policies' `on_event`
///     runs there and the integrator is `reset()` (multistep history restarts);
///  6. the stateful policies commit (`on_step_accepted`), observers and monitors are called,
///     and the termination criteria decide whether to go on.
///
/// Each step is a private member function (`propose`, `attempt`, `judge`, `check_divergence`,
/// `locate_events`, `commit`, `conclude`) handing one `trial_step` value on; the policies are
/// visited by `for_each_policy` in the orders of `simulator/policy_order.hpp`.
///
/// Order of evaluation inside one derivative call: see `simulator/system.hpp`.
///
/// A run can stop at any accepted step (`run_options::max_steps`) and be continued from a
/// restart text (`checkpoint()` / `resume()`), bit-identically.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "storesep/core/policy_hooks.hpp"
#include "storesep/core/restart_archive.hpp"
#include "storesep/simulator/policies.hpp"
#include "storesep/simulator/policy_order.hpp"
#include "storesep/loads/run_context.hpp"
#include "storesep/simulator/run_options.hpp"
#include "storesep/simulator/run_result.hpp"
#include "storesep/simulator/system.hpp"
#include "storesep/analysis/observers.hpp"

namespace storesep {

template <class Policies>
class simulator {
  static_assert(detail::policy_mandates<Policies>::ok);

 public:
  using policies = Policies;
  using scalar_type = typename Policies::scalar_type;
  using S = scalar_type;
  using integrator_type = typename Policies::integrator;
  /// The integrator accepts, rejects and proposes its steps itself (integrators/concepts.hpp).
  static constexpr bool self_controlled = SelfControlled<integrator_type>;
  /// `Policies::step_controller`, or `detail::no_step_controller` when that is void.
  using step_controller_type =
      detail::held_step_controller<integrator_type, typename Policies::step_controller>;
  using aero_model_type = typename Policies::aero_model;
  using ejector_type = typename Policies::ejector;
  using constraint_type = typename Policies::constraint;
  using user_loads_type = typename Policies::user_loads;
  using system_type = composed_system<S, aero_model_type, ejector_type, user_loads_type,
                                      constraint_type>;

  /// Everything a simulator is made of; aggregate, so it reads with designated initialisers:
  /// `{.store = mp, .flight = fc, .aero = model, .step_controller = stepping::fixed_step<double>{1e-4}}`.
  struct setup {
    mass_properties<S> store;
    flight_condition<S> flight{};
    aero_model_type aero{};
    ejector_type ejector{};
    step_controller_type step_controller{};
    integrator_type integrator{};
    constraint_type constraint{};
    user_loads_type user_loads{};
  };

  /// @throws invalid_input for a bad flight condition.
  explicit simulator(setup s)
      : store_(std::move(s.store)), flight_(s.flight), aero_(std::move(s.aero)),
        ejector_(std::move(s.ejector)), controller_(std::move(s.step_controller)),
        integrator_(std::move(s.integrator)), constraint_(std::move(s.constraint)),
        user_(std::move(s.user_loads)) {
    flight_.validate("flight");
  }

  /// Runs from the carriage state until a termination criterion holds.
  /// @param carriage  state at carriage (W origin = CG at carriage, so normally p = 0, v = 0)
  /// @throws invalid_input for a bad initial state or options (before any work starts);
  ///         integration_error for numerical failure, with the time and the last good state.
  template <class... Observers>
  run_result<S> run(const rigid_body_state<S>& carriage, const run_options& opts,
                    Observers&&... observers) {
    validate_state(carriage, "initial_state");
    opts.validate(0.0);
    rs_ = run_state{};
    rs_.carriage = carriage;
    rs_.x = carriage;
    initialise_policies();
    for_each_policy<policy_orders::state_changes>(
        [&](auto& policy, auto) { hooks::adjust_initial_state(policy, rs_.x); });
    validate_state(rs_.x, "initial_state (after the ejector's and constraint's adjustments)");
    integrator_.reset();
    {
      system_type sys = make_system();
      const load_breakdown<S> b0 = sys.breakdown(rs_.t, rs_.x);
      const controller_start<S> start{rs_.t, rs_.x, b0, store_, flight_, aero_.reference().area};
      if constexpr (self_controlled)
        rs_.h = S(integrator_.initial_step());
      else
        rs_.h = S(controller_.initial_step(start));
    }
    auto obs = std::forward_as_tuple(observers...);
    // A termination criterion already met at the start (an initial offset beyond the distance
    // limit) ends the run there: events fire on sign changes only, so the loop never would.
    const bool at_distance =
        std::isfinite(opts.max_distance_from_carriage) &&
        event_value(distance_event(), rs_.t, rs_.x, opts) <= 0.0;
    if (at_distance) rs_.events.push_back({"distance from carriage reached", value_of(rs_.t)});
    // A monitor may end the run at carriage already (a store that starts in collision).
    const monitor_verdict v0 = notify(obs, S(0), at_distance, at_distance);
    if (v0 != monitor_verdict::proceed)
      return result(v0 == monitor_verdict::collision ? run_status::collision
                                                     : run_status::stopped_by_monitor);
    if (at_distance) return result(run_status::reached_distance);
    return advance(opts, obs);
  }

  /// The complete mutable state of the simulator after a run, as restart text.
  std::string checkpoint() {
    static_assert(std::is_floating_point_v<S>, "restart files are for floating-point runs");
    io::restart_archive ar;
    serialize_run_state(ar);
    serialize_policies(ar);
    return ar.text();
  }

  /// Continues a run from `checkpoint()` text (written by a simulator of the same policy set
  /// and setup), bit-identically to a run that never stopped.
  /// @throws invalid_input for text that is damaged, incomplete or longer than this policy
  ///         set's checkpoint (written by another policy set), and for bad options.
  template <class... Observers>
  run_result<S> resume(const std::string& restart_text, const run_options& opts,
                       Observers&&... observers) {
    io::restart_archive ar(restart_text);
    serialize_run_state(ar);
    // The policies are initialised with the restored carriage state, as in the run that wrote
    // the text (they may derive configuration from it), then get their mutable state back.
    validate_state(rs_.x, "restart.state", 1e-6);
    validate_state(rs_.carriage, "restart.carriage", 1e-6);
    require(std::isfinite(value_of(rs_.t)) && value_of(rs_.t) >= 0.0, "restart.t", value_of(rs_.t),
            "a finite time >= 0 s");
    require(std::isfinite(value_of(rs_.h)) && value_of(rs_.h) > 0.0, "restart.h", value_of(rs_.h),
            "a finite step > 0 s");
    initialise_policies();
    serialize_policies(ar);
    ar.expect_end();
    opts.validate(value_of(rs_.t) - 1.0);
    require(value_of(rs_.t) < opts.end_time, "run.end_time", opts.end_time,
            "an end time after the restart time " + detail::to_text(value_of(rs_.t)) + " s");
    auto obs = std::forward_as_tuple(observers...);
    return advance(opts, obs);
  }

  // Access to the composed pieces (e.g. to inspect an ejector's phase after a run).
  const integrator_type& integrator() const { return integrator_; }
  const step_controller_type& step_controller() const { return controller_; }
  const aero_model_type& aero_model() const { return aero_; }
  const ejector_type& ejector() const { return ejector_; }
  const constraint_type& constraint() const { return constraint_; }
  const mass_properties<S>& store() const { return store_; }
  const flight_condition<S>& flight() const { return flight_; }

  /// The composed right-hand side, for analysis (e.g. loads at carriage).
  system_type make_system() const {
    return system_type(store_, flight_, aero_, ejector_, user_, constraint_);
  }

 private:
  struct run_state {
    S t = S(0);
    rigid_body_state<S> x{};
    rigid_body_state<S> carriage{};
    S h = S(0);
    bool previous_rejected = false;
    std::size_t accepted = 0, rejected = 0, evaluations = 0;
    std::vector<event_record> events;
  };

  /// An event function: of a policy (its role and index), or the distance criterion of the run
  /// options when `policy` is empty.
  struct event_ref {
    std::optional<policy_role> policy;
    std::size_t index;
    std::string name;
  };

  /// The event functions of a run and their values at both ends of the trial step.
  struct event_scan {
    std::vector<event_ref> events;
    std::vector<double> g0, g1;  ///< g_i(t, x) at the start and at the end of the step
  };

  /// One step in the making, handed from part to part of the loop (propose → attempt → judge →
  /// locate events → commit). Nothing of it outlives the step.
  struct trial_step {
    S h;                 ///< the step: the clipped proposal, then the step taken, then up to an event
    double remaining;    ///< end time − t at the start [s]
    bool lands_on_end;   ///< the step ends at run.end_time exactly
    bool prescribed = false;                ///< the ejector's motion replaces integration (report 003 E.2)
    std::optional<integrator_type> saved{};  ///< the integrator before the attempt
    step_outcome<S> out{};                  ///< the attempted state, its error estimate, dt taken
    step_decision<S> decision{};            ///< the controller's verdict and next proposal
    step_decision<S> integrator_verdict{};  ///< a self-controlled integrator's own verdict
  };

  /// `tolerance`: on the quaternion's norm (1e-9 for a state given; a restored one may carry
  /// the integrator's drift, which stays far below 1e-6).
  static void validate_state(const rigid_body_state<S>& x, const std::string& field, double tolerance = 1e-9) {
    require(is_finite(x), field, "a state with NaN or Inf", "finite position, velocity, attitude and rates");
    const double n = value_of(x.q_WB.norm());
    require(std::abs(n - 1.0) <= tolerance, field + ".q_WB", n,
            "a unit quaternion (norm 1 within " + detail::to_text(tolerance) + ")");
  }

  /// The policy of a role (const or not, as `self`).
  template <policy_role R, class Self>
  static auto& policy_of(Self& self) {
    if constexpr (R == policy_role::integrator) return self.integrator_;
    else if constexpr (R == policy_role::step_controller) return self.controller_;
    else if constexpr (R == policy_role::aero_model) return self.aero_;
    else if constexpr (R == policy_role::ejector) return self.ejector_;
    else if constexpr (R == policy_role::constraint) return self.constraint_;
    else return self.user_;
  }

  template <class Order, class Self, class F>
  static void visit_policies(Self& self, F& f) {
    [&]<policy_role... R>(policy_order<R...>) { (f(policy_of<R>(self), role_tag<R>{}), ...); }(Order{});
  }

  /// `f(policy, role_tag)` for each policy, in `Order` (`simulator/policy_order.hpp`).
  template <class Order, class F>
  void for_each_policy(F&& f) {
    visit_policies<Order>(*this, f);
  }
  template <class Order, class F>
  void for_each_policy(F&& f) const {
    visit_policies<Order>(*this, f);
  }

  void initialise_policies() {
    const run_context<S> ctx{flight_, store_, rs_.carriage, S(0)};
    for_each_policy<policy_orders::commit>([&](auto& policy, auto) { hooks::initialise(policy, ctx); });
    warnings_.clear();
    for_each_policy<policy_orders::warnings>([&](const auto& policy, auto) {
      for (std::string& w : hooks::validity_warnings(policy, ctx)) warnings_.push_back(std::move(w));
    });
  }

  static event_ref distance_event() { return {std::nullopt, 0, "distance from carriage reached"}; }

  std::vector<event_ref> catalogue(const run_options& o) const {
    std::vector<event_ref> ev;
    for_each_policy<policy_orders::state_changes>([&](const auto& policy, auto role) {
      for (std::size_t i = 0; i < hooks::event_count(policy); ++i)
        ev.push_back({decltype(role)::value, i, std::string(hooks::event_name(policy, i))});
    });
    if (std::isfinite(o.max_distance_from_carriage)) ev.push_back(distance_event());
    return ev;
  }

  double event_value(const event_ref& e, const S& t, const rigid_body_state<S>& x,
                     const run_options& o) const {
    if (!e.policy) {
      const double d = o.max_distance_from_carriage;
      return d * d - value_of((x.p_WB_W - rs_.carriage.p_WB_W).squaredNorm());
    }
    double g = 1.0;
    for_each_policy<policy_orders::state_changes>([&](const auto& policy, auto role) {
      if (decltype(role)::value == *e.policy) g = value_of(hooks::event_function(policy, e.index, t, x));
    });
    return g;
  }

  void fire(const event_ref& e, const S& t, rigid_body_state<S>& x) {
    if (!e.policy) return;
    for_each_policy<policy_orders::state_changes>([&](auto& policy, auto role) {
      if (decltype(role)::value == *e.policy) hooks::on_event(policy, e.index, t, x);
    });
  }

  static std::string state_text(const rigid_body_state<S>& x) {
    std::ostringstream os;
    os.precision(10);
    const flat_state<S> f = to_flat(x);
    os << "[p_W " << value_of(f(0)) << " " << value_of(f(1)) << " " << value_of(f(2)) << "; v_W "
       << value_of(f(3)) << " " << value_of(f(4)) << " " << value_of(f(5)) << "; q_WB "
       << value_of(f(6)) << " " << value_of(f(7)) << " " << value_of(f(8)) << " "
       << value_of(f(9)) << "; w_B " << value_of(f(10)) << " " << value_of(f(11)) << " "
       << value_of(f(12)) << "]";
    return os.str();
  }

  [[noreturn]] void fail(integration_failure why, const S& h, const std::string& what) const {
    throw integration_error(why, value_of(rs_.t), value_of(h), state_text(rs_.x), what);
  }

  /// A re-taken step of exactly h (event location): `step_exact` when the integrator controls
  /// its own step and has one (an odeint controlled stepper), `step` otherwise.
  step_outcome<S> retake(integrator_type& integ, system_type& sys, const S& h) {
    if constexpr (requires { integ.step_exact(sys, rs_.x, rs_.t, h); })
      return integ.step_exact(sys, rs_.x, rs_.t, h);
    else if constexpr (!self_controlled)
      return integ.step(sys, rs_.x, rs_.t, h);
    else
      return step_outcome<S>{};  // unreachable: a self-controlled integrator without step_exact interpolates
  }

  /// The state at t + tau within the step: the prescribed motion when it replaces integration,
  /// dense output when the integrator has it, otherwise a fresh trial step from the saved
  /// integrator.
  rigid_body_state<S> state_within_step(const trial_step& s, system_type& sys, const S& tau) {
    if constexpr (hooks::can_prescribe_motion<ejector_type, S>())
      if (s.prescribed) return *ejector_.prescribed_state(S(rs_.t + tau), rs_.x);
    if constexpr (requires { integrator_.interpolate(rs_.t + tau); }) {
      (void)s;
      return integrator_.interpolate(rs_.t + tau);
    } else {
      integrator_type trial = *s.saved;
      return retake(trial, sys, tau).state;
    }
  }

  /// Earliest τ in (0, h] where event e goes from > 0 to ≤ 0 (right end of the final bracket).
  S locate(const event_ref& e, double g0, double g1, const trial_step& s, system_type& sys,
           const run_options& o) {
    double a = 0.0, b = value_of(s.h), fa = g0, fb = g1;
    int side = 0;
    for (int it = 0; it < 200; ++it) {
      if (b - a <= o.event_tolerance) return S(b);
      double tau = b - fb * (b - a) / (fb - fa);  // regula falsi
      const double w = b - a;
      if (!(tau > a + 0.01 * w && tau < b - 0.01 * w)) tau = a + 0.5 * w;  // keep it inside
      const rigid_body_state<S> xs = state_within_step(s, sys, S(tau));
      const double f = event_value(e, rs_.t + S(tau), xs, o);
      if (f > 0.0) {
        a = tau;
        fa = f;
        if (side == -1) fb *= 0.5;  // Illinois modification
        side = -1;
      } else {
        b = tau;
        fb = f;
        if (side == 1) fa *= 0.5;
        side = 1;
      }
    }
    fail(integration_failure::event_location, s.h,
         "could not locate event '" + e.name + "' to " + detail::to_text(o.event_tolerance) + " s");
  }

  template <class Tuple>
  monitor_verdict notify(Tuple& obs, const S& dt, bool at_event, bool is_last) {
    monitor_verdict verdict = monitor_verdict::proceed;
    if constexpr (std::tuple_size_v<Tuple> > 0) {
      const double tv = value_of(rs_.t);
      const std::size_t step = rs_.accepted;
      const bool forced = at_event || is_last || step == 0;
      bool need_loads = false;
      std::apply([&](auto&... o) {
        ((need_loads = need_loads || (detail::observer_needs_loads<decltype(o)>() &&
                                      (forced || detail::observer_wants(o, step, tv)))), ...);
      }, obs);
      load_breakdown<S> b;
      if (need_loads) b = make_system().breakdown(rs_.t, rs_.x);
      std::apply([&](auto&... o) {
        auto one = [&](auto& ob) {
          if (!(forced || detail::observer_wants(ob, step, tv))) return;
          const step_sample<S> s{rs_.t, dt, step, rs_.x,
                                 detail::observer_needs_loads<decltype(ob)>() ? &b : nullptr,
                                 at_event, is_last};
          const monitor_verdict v = detail::call_observer(ob, s);
          if (v == monitor_verdict::collision ||
              (v == monitor_verdict::stop && verdict == monitor_verdict::proceed))
            verdict = v;
        };
        (one(o), ...);
      }, obs);
    }
    return verdict;
  }

  // --- One step of the loop, in the order of the file comment (steps 1–6). ---

  /// Step 1: the controller's proposal, clipped to run.max_step and to the end time; below
  /// run.min_step it is a step-size underflow.
  trial_step propose(const run_options& o) const {
    const S end_time = S(o.end_time);
    S h = rs_.h;
    if (!(value_of(h) >= o.min_step))
      fail(integration_failure::step_size_underflow, h,
           "the controller proposed dt = " + detail::to_text(value_of(h)) +
               " s, below run.min_step = " + detail::to_text(o.min_step) + " s");
    if (value_of(h) > o.max_step) h = S(o.max_step);
    bool lands_on_end = false;
    const double remaining = value_of(end_time - rs_.t);
    // Stretch the step by up to 1e-6 rather than leave a sliver: t accumulates round-off of
    // about N eps T, so N fixed steps of T/N would otherwise end with a step of ~1e-13 s.
    if (value_of(h) >= remaining * (1.0 - 1e-6)) {
      h = end_time - rs_.t;
      lands_on_end = true;
    }
    return trial_step{.h = h, .remaining = remaining, .lands_on_end = lands_on_end};
  }

  /// Step 5, first half: the event functions at the start of the step.
  void scan_start(event_scan& ev, const run_options& o) const {
    for (std::size_t i = 0; i < ev.events.size(); ++i)
      ev.g0[i] = event_value(ev.events[i], rs_.t, rs_.x, o);
  }

  /// Step 2: one attempt with the integrator, or the prescribed motion, which replaces
  /// integration (report 003 E.2); NaN/Inf in the result is an `integration_error`.
  void attempt(trial_step& s, system_type& sys) {
    s.saved.emplace(integrator_);
    if constexpr (hooks::can_prescribe_motion<ejector_type, S>()) {
      if (auto p = ejector_.prescribed_state(S(rs_.t + s.h), rs_.x)) {
        s.out.state = *p;
        s.out.dt_taken = s.h;
        s.prescribed = true;
      }
    }
    if (!s.prescribed) {
      if constexpr (self_controlled) {
        const controlled_step_outcome<S> c = integrator_.try_step(sys, rs_.x, rs_.t, s.h);
        s.out.state = c.state;
        s.out.dt_taken = c.dt_taken;
        s.integrator_verdict = {c.accepted, value_of(c.next_dt) > 0.0 ? c.next_dt : c.dt_taken};
      } else {
        s.out = integrator_.step(sys, rs_.x, rs_.t, s.h);
      }
    }
    if (!is_finite(s.out.state))
      fail(integration_failure::non_finite_state, s.h,
           "the step produced NaN or Inf (state " + state_text(s.out.state) + ")");
  }

  /// Step 3, the verdict: the controller's decision on the attempt (a self-controlled
  /// integrator's own); a prescribed step is accepted as offered (the loads a controller reads
  /// are evaluated all the same).
  step_decision<S> controller_verdict(const trial_step& s, system_type& sys) {
    if constexpr (self_controlled) {
      (void)sys;
      return s.prescribed ? step_decision<S>{true, s.h} : s.integrator_verdict;
    } else {
      return judged_by_controller(s, sys);
    }
  }

  step_decision<S> judged_by_controller(const trial_step& s, system_type& sys) {
    load_breakdown<S> loads_after;
    if constexpr (detail::controller_needs_loads<step_controller_type>())
      loads_after = sys.breakdown(rs_.t + s.out.dt_taken, s.out.state);
    int error_order = integrator_type::order;
    if constexpr (requires { integrator_type::tableau::error_order; })
      error_order = integrator_type::tableau::error_order;
    else if constexpr (integrator_type::has_error_estimate)
      error_order = integrator_type::order - 1;
    const step_attempt<S> at{rs_.t, s.out.dt_taken, rs_.x, s.out.state,
                             integrator_type::has_error_estimate ? &s.out.error : nullptr,
                             error_order,
                             detail::controller_needs_loads<step_controller_type>() ? &loads_after : nullptr,
                             rs_.previous_rejected};
    return s.prescribed ? step_decision<S>{true, s.h} : controller_.decide(at);
  }

  /// Step 3: a rejection restores the integrator, counts, and returns false (the loop retries
  /// with the controller's next proposal, which `propose` checks against run.min_step). On
  /// acceptance `s.h` becomes the step taken.
  bool judge(trial_step& s, system_type& sys, const run_options& o,
             std::size_t& consecutive_rejections) {
    s.decision = controller_verdict(s, sys);
    if (!s.decision.accept) {
      integrator_ = *s.saved;
      rs_.h = s.decision.next_dt;
      rs_.previous_rejected = true;
      ++rs_.rejected;
      if (++consecutive_rejections > o.max_consecutive_rejections)
        fail(integration_failure::too_many_rejections, s.h,
             detail::to_text(consecutive_rejections) + " consecutive rejected attempts");
      return false;
    }
    consecutive_rejections = 0;
    s.h = s.out.dt_taken;
    if (!self_controlled && s.lands_on_end) s.h = S(o.end_time) - rs_.t;
    // a self-controlled integrator may take less than it was offered (dense output)
    if (self_controlled && value_of(s.h) < s.remaining * (1.0 - 1e-12))
      s.lands_on_end = false;
    return true;
  }

  /// Step 4: the divergence limits of run.divergence.
  void check_divergence(const trial_step& s, const run_options& o) const {
    const double pn = std::sqrt(value_of(s.out.state.p_WB_W.squaredNorm()));
    const double vn = std::sqrt(value_of(s.out.state.v_WB_W.squaredNorm()));
    const double wn = std::sqrt(value_of(s.out.state.w_WB_B.squaredNorm()));
    if (pn > o.divergence.position || vn > o.divergence.velocity ||
        wn > o.divergence.angular_velocity)
      fail(integration_failure::diverging_state, s.h,
           "|p_W| = " + detail::to_text(pn) + " m, |v_W| = " + detail::to_text(vn) +
               " m/s, |w_B| = " + detail::to_text(wn) + " rad/s exceed run.divergence (state " +
               state_text(s.out.state) + ")");
  }

  /// Step 5: where an event function goes from > 0 to ≤ 0 over the step, the step is shortened
  /// to the earliest root (`locate`). Returns the events that fire at the end of the step.
  std::vector<std::size_t> locate_events(trial_step& s, event_scan& ev, system_type& sys,
                                         const run_options& o) {
    std::vector<std::size_t> fired;
    bool crossing = false;
    for (std::size_t i = 0; i < ev.events.size(); ++i) {
      ev.g1[i] = event_value(ev.events[i], rs_.t + s.h, s.out.state, o);
      crossing = crossing || (ev.g0[i] > 0.0 && ev.g1[i] <= 0.0);
    }
    if (!crossing) return fired;
    S tau_min = s.h;
    for (std::size_t i = 0; i < ev.events.size(); ++i)
      if (ev.g0[i] > 0.0 && ev.g1[i] <= 0.0) {
        const S tau = locate(ev.events[i], ev.g0[i], ev.g1[i], s, sys, o);
        if (value_of(tau) < value_of(tau_min)) tau_min = tau;
      }
    if (value_of(tau_min) < value_of(s.h)) shorten(s, sys, tau_min);
    for (std::size_t i = 0; i < ev.events.size(); ++i)
      if (ev.g0[i] > 0.0 && event_value(ev.events[i], rs_.t + s.h, s.out.state, o) <= 0.0)
        fired.push_back(i);
    return fired;
  }

  /// Step 5: the step cut to tau (the prescribed state, dense output, or a re-taken step).
  void shorten(trial_step& s, system_type& sys, const S& tau) {
    if (s.prescribed) {
      s.out.state = state_within_step(s, sys, tau);
    } else if constexpr (requires { integrator_.interpolate(rs_.t); }) {
      s.out.state = integrator_.interpolate(rs_.t + tau);
    } else {
      integrator_ = *s.saved;
      s.out = retake(integrator_, sys, tau);
    }
    s.h = tau;
    s.lands_on_end = false;
  }

  /// Step 6, first half: the step is kept; the fired events run their `on_event` (the integrator
  /// then restarts: multistep history) and the stateful policies commit. Returns whether the
  /// distance criterion fired.
  bool commit(const trial_step& s, const std::vector<std::size_t>& fired,
              const std::vector<event_ref>& events, const run_options& o) {
    rs_.t = s.lands_on_end ? S(o.end_time) : S(rs_.t + s.h);
    rs_.x = s.out.state;
    ++rs_.accepted;
    rs_.previous_rejected = false;
    rs_.h = s.decision.next_dt;
    bool at_distance = false;
    for (std::size_t i : fired) {
      fire(events[i], rs_.t, rs_.x);
      rs_.events.push_back({events[i].name, value_of(rs_.t)});
      if (!events[i].policy) at_distance = true;
    }
    if (!fired.empty()) integrator_.reset();
    for_each_policy<policy_orders::commit>(
        [&](auto& policy, auto) { hooks::on_step_accepted(policy, rs_.t, rs_.x); });
    return at_distance;
  }

  /// Step 6, second half: the termination criteria and the observers and monitors; the
  /// run's status when it ends here.
  template <class Tuple>
  std::optional<run_status> conclude(const S& h, bool at_event, bool at_distance,
                                     const run_options& o, Tuple& obs) {
    std::optional<run_status> end;
    if (at_distance) end = run_status::reached_distance;
    if (!end && value_of(rs_.t) >= o.end_time) end = run_status::reached_end_time;
    if (!end && rs_.accepted >= o.max_steps) end = run_status::reached_step_limit;
    const monitor_verdict v = notify(obs, h, at_event, end.has_value());
    if (v == monitor_verdict::collision)
      end = run_status::collision;
    else if (v == monitor_verdict::stop && !end)
      end = run_status::stopped_by_monitor;
    return end;
  }

  /// The time loop: steps 1–6 until a termination criterion holds.
  template <class Tuple>
  run_result<S> advance(const run_options& o, Tuple& obs) {
    system_type sys = make_system();
    sys.reset_evaluations(rs_.evaluations);
    event_scan ev{catalogue(o), {}, {}};
    ev.g0.resize(ev.events.size());
    ev.g1.resize(ev.events.size());
    std::size_t consecutive_rejections = 0;
    std::optional<run_status> end;
    while (!end) {
      trial_step s = propose(o);                                  // 1
      scan_start(ev, o);                                          // 5, at the start
      attempt(s, sys);                                            // 2
      if (!judge(s, sys, o, consecutive_rejections)) continue;    // 3
      check_divergence(s, o);                                     // 4
      const std::vector<std::size_t> fired = locate_events(s, ev, sys, o);  // 5
      const bool at_distance = commit(s, fired, ev.events, o);    // 6
      end = conclude(s.h, !fired.empty(), at_distance, o, obs);
    }
    rs_.evaluations = sys.evaluations();
    return result(*end);
  }

  /// The one place where a `run_result` is filled (from the loop's state): fields added to
  /// `run_result` (e.g. warnings) are filled here.
  run_result<S> result(run_status status) const {
    run_result<S> r;
    r.status = status;
    r.t = rs_.t;
    r.state = rs_.x;
    r.accepted_steps = rs_.accepted;
    r.rejected_steps = rs_.rejected;
    r.rhs_evaluations = rs_.evaluations;
    r.events = rs_.events;
    r.warnings = warnings_;
    return r;
  }

  /// The loop's own state (time, state, carriage, step, counters, events).
  template <class Archive>
  void serialize_run_state(Archive& ar) {
    flat_state<S> x = to_flat(rs_.x), c = to_flat(rs_.carriage);
    ar.value("t", rs_.t);
    ar.vector("state", x);
    ar.vector("carriage", c);
    ar.value("h", rs_.h);
    ar.value("previous_rejected", rs_.previous_rejected);
    ar.value("accepted", rs_.accepted);
    ar.value("rejected", rs_.rejected);
    ar.value("evaluations", rs_.evaluations);
    std::size_t n = rs_.events.size();
    // each event is at least "event.name 0 \nevent.t 0x0p+0\n" (28 bytes) of text
    ar.count("events", n, 28);
    rs_.events.resize(n);
    for (auto& e : rs_.events) {
      ar.string("event.name", e.name);
      ar.value("event.t", e.t);
    }
    if (ar.reading()) {
      rs_.x = from_flat(x);
      rs_.carriage = from_flat(c);
    }
  }

  /// The mutable state of the policies.
  template <class Archive>
  void serialize_policies(Archive& ar) {
    for_each_policy<policy_orders::restart>([&](auto& policy, auto) { hooks::serialize_state(policy, ar); });
  }

  mass_properties<S> store_;
  flight_condition<S> flight_;
  aero_model_type aero_;
  ejector_type ejector_;
  step_controller_type controller_;
  integrator_type integrator_;
  constraint_type constraint_;
  user_loads_type user_;
  run_state rs_{};
  std::vector<std::string> warnings_;  ///< the policies' validity warnings for this run
};

}  // namespace storesep
