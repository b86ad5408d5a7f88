// Observed order of convergence of every integrator, within 0.2 of its design order (issue 2,
// section 7). The problem couples everything and is smooth:
//  - rotation of report 003 B.3's asymmetric body (full inertia tensor) from a tenth of its
//    initial rates, |ω| ≈ 5 rad/s;
//  - a force fixed in body axes, F_B = (2000, 500, −1000) N, so that the translation depends on
//    the attitude; gravity;
//  - a restoring moment M_B = k x̂_B × d_B (d_B = R_WBᵀ x̂_W, k = 5000 N m) that turns the store
//    axis towards the flight path, like static stability (`test::body_force_and_restoring_moment`):
//    the loads vary with the state, so the SIXDOF split (loads frozen over a step) shows its
//    design order 1, not the exactness it has for constant loads (report 003 B.1, B.2).
// Error of a run: the largest, over eight sample times in [0, 1 s], of the position [m],
// velocity [m/s], attitude (|rminus| [rad]) and rate [rad/s] errors against a reference run of
// lie_dormand_prince54 with h = 1/4096 s. Its truncation error, about C|ω|T(|ω|h)⁵ with
// C = 1/3600, is below 1e-15; a test below checks that it is converged (a run with twice its
// step is within 1e-12 of it), a decade below the smallest error measured (1.3e-11).
// Observed order p = log2(e(h)/e(h/2)) at steps in the asymptotic range and with errors above
// 1e-11.
#include "support/rigid_body_cases.hpp"
#include "support/validation_figure.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;

namespace {

constexpr double end_time = 1.0;    // [s]
constexpr std::size_t samples = 8;  // sample times k T / 8

using test::coupled_user_loads;

template <class Integrator>
using coupled_policies = test::case_policies<Integrator, stepping::fixed_step<double>,
                                             aero::no_aero<double>, coupled_user_loads>;

/// The states at the sample times of a run with `steps` fixed steps (a multiple of `samples`).
template <class Integrator>
std::vector<rigid_body_state<double>> sampled_run(std::size_t steps) {
  REQUIRE(steps % samples == 0);
  simulator<coupled_policies<Integrator>> sim(
      {.store = test::report003_asymmetric_body(),
       .flight = test::generic_flight(),
       .step_controller = stepping::fixed_step<double>(end_time / static_cast<double>(steps)),
       .user_loads = coupled_user_loads(test::body_force_and_restoring_moment{})});
  rigid_body_state<double> x0;
  x0.v_WB_W = vec3<double>(0.0, 0.0, 1.0);
  x0.w_WB_B = 0.1 * test::report003_asymmetric_rates_B();
  run_options o;
  o.end_time = end_time;
  std::vector<rigid_body_state<double>> states;
  const std::size_t stride = steps / samples;
  auto sampler = [&](const step_sample<double>& s) {
    if (s.step % stride == 0) states.push_back(s.state);
  };
  const run_result<double> r = sim.run(x0, o, sampler);
  REQUIRE(r.status == run_status::reached_end_time);
  REQUIRE(r.accepted_steps == steps);
  REQUIRE(states.size() == samples + 1);
  return states;
}

const std::vector<rigid_body_state<double>>& reference() {
  static const std::vector<rigid_body_state<double>> ref =
      sampled_run<integrators::lie_dormand_prince54<double>>(4096);
  return ref;
}

test::state_difference run_error(const std::vector<rigid_body_state<double>>& states) {
  test::state_difference e;
  for (std::size_t i = 0; i < states.size(); ++i)
    e.take_max(test::difference(states[i], reference()[i]));
  return e;
}

/// Design order and the coarser of the two steps (as a step count over 1 s) per integrator.
template <class Integrator>
struct order_case;
// clang-format off
template <> struct order_case<integrators::classic_rk4<double>> { static constexpr int order = 4; static constexpr std::size_t steps = 64; };
template <> struct order_case<integrators::lie_rk4<double>> { static constexpr int order = 4; static constexpr std::size_t steps = 64; };
template <> struct order_case<integrators::three_quarter_rk2<double>> { static constexpr int order = 2; static constexpr std::size_t steps = 256; };
template <> struct order_case<integrators::dormand_prince54<double>> { static constexpr int order = 5; static constexpr std::size_t steps = 96; };
template <> struct order_case<integrators::lie_dormand_prince54<double>> { static constexpr int order = 5; static constexpr std::size_t steps = 96; };
template <> struct order_case<integrators::adams_bashforth_moulton4<double>> { static constexpr int order = 4; static constexpr std::size_t steps = 128; };
template <> struct order_case<integrators::sixdof_split<double>> { static constexpr int order = 1; static constexpr std::size_t steps = 512; };
// clang-format on

}  // namespace

TEMPLATE_TEST_CASE(
    "Every integrator converges at its design order on a coupled rotation-translation problem "
    "with state-dependent loads",
    "[validation][convergence_order][integrators]", integrators::classic_rk4<double>,
    integrators::lie_rk4<double>, integrators::three_quarter_rk2<double>,
    integrators::dormand_prince54<double>, integrators::lie_dormand_prince54<double>,
    integrators::adams_bashforth_moulton4<double>, integrators::sixdof_split<double>) {
  using c = order_case<TestType>;
  const test::state_difference coarse = run_error(sampled_run<TestType>(c::steps));
  const test::state_difference fine = run_error(sampled_run<TestType>(2 * c::steps));
  const test::state_difference finer = run_error(sampled_run<TestType>(4 * c::steps));
  const double p1 = std::log2(coarse.max() / fine.max());
  const double p2 = std::log2(fine.max() / finer.max());
  WARN(test::integrator_name<TestType>()
       << " (design order " << c::order << "): error " << coarse.max() << ", " << fine.max() << ", "
       << finer.max() << " at h = 1/" << c::steps << ", 1/" << 2 * c::steps << ", 1/"
       << 4 * c::steps << " s; observed order " << p1 << ", " << p2
       << " (position, velocity, attitude, rate errors at the finest step: " << finer.position
       << " m, " << finer.velocity << " m/s, " << finer.attitude << " rad, "
       << finer.angular_velocity << " rad/s)");
  {
    const std::string name = test::integrator_name<TestType>();
    const char* src = "reference run lie_dormand_prince54, h = 1/4096 s";
    const char* group = "Integrators: convergence order, coupled problem";
    const std::size_t steps[] = {c::steps, 2 * c::steps, 4 * c::steps};
    const double errors[] = {coarse.max(), fine.max(), finer.max()};
    for (int i = 0; i < 3; ++i)
      test::validation_figure(group, name + " error at h = 1/" + std::to_string(steps[i]) + " s", errors[i], 0.0,
                              test::not_asserted, "", src,
                              test::figure_series{"error vs step: " + name, "h [s]",
                                                  end_time / static_cast<double>(steps[i])});
    test::validation_figure(group, name + " observed order (h = 1/" + std::to_string(c::steps) + ", 1/" +
                                       std::to_string(2 * c::steps) + ")",
                            p1, c::order, 0.2, "", "design order");
    test::validation_figure(group, name + " observed order (h = 1/" + std::to_string(2 * c::steps) + ", 1/" +
                                       std::to_string(4 * c::steps) + ")",
                            p2, c::order, 0.2, "", "design order");
    test::validation_figure(group, name + " observed attitude order", std::log2(coarse.attitude / fine.attitude),
                            c::order, 0.2, "", "design order");
  }
  CHECK(finer.max() > 1e-11);  // above round-off
  CHECK(std::abs(p1 - c::order) <= 0.2);
  CHECK(std::abs(p2 - c::order) <= 0.2);
  // The attitude converges at the design order too (the norm includes it, but the rate error
  // dominates it, so check it on its own, at the pair of steps where it is above 1e-11).
  CHECK(fine.attitude > 1e-11);
  CHECK(std::abs(std::log2(coarse.attitude / fine.attitude) - c::order) <= 0.2);
}

TEST_CASE("The reference solution of the convergence study is converged to 1e-12",
          "[validation][convergence_order]") {
  const std::vector<rigid_body_state<double>> half =
      sampled_run<integrators::lie_dormand_prince54<double>>(2048);
  const double change = run_error(half).max();
  WARN("lie_dormand_prince54 at h = 1/2048 s differs from the reference (1/4096 s) by " << change);
  // The 1/2048 run's own error is 2^5 times the reference's: the reference is within change/31.
  test::validation_figure("Integrators: convergence order, coupled problem",
                          "reference solution converged: change from h = 1/2048 to 1/4096 s", change, 0.0, 1e-12,
                          "", "self-convergence of lie_dormand_prince54");
  CHECK(change < 1e-12);
}

}  // namespace STORESEP_UNITY_ID
