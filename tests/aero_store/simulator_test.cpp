// The slender-body policy in the simulator: the generic finned store (report 003 Table 1) dropped
// at Mach 0.95 in a uniform flowfield weathercocks; its pitch oscillation has the frequency
// omega_n = sqrt(-C_m_alpha q S d / I_yy) that the model's own C_m_alpha predicts.
#include <cmath>
#include <numbers>
#include <vector>

#include "store_query.hpp"
#include "storesep/aero/flowfield/uniform_flowfield.hpp"
#include "storesep/aero/slender_body_aero.hpp"
#include "storesep/aero/store/generic_store.hpp"
#include "storesep/simulator.hpp"
#include "support/helpers.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;

namespace {
using model_t = aero::slender_body_aero<double, aero::uniform_flowfield>;
struct slender_policies : default_policies<double> {
  using aero_model = model_t;
};
using sim_t = simulator<slender_policies>;

struct pitch_history {
  std::vector<double> t, q, theta;
};

pitch_history drop(double end_time, double q0) {
  const auto f = test::generic_flight();
  sim_t sim({.store = test::generic_store(),
             .flight = f,
             .aero = model_t(aero::generic_store_geometry(), 0.3, {}, aero::uniform_flowfield(f.airspeed)),
             .step_controller = stepping::fixed_step<double>(1e-3)});
  rigid_body_state<double> x0;
  x0.w_WB_B = Eigen::Vector3d(0, q0, 0);
  run_options o;
  o.end_time = end_time;
  pitch_history h;
  const auto r = sim.run(x0, o, [&](const step_sample<double>& s) {
    h.t.push_back(s.t);
    h.q.push_back(s.state.w_WB_B.y());
    const Eigen::Vector3d nose_W = s.state.q_WB * Eigen::Vector3d::UnitX();
    h.theta.push_back(std::atan2(-nose_W.z(), nose_W.x()));
  });
  REQUIRE(r.status == run_status::reached_end_time);
  return h;
}

/// Times where q goes from > 0 to ≤ 0 (linear interpolation in the 1 ms steps).
std::vector<double> downward_crossings(const pitch_history& h) {
  std::vector<double> out;
  for (std::size_t i = 1; i < h.q.size(); ++i)
    if (h.q[i - 1] > 0 && h.q[i] <= 0)
      out.push_back(h.t[i - 1] + (h.t[i] - h.t[i - 1]) * h.q[i - 1] / (h.q[i - 1] - h.q[i]));
  return out;
}

double predicted_natural_frequency() {
  const auto f = test::generic_flight();
  const auto mp = test::generic_store();
  const model_t m(aero::generic_store_geometry(), 0.3, {}, aero::uniform_flowfield(f.airspeed));
  const double h = 1e-5;
  const double Cma = (test::coefficients_at(m, test::store_at(h), f, mp).Cm -
                      test::coefficients_at(m, test::store_at(-h), f, mp).Cm) / (2 * h);
  const auto ref = m.reference();
  return std::sqrt(-Cma * f.dynamic_pressure() * ref.area * ref.length / mp.inertia_B()(1, 1));
}
}  // namespace

TEST_CASE("The generic finned store dropped for 0.5 s at Mach 0.95 weathercocks: an initial pitch rate reverses at a quarter of the C_m_alpha period (slender-body policy)",
          "[aero_store][policy][simulator]") {
  const double q0 = 0.3;
  const auto h = drop(0.5, q0);
  const double wn = predicted_natural_frequency();
  const auto crossings = downward_crossings(h);
  REQUIRE(!crossings.empty());
  // q ≈ q_g + (q0 − q_g) cos ω t with the flight-path rate q_g = −g/V ≈ −0.034 rad/s that
  // gravity imposes: the first crossing is at acos(−q_g/(q0 − q_g))/ω = (π/2 − 0.10)/ω,
  // about 6.5 % before T/4; 10 % covers it and the damping.
  CHECK(crossings.front() == Approx(0.5 * std::numbers::pi / wn).epsilon(0.10));
  // Bounded and turned round: the pitch rate stays below its initial value and is negative at
  // the end (nose going down towards the relative wind), the attitude peaked near q0/ω.
  double q_max = 0, theta_max = 0;
  for (std::size_t i = 0; i < h.q.size(); ++i) {
    q_max = std::max(q_max, h.q[i]);
    theta_max = std::max(theta_max, h.theta[i]);
  }
  CHECK(q_max <= q0 * (1 + 1e-12));
  CHECK(h.q.back() < 0.0);
  CHECK(theta_max == Approx(q0 / wn).epsilon(0.15));
}

TEST_CASE("The pitch oscillation of the dropped generic store has the natural frequency sqrt(-C_m_alpha q S d / I_yy) within 2 % (slender-body policy)",
          "[aero_store][policy][simulator]") {
  const auto h = drop(1.5, 0.3);
  const auto crossings = downward_crossings(h);
  REQUIRE(crossings.size() >= 2);
  // One full period between successive downward crossings: a slowly varying offset from
  // gravity shifts both alike. Expected differences: damping (ζ ≈ 0.03 → 0.05 %), heave
  // coupling Z_α M_q (≈ 0.1 %), the viscous crossflow's α|α| and the crossings' linear
  // interpolation (< 1e-5 s): 2 % is generous.
  const double period = crossings[1] - crossings[0];
  const double wn = predicted_natural_frequency();
  INFO("measured omega " << 2 * std::numbers::pi / period << " rad/s, predicted " << wn);
  CHECK(2 * std::numbers::pi / period == Approx(wn).epsilon(0.02));
}

}  // namespace STORESEP_UNITY_ID
