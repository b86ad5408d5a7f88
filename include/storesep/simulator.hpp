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
///     a step below `min_step` is a step-size underflow);
///  4. divergence limits are checked;
///  5. events: every event function g_i(t, x) of the policies (and the distance criterion) is
///     evaluated at both ends; where one goes from > 0 to ≤ 0 the step is shortened to the
///     earliest root, located by the Illinois method on re-integrated trial steps to
///     `event_tolerance`, so a step never jumps over a discontinuity. The policies' `on_event`
///     runs there and the integrator is `reset()` (multistep history restarts);
///  6. the stateful policies commit (`on_step_accepted`), observers and monitors are called,
///     and the termination criteria decide whether to go on.
///
/// Order of evaluation inside one derivative call: see `simulator/system.hpp`.
///
/// A run can stop at any accepted step (`run_options::max_steps`) and be continued from a
/// restart text (`checkpoint()` / `resume()`), bit-identically.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "storesep/core/policy_hooks.hpp"
#include "storesep/core/restart_archive.hpp"
#include "storesep/simulator/policies.hpp"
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
  using step_controller_type = typename Policies::step_controller;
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
    hooks::adjust_initial_state(ejector_, rs_.x);
    hooks::adjust_initial_state(aero_, rs_.x);
    hooks::adjust_initial_state(constraint_, rs_.x);
    hooks::adjust_initial_state(user_, rs_.x);
    validate_state(rs_.x, "initial_state (after the ejector's and constraint's adjustments)");
    integrator_.reset();
    {
      system_type sys = make_system();
      const load_breakdown<S> b0 = sys.breakdown(rs_.t, rs_.x);
      const controller_start<S> start{rs_.t, rs_.x, b0, store_, flight_, aero_.reference().area};
      rs_.h = S(controller_.initial_step(start));
    }
    auto obs = std::forward_as_tuple(observers...);
    // A termination criterion already met at the start (an initial offset beyond the distance
    // limit) ends the run there: events fire on sign changes only, so the loop never would.
    const bool at_distance =
        std::isfinite(opts.max_distance_from_carriage) &&
        event_value({event_source::distance, 0, {}}, rs_.t, rs_.x, opts) <= 0.0;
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

  enum class event_source { ejector, aero, constraint, user_loads, distance };
  struct event_ref {
    event_source source;
    std::size_t index;
    std::string name;
  };

  /// `tolerance`: on the quaternion's norm (1e-9 for a state given; a restored one may carry
  /// the integrator's drift, which stays far below 1e-6).
  static void validate_state(const rigid_body_state<S>& x, const std::string& field, double tolerance = 1e-9) {
    require(is_finite(x), field, "a state with NaN or Inf", "finite position, velocity, attitude and rates");
    const double n = value_of(x.q_WB.norm());
    require(std::abs(n - 1.0) <= tolerance, field + ".q_WB", n,
            "a unit quaternion (norm 1 within " + detail::to_text(tolerance) + ")");
  }

  void initialise_policies() {
    const run_context<S> ctx{flight_, store_, rs_.carriage, S(0)};
    hooks::initialise(aero_, ctx);
    hooks::initialise(ejector_, ctx);
    hooks::initialise(constraint_, ctx);
    hooks::initialise(user_, ctx);
    hooks::initialise(controller_, ctx);
    warnings_.clear();
    auto warn = [&](const auto& policy) {
      for (std::string& w : hooks::validity_warnings(policy, ctx)) warnings_.push_back(std::move(w));
    };
    warn(aero_);
    warn(ejector_);
    warn(constraint_);
    warn(user_);
  }

  std::vector<event_ref> catalogue(const run_options& o) const {
    std::vector<event_ref> ev;
    auto add = [&](event_source src, const auto& policy) {
      for (std::size_t i = 0; i < hooks::event_count(policy); ++i)
        ev.push_back({src, i, std::string(hooks::event_name(policy, i))});
    };
    add(event_source::ejector, ejector_);
    add(event_source::aero, aero_);
    add(event_source::constraint, constraint_);
    add(event_source::user_loads, user_);
    if (std::isfinite(o.max_distance_from_carriage))
      ev.push_back({event_source::distance, 0, "distance from carriage reached"});
    return ev;
  }

  double event_value(const event_ref& e, const S& t, const rigid_body_state<S>& x,
                     const run_options& o) const {
    switch (e.source) {
      case event_source::ejector: return value_of(hooks::event_function(ejector_, e.index, t, x));
      case event_source::aero: return value_of(hooks::event_function(aero_, e.index, t, x));
      case event_source::constraint:
        return value_of(hooks::event_function(constraint_, e.index, t, x));
      case event_source::user_loads: return value_of(hooks::event_function(user_, e.index, t, x));
      case event_source::distance: {
        const double d = o.max_distance_from_carriage;
        return d * d - value_of((x.p_WB_W - rs_.carriage.p_WB_W).squaredNorm());
      }
    }
    return 1.0;
  }

  void fire(const event_ref& e, const S& t, rigid_body_state<S>& x) {
    switch (e.source) {
      case event_source::ejector: hooks::on_event(ejector_, e.index, t, x); break;
      case event_source::aero: hooks::on_event(aero_, e.index, t, x); break;
      case event_source::constraint: hooks::on_event(constraint_, e.index, t, x); break;
      case event_source::user_loads: hooks::on_event(user_, e.index, t, x); break;
      case event_source::distance: break;
    }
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

  /// A re-taken step of exactly h (event location): `step_exact` when the integrator adapts
  /// its own step and has one (an odeint controlled stepper), `step` otherwise.
  step_outcome<S> attempt(integrator_type& integ, system_type& sys, const S& h) {
    if constexpr (requires { integ.step_exact(sys, rs_.x, rs_.t, h); })
      return integ.step_exact(sys, rs_.x, rs_.t, h);
    else
      return integ.step(sys, rs_.x, rs_.t, h);
  }

  /// The state at t + tau within the attempted step: dense output when the integrator has
  /// it, otherwise a fresh trial step from the saved integrator.
  rigid_body_state<S> state_within_step(const integrator_type& saved, integrator_type& stepped,
                                        system_type& sys, const S& tau) {
    if constexpr (hooks::can_prescribe_motion<ejector_type, S>())
      if (prescribing_) return *ejector_.prescribed_state(S(rs_.t + tau), rs_.x);
    if constexpr (requires { stepped.interpolate(rs_.t + tau); }) {
      (void)saved;
      return stepped.interpolate(rs_.t + tau);
    } else {
      (void)stepped;
      integrator_type trial = saved;
      return attempt(trial, sys, tau).state;
    }
  }

  /// Earliest τ in (0, h] where event e goes from > 0 to ≤ 0 (right end of the final bracket).
  S locate(const event_ref& e, double g0, double g1, const integrator_type& saved,
           integrator_type& stepped, system_type& sys, const S& h, const run_options& o) {
    double a = 0.0, b = value_of(h), fa = g0, fb = g1;
    int side = 0;
    for (int it = 0; it < 200; ++it) {
      if (b - a <= o.event_tolerance) return S(b);
      double tau = b - fb * (b - a) / (fb - fa);  // regula falsi
      const double w = b - a;
      if (!(tau > a + 0.01 * w && tau < b - 0.01 * w)) tau = a + 0.5 * w;  // keep it inside
      const rigid_body_state<S> xs = state_within_step(saved, stepped, sys, S(tau));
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
    fail(integration_failure::event_location, h,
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

  template <class Tuple>
  run_result<S> advance(const run_options& o, Tuple& obs) {
    system_type sys = make_system();
    sys.reset_evaluations(rs_.evaluations);
    const std::vector<event_ref> events = catalogue(o);
    std::vector<double> g0(events.size()), g1(events.size());
    std::size_t consecutive_rejections = 0;
    const S end_time = S(o.end_time);
    run_status status = run_status::reached_end_time;
    bool finished = false;

    while (!finished) {
      // 1. the proposal, clipped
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
      for (std::size_t i = 0; i < events.size(); ++i) g0[i] = event_value(events[i], rs_.t, rs_.x, o);

      // 2. attempt (or the prescribed motion, which replaces integration: report 003 E.2)
      const integrator_type saved = integrator_;
      bool prescribed = false;
      prescribing_ = false;
      step_outcome<S> out;
      if constexpr (hooks::can_prescribe_motion<ejector_type, S>()) {
        if (auto p = ejector_.prescribed_state(S(rs_.t + h), rs_.x)) {
          out.state = *p;
          out.dt_taken = h;
          prescribed = true;
          prescribing_ = true;
        }
      }
      if (!prescribed) out = integrator_.step(sys, rs_.x, rs_.t, h);
      if (!is_finite(out.state))
        fail(integration_failure::non_finite_state, h,
             "the step produced NaN or Inf (state " + state_text(out.state) + ")");

      // 3. judge
      load_breakdown<S> loads_after;
      if constexpr (detail::controller_needs_loads<step_controller_type>())
        loads_after = sys.breakdown(rs_.t + out.dt_taken, out.state);
      int error_order = integrator_type::order;
      if constexpr (requires { integrator_type::tableau::error_order; })
        error_order = integrator_type::tableau::error_order;
      else if constexpr (integrator_type::has_error_estimate)
        error_order = integrator_type::order - 1;
      const step_attempt<S> at{rs_.t, out.dt_taken, rs_.x, out.state,
                               integrator_type::has_error_estimate ? &out.error : nullptr,
                               error_order, out.accepted_by_integrator, out.suggested_dt,
                               detail::controller_needs_loads<step_controller_type>() ? &loads_after : nullptr,
                               rs_.previous_rejected};
      const step_decision<S> decision =
          prescribed ? step_decision<S>{true, h} : controller_.decide(at);
      if (!decision.accept) {
        integrator_ = saved;
        rs_.h = decision.next_dt;
        rs_.previous_rejected = true;
        ++rs_.rejected;
        if (++consecutive_rejections > o.max_consecutive_rejections)
          fail(integration_failure::too_many_rejections, h,
               detail::to_text(consecutive_rejections) + " consecutive rejected attempts");
        continue;
      }
      h = out.dt_taken;
      if (!integrator_type::adapts_own_step && lands_on_end) h = end_time - rs_.t;
      // a self-adapting integrator may take less than it was offered (dense output)
      if (integrator_type::adapts_own_step && value_of(h) < remaining * (1.0 - 1e-12))
        lands_on_end = false;

      // 4. divergence
      const double pn = std::sqrt(value_of(out.state.p_WB_W.squaredNorm()));
      const double vn = std::sqrt(value_of(out.state.v_WB_W.squaredNorm()));
      const double wn = std::sqrt(value_of(out.state.w_WB_B.squaredNorm()));
      if (pn > o.divergence.position || vn > o.divergence.velocity ||
          wn > o.divergence.angular_velocity)
        fail(integration_failure::diverging_state, h,
             "|p_W| = " + detail::to_text(pn) + " m, |v_W| = " + detail::to_text(vn) +
                 " m/s, |w_B| = " + detail::to_text(wn) + " rad/s exceed run.divergence (state " +
                 state_text(out.state) + ")");

      // 5. events
      std::vector<std::size_t> fired;
      bool crossing = false;
      for (std::size_t i = 0; i < events.size(); ++i) {
        g1[i] = event_value(events[i], rs_.t + h, out.state, o);
        crossing = crossing || (g0[i] > 0.0 && g1[i] <= 0.0);
      }
      if (crossing) {
        S tau_min = h;
        for (std::size_t i = 0; i < events.size(); ++i)
          if (g0[i] > 0.0 && g1[i] <= 0.0) {
            const S tau = locate(events[i], g0[i], g1[i], saved, integrator_, sys, h, o);
            if (value_of(tau) < value_of(tau_min)) tau_min = tau;
          }
        if (value_of(tau_min) < value_of(h)) {
          if (prescribed) {
            out.state = state_within_step(saved, integrator_, sys, tau_min);
          } else if constexpr (requires { integrator_.interpolate(rs_.t); }) {
            out.state = integrator_.interpolate(rs_.t + tau_min);
          } else {
            integrator_ = saved;
            out = attempt(integrator_, sys, tau_min);
          }
          h = tau_min;
          lands_on_end = false;
        }
        for (std::size_t i = 0; i < events.size(); ++i)
          if (g0[i] > 0.0 && event_value(events[i], rs_.t + h, out.state, o) <= 0.0) fired.push_back(i);
      }

      // 6. accept, fire, commit, observe, terminate
      rs_.t = lands_on_end ? end_time : S(rs_.t + h);
      rs_.x = out.state;
      ++rs_.accepted;
      consecutive_rejections = 0;
      rs_.previous_rejected = false;
      rs_.h = decision.next_dt;
      for (std::size_t i : fired) {
        fire(events[i], rs_.t, rs_.x);
        rs_.events.push_back({events[i].name, value_of(rs_.t)});
        if (events[i].source == event_source::distance) {
          status = run_status::reached_distance;
          finished = true;
        }
      }
      if (!fired.empty()) integrator_.reset();
      hooks::on_step_accepted(aero_, rs_.t, rs_.x);
      hooks::on_step_accepted(ejector_, rs_.t, rs_.x);
      hooks::on_step_accepted(constraint_, rs_.t, rs_.x);
      hooks::on_step_accepted(user_, rs_.t, rs_.x);
      hooks::on_step_accepted(controller_, rs_.t, rs_.x);

      if (!finished && value_of(rs_.t) >= o.end_time) {
        status = run_status::reached_end_time;
        finished = true;
      }
      if (!finished && rs_.accepted >= o.max_steps) {
        status = run_status::reached_step_limit;
        finished = true;
      }
      const monitor_verdict v = notify(obs, h, !fired.empty(), finished);
      if (v == monitor_verdict::collision) {
        status = run_status::collision;
        finished = true;
      } else if (v == monitor_verdict::stop && !finished) {
        status = run_status::stopped_by_monitor;
        finished = true;
      }
    }
    rs_.evaluations = sys.evaluations();
    return result(status);
  }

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
    hooks::serialize_state(integrator_, ar);
    hooks::serialize_state(controller_, ar);
    hooks::serialize_state(aero_, ar);
    hooks::serialize_state(ejector_, ar);
    hooks::serialize_state(constraint_, ar);
    hooks::serialize_state(user_, ar);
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
  bool prescribing_ = false;  ///< the current step follows the ejector's prescribed motion
  std::vector<std::string> warnings_;  ///< the policies' validity warnings for this run
};

}  // namespace storesep
