// Report 003 appendix B.1: a store dropped in a uniform gravitational field with no ejector and
// no aerodynamic load follows the exact parabola, for every integrator, independent of the step.
#include "support/rigid_body_cases.hpp"
#include "support/validation_figure.hpp"
#include "storesep/simulator.hpp"
#include "storesep/integrators/sixdof_split.hpp"
#include "storesep/integrators/adams_bashforth_moulton.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;

namespace {
template <class Integrator>
struct drop_policies : default_policies<double> {
  using integrator = Integrator;
};

template <class Integrator>
void check_free_fall(double dt) {
  using sim_t = simulator<drop_policies<Integrator>>;
  sim_t sim({.store = test::generic_store(), .flight = test::generic_flight(),
             .step_controller = stepping::fixed_step<double>(dt)});
  rigid_body_state<double> x0;
  x0.v_WB_W = Eigen::Vector3d(1.0, -2.0, 3.0);
  run_options o;
  o.end_time = 0.5;
  const auto r = sim.run(x0, o);
  const double T = 0.5, g = units::standard_gravity;
  const Eigen::Vector3d p_exact(1.0 * T, -2.0 * T, 3.0 * T + 0.5 * g * T * T);
  const Eigen::Vector3d v_exact(1.0, -2.0, 3.0 + g * T);
  CHECK(r.status == run_status::reached_end_time);
  CHECK(r.t == Approx(T).margin(0));
  // Exact up to round-off: each step adds O(eps |x|), so after N = T/dt steps the error is
  // bounded by about 4 N eps max|x| (|x| < 10 here).
  const double tol = 4.0 * (T / dt + 1.0) * 2.2e-16 * 10.0;
  INFO("dt = " << dt << ", position error " << (r.state.p_WB_W - p_exact).norm() << ", velocity error "
                << (r.state.v_WB_W - v_exact).norm());
  const double worst = std::max((r.state.p_WB_W - p_exact).cwiseAbs().maxCoeff(),
                                (r.state.v_WB_W - v_exact).cwiseAbs().maxCoeff());
  test::validation_figure("Free fall (report 003 B.1)",
                          std::string(test::integrator_name<Integrator>()) + " at dt = " + test::number_text(dt) +
                              " s: largest position/velocity component error at 0.5 s",
                          worst, 0.0, tol, "m, m/s", "exact parabola; round-off bound 4 N eps |x|");
  CHECK_THAT(Eigen::Vector3d(r.state.p_WB_W), test::is_close_to<3>(p_exact, tol));
  CHECK_THAT(Eigen::Vector3d(r.state.v_WB_W), test::is_close_to<3>(v_exact, tol));
  CHECK_THAT(r.state.q_WB, test::equals_up_to_sign(Eigen::Quaterniond::Identity(), 1e-15));
}
}  // namespace

TEMPLATE_TEST_CASE("Free fall with no loads is exact for every integrator at any step (report 003 B.1)",
                   "[validation][integrators]", integrators::classic_rk4<double>,
                   integrators::three_quarter_rk2<double>, integrators::lie_rk4<double>,
                   integrators::dormand_prince54<double>, integrators::sixdof_split<double>,
                   integrators::adams_bashforth_moulton4<double>) {
  for (double dt : {1e-4, 1e-3, 0.01, 0.1}) check_free_fall<TestType>(dt);
}

}  // namespace STORESEP_UNITY_ID
