#pragma once
/// @file
/// Issue 11 stage 2: Mach continuation of the 3-D field solver (the design brief §5 stage 2
/// "Solver", pitfall P3): from the solver's current field (the freestream after construction)
/// to the target M∞ and density bias (C, M_c) in Mach steps chosen adaptively, over
/// `field_solver`'s public API (set_conditions, solve, state, restore).
///
/// Why: Picard from the freestream at once diverges on fine grids (field_solver.hpp, "Open
/// point": the sphere at R/16, M 0.5), while each small Mach step starts inside the
/// contraction region of the next. The steps:
///  - a first solve at `start_mach` (0 by default: the incompressible field, 8 Picard
///    iterations on the sphere), then steps of `initial_step` towards the target;
///  - a step that converges is kept (its field saved) and, if it took at most
///    `fast_iterations`, the next step grows by `growth` (up to `max_step`);
///  - a step that fails (the divergence guard, a non-finite residual or max_iterations) puts
///    the last converged field back (`field_solver::restore`) and halves the step;
///  - the end: `converged` at the target; `step_underflow` once the step falls below
///    `min_step`; `iteration_budget` once the Picard iterations of all solves pass
///    `max_iterations`. On every failure the solver holds the last converged field with the
///    conditions it converged at (`mach_reached`), never a diverged one; if even the start
///    fails, the field and conditions it was given (`mach_reached` −1).
/// The bias: each step at the target's (C, M_c), or, with `start_bias`, (C, M_c) interpolated
/// linearly in M∞/M_target from `start_bias` (Kratos practice: C 3, M_c 0.85 first, brief §5);
/// the last step is always at the target's. The end state is the discrete problem's at the
/// target conditions, so it does not depend on the path (tested against the fixed 0.1 steps,
/// tests/aero_full_potential/robustness_test.cpp), unless the problem has several solutions
/// (brief P3: transonic folds; not seen on the closed bodies tested).
/// Build the solver with `divergence_factor` set (10 in the tests): without it a diverging
/// step runs its full max_iterations before it counts as failed. The budget is checked after
/// each solve (a solve is not cut short by it), so it may be passed by one solve's iterations.
/// The Newton mode (`field_solver_settings::newton`, field_solver.hpp) goes through unchanged:
/// its solve() reports Newton steps as `iterations` (so `fast_iterations` and `max_iterations`
/// count Newton steps: set them for that), a failed Newton solve (line-search failure, budget,
/// non-finite) is a failed step, and the field put back is the last converged one as before.
/// Measured: the ONERA M6 at c_r/8 from Picard's M 0.76 to 0.8395 in two Newton solves
/// (tests/aero_full_potential/lifting_wing_test.cpp, [fpnewton_slow]).
/// Measured (Release, one core): the sphere at R/16 (61804 cells), M 0.5, from the freestream:
/// 0 → 0.15 → 0.35 → 0.5, 51 Picard iterations, 3.4 s (the fixed 0.1 steps: 72, 5.2 s).

#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "storesep/aero/full_potential/field_solver.hpp"
#include "storesep/core/error.hpp"

namespace storesep::aero::full_potential {

struct continuation_settings {
  double start_mach = 0.0;     ///< the first solve's M∞
  double initial_step = 0.1;   ///< the first Mach step
  double min_step = 0.01;      ///< below this the continuation stops (step_underflow)
  double max_step = 0.2;       ///< the growth's cap
  double growth = 1.5;         ///< the step's factor after a fast step
  int fast_iterations = 15;    ///< a step converged in at most this many Picard iterations is fast
  int max_iterations = 2000;   ///< Picard iterations of all solves together (iteration_budget)
  std::optional<density_bias> start_bias;  ///< none: every step at the target's bias

  void validate(const std::string& path) const {
    require(start_mach >= 0.0 && start_mach < 1.0, path + ".start_mach", start_mach, "in [0, 1)");
    require(initial_step > 0.0 && std::isfinite(initial_step), path + ".initial_step", initial_step, "> 0");
    require(min_step > 0.0 && min_step <= initial_step, path + ".min_step", min_step,
            "in (0, initial_step = " + storesep::detail::to_text(initial_step) + "]");
    require(max_step >= initial_step && std::isfinite(max_step), path + ".max_step", max_step,
            ">= initial_step = " + storesep::detail::to_text(initial_step));
    require(growth >= 1.0 && std::isfinite(growth), path + ".growth", growth, ">= 1");
    require(fast_iterations >= 0, path + ".fast_iterations", fast_iterations, ">= 0");
    require(max_iterations >= 1, path + ".max_iterations", max_iterations, ">= 1");
    if (start_bias) {
      require(start_bias->coefficient >= 0.0, path + ".start_bias.coefficient", start_bias->coefficient, ">= 0");
      require(start_bias->switching_mach > 0.0, path + ".start_bias.switching_mach", start_bias->switching_mach, "> 0");
    }
  }
};

enum class continuation_status { converged, step_underflow, iteration_budget };

/// One solve of the continuation.
struct continuation_step {
  double mach = 0.0;
  int iterations = 0;
  bool converged = false, diverged = false;
  double residual_drop = 1.0;
};

struct continuation_result {
  continuation_status status = continuation_status::step_underflow;
  double mach_reached = -1.0;  ///< M∞ of the solver's field (the last converged step; −1: none)
  int iterations = 0;          ///< Picard iterations (Newton steps in the Newton mode), all solves
  int rejected_steps = 0;
  field_diagnostics diagnostics;  ///< of the last converged solve (the field the solver holds)
  std::vector<continuation_step> steps;  ///< every solve, in order
  bool converged() const { return status == continuation_status::converged; }
  /// A one-line account (for a log or a failed check).
  std::string describe() const {
    std::ostringstream os;
    os << (status == continuation_status::converged         ? "converged"
           : status == continuation_status::step_underflow ? "stopped: Mach step below min_step"
                                                           : "stopped: iteration budget spent")
       << " at M " << mach_reached << " (" << steps.size() << " solves, " << rejected_steps << " rejected, "
       << iterations << " outer iterations)";
    return os.str();
  }
};

/// Continues `solver` to M∞ = `mach` with the bias `bias` (see the file comment).
inline continuation_result continue_to(field_solver& solver, double mach, density_bias bias,
                                       const continuation_settings& settings = {}) {
  settings.validate("continuation");
  require(mach >= settings.start_mach && mach < 1.0, "continuation.mach", mach,
          "in [start_mach = " + storesep::detail::to_text(settings.start_mach) + ", 1)");
  require(bias.coefficient >= 0.0, "continuation.bias.coefficient", bias.coefficient, ">= 0");
  require(bias.switching_mach > 0.0, "continuation.bias.switching_mach", bias.switching_mach, "> 0");
  auto bias_at = [&](double m) {
    if (!settings.start_bias || mach <= 0.0 || m >= mach) return bias;
    const double t = m / mach;
    const density_bias& b0 = *settings.start_bias;
    return density_bias{b0.coefficient + t * (bias.coefficient - b0.coefficient),
                        b0.switching_mach + t * (bias.switching_mach - b0.switching_mach)};
  };
  continuation_result out;
  const field_solver::field_state initial = solver.state();
  const double initial_mach = solver.settings().mach;
  const density_bias initial_bias = solver.settings().bias;
  std::optional<field_solver::field_state> saved;
  double step = settings.initial_step;
  double next = settings.start_mach;
  for (;;) {
    solver.set_conditions(next, bias_at(next));
    const field_diagnostics d = solver.solve();
    out.iterations += d.iterations;
    out.steps.push_back({next, d.iterations, d.converged, d.diverged, d.residual_drop});
    if (d.converged) {
      saved = solver.state();
      out.mach_reached = next;
      out.diagnostics = d;
      if (next >= mach) { out.status = continuation_status::converged; return out; }
      if (d.iterations <= settings.fast_iterations) step = std::min(settings.max_step, step * settings.growth);
    } else {
      ++out.rejected_steps;
      if (!saved) {  // the start itself failed: the solver's field and conditions as given
        solver.restore(initial);
        solver.set_conditions(initial_mach, initial_bias);
        out.status = continuation_status::step_underflow;
        return out;
      }
      solver.restore(*saved);  // back to the last converged field and its conditions
      solver.set_conditions(out.mach_reached, bias_at(out.mach_reached));
      step = 0.5 * (next - out.mach_reached);  // half the step that failed (it may have been cut to the target)
      if (step < settings.min_step) {
        out.status = continuation_status::step_underflow;
        return out;
      }
    }
    if (out.iterations >= settings.max_iterations) {
      out.status = continuation_status::iteration_budget;
      return out;
    }
    next = std::min(mach, out.mach_reached + step);
  }
}

}  // namespace storesep::aero::full_potential
