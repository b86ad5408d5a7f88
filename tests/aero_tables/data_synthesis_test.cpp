// Synthesis of wind-tunnel and computed data, report 000 "Synthesis of computation and test
// data": the accuracy–interference increment parallelogram A21 − A11 = A22 − A12, and carriage
// data taken from the tunnel alone.
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <cmath>
#include <random>

#include "query_fixture.hpp"
#include "storesep/aero/constant_coefficients.hpp"
#include "storesep/aero/data_synthesis.hpp"
#include "storesep/aero/grid_table_aero.hpp"
#include "storesep/aero/stability_derivatives.hpp"
#include "storesep/core/euler_angles.hpp"
#include "storesep/simulator.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::aero;

namespace {
using vec6 = Eigen::Matrix<double, 6, 1>;

static_derivatives<double> tunnel_derivatives() {  // real flow: more normal force, separation
  static_derivatives<double> d;
  d.CA0 = 0.35;
  d.CA_alpha2 = 2.0;
  d.CN_alpha = 7.0;
  d.Cm_alpha = -10.0;
  d.CY_beta = -7.0;
  d.Cn_beta = 10.0;
  return d;
}
static_derivatives<double> cfd_freestream_derivatives() {  // inviscid: no skin friction
  static_derivatives<double> d;
  d.CA0 = 0.1;
  d.CN_alpha = 6.0;
  d.Cm_alpha = -12.0;
  d.CY_beta = -6.0;
  d.Cn_beta = 12.0;
  return d;
}

/// The computation near the aircraft: freestream inviscid aerodynamics plus an interference
/// that decays with the distance below carriage, tabulated over (dz, alpha, beta).
template <class Scalar = double>
grid_table_aero<Scalar> cfd_interference() {
  const static_stability_model<double> free(cfd_freestream_derivatives(), test::generic_reference());
  const auto table = rectilinear_table<6>::sample(
      "aero.cfd",
      {table_axis("dz", {-0.5, 0.0, 0.25, 0.5, 1.0, 2.0, 4.0}, out_of_range::clamp),
       table_axis("alpha", {-0.4, -0.1, 0.0, 0.1, 0.4}), table_axis("beta", {-0.4, 0.0, 0.4})},
      [&](std::span<const double> p) {
        const double fade = std::exp(-std::max(p[0], 0.0));
        vec6 c = free.at(p[1], p[2]).as_vector();
        c(2) += -0.5 * fade;   // suction toward the wing: CN down
        c(4) += 0.3 * fade;    // nose-up interference moment
        c(5) += 0.05 * fade;
        return c;
      });
  return grid_table_aero<Scalar>(table, test::generic_reference<Scalar>());
}

aero_coefficients<double> carriage_data() {
  return {0.5, 0.01, -0.8, 0.002, 0.45, 0.04};
}

/// An observer that keeps (distance from carriage, coefficients) of every step.
struct collect {
  static constexpr bool needs_loads = true;
  std::vector<std::pair<double, vec6>>* out;
  void operator()(const step_sample<double>& s) const {
    out->emplace_back(s.state.p_WB_W.norm(), s.loads->coefficients.as_vector());
  }
};

auto make_synthesis(double blend_radius) {
  return make_data_synthesis<double>(
      static_stability_model<double>(tunnel_derivatives(), test::generic_reference()),
      cfd_interference(),
      static_stability_model<double>(cfd_freestream_derivatives(), test::generic_reference()),
      constant_coefficients<double>(carriage_data(), test::generic_reference()), blend_radius);
}
}  // namespace

TEST_CASE("Synthesised data satisfy the accuracy-interference increment parallelogram A21 - A11 = A22 - A12 (report 000)",
          "[aero][synthesis]") {
  const auto syn = make_synthesis(0.3);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> dz(0.3, 3.0), ang(-0.2, 0.2), vel(-5.0, 5.0);
  test::query_fixture<> fx;
  double worst_interference = 0.0, worst_accuracy = 0.0, largest_increment = 0.0;
  for (int n = 0; n < 300; ++n) {
    fx.state.p_WB_W = Eigen::Vector3d(0.1 * vel(rng), 0.0, dz(rng));
    fx.state.q_WB = quaternion_from_euler(ang(rng), ang(rng), ang(rng));
    fx.state.v_WB_W = Eigen::Vector3d(vel(rng), vel(rng), vel(rng));
    const auto q = fx.query();
    if (fx.state.p_WB_W.norm() < 0.3) continue;  // beyond the blend radius only
    const vec6 A11 = syn.cfd_freestream().coefficients(q).as_vector();
    const vec6 A12 = syn.tunnel_freestream().coefficients(q).as_vector();
    const vec6 A21 = syn.cfd().coefficients(q).as_vector();
    const vec6 A22 = syn.coefficients(q).as_vector();
    worst_interference = std::max(worst_interference, ((A21 - A11) - (A22 - A12)).cwiseAbs().maxCoeff());
    worst_accuracy = std::max(worst_accuracy, ((A12 - A11) - (A22 - A21)).cwiseAbs().maxCoeff());
    largest_increment = std::max(largest_increment, (A21 - A11).cwiseAbs().maxCoeff());
  }
  INFO("interference increment up to " << largest_increment << "; parallelogram defects "
                                       << worst_interference << ", " << worst_accuracy);
  CHECK(largest_increment > 0.01);  // there is interference to carry
  // A22 = A12 + (A21 − A11) is two additions of numbers |C| < 5: the identity holds to
  // 4 roundings, 4 · 5 · eps ≈ 4.4e-15.
  CHECK(worst_interference <= 4.5e-15);
  CHECK(worst_accuracy <= 4.5e-15);
}

TEST_CASE("At carriage the synthesised model returns the tunnel's carriage data exactly, and the synthesis beyond the blend radius (report 000)",
          "[aero][synthesis][carriage]") {
  const double D = 0.4;
  const auto syn = make_synthesis(D);
  test::query_fixture<> fx;
  fx.state.q_WB = quaternion_from_euler(0.01, 0.03, -0.02);
  fx.state.v_WB_W = Eigen::Vector3d(0.5, -0.3, 2.0);
  fx.state.w_WB_B = Eigen::Vector3d(0.1, 0.2, -0.1);
  {
    const auto q = fx.query();
    CHECK(syn.coefficients(q).as_vector() == carriage_data().as_vector());  // bit for bit
  }
  const Eigen::Vector3d dir = Eigen::Vector3d(0.2, 0.1, 1.0).normalized();
  for (double r : {1.0000001 * D, 1.3 * D, 3.0 * D}) {
    fx.state.p_WB_W = r * dir;
    const auto q = fx.query();
    CHECK(syn.coefficients(q).as_vector() == syn.synthesised(q).as_vector());  // w = 1 exactly
  }
  // Halfway (w = 1/2 at r = D/√2): the mean of carriage and synthesis.
  fx.state.p_WB_W = D / std::sqrt(2.0) * dir;
  const auto q = fx.query();
  // u = r²/D² = 1/2 to a few roundings; S'(1/2) = 15/8, so w = 1/2 within ~1e-15.
  CHECK(syn.blend_weight(fx.state.p_WB_W) == Approx(0.5).epsilon(1e-14));
  const vec6 mid = 0.5 * (carriage_data().as_vector() + syn.synthesised(q).as_vector());
  CHECK_THAT(vec6(syn.coefficients(q).as_vector()), test::is_close_to<6>(mid, 1e-14));
}

TEST_CASE("The carriage blend weight rises smoothly from 0 at carriage to 1 at the blend radius (report 000)",
          "[aero][synthesis][carriage]") {
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  const double D = 0.5;
  const auto syn = make_data_synthesis<AD>(
      static_stability_model<AD>(static_derivatives<AD>{}, test::generic_reference<AD>()),
      cfd_interference<AD>(),
      static_stability_model<AD>(static_derivatives<AD>{}, test::generic_reference<AD>()),
      constant_coefficients<AD>(aero_coefficients<AD>{}, test::generic_reference<AD>()), D);
  auto weight = [&](double r) {
    const AD w = syn.blend_weight(vec3<AD>(AD(0.0), AD(0.0), AD(r, 1, 0)));
    return std::pair{w.value(), w.derivatives()(0)};
  };
  double previous = -1.0;
  for (int i = 0; i <= 100; ++i) {
    const auto [w, dw] = weight(D * i / 100.0);
    CHECK(w >= previous);  // monotone
    CHECK(dw >= 0.0);
    previous = w;
  }
  CHECK(weight(0.0).first == 0.0);
  CHECK(weight(0.0).second == 0.0);  // flat at carriage, no √ singularity for dual numbers
  CHECK(weight(D).first == 1.0);
  // C¹ at the radius: S'(1) = 0, so just inside dw/dr → 0 like (1 − u)²: at r = 0.999 D,
  // dw/dr = 30 u² (1 − u)² · 2r/D² ≈ 30 · 4e-6 · 4 ≈ 5e-4.
  CHECK(weight(0.999 * D).second < 1e-3);
  CHECK(weight(1.001 * D).second == 0.0);
  // The steepest rise is near r = D/√2 (u = 1/2): dw/dr = 30/16 · 2r/D² = 3.75/(√2 D).
  CHECK(weight(D / std::sqrt(2.0)).second == Approx(30.0 / 16.0 * 2.0 / (std::sqrt(2.0) * D)).epsilon(1e-12));
}

TEST_CASE("Sources with their own reference geometry are referred to the tunnel's S and L in the synthesis",
          "[aero][synthesis]") {
  const aero_coefficients<double> c{0.1, 0.2, 0.3, 0.04, 0.05, 0.06};
  const auto ref = test::generic_reference();
  const reference_geometry<double> cfd_ref{2.0 * ref.area, 0.25 * ref.length};
  const auto syn = make_data_synthesis<double>(
      constant_coefficients<double>(aero_coefficients<double>{}, ref),
      constant_coefficients<double>(c, cfd_ref),
      constant_coefficients<double>(aero_coefficients<double>{}, ref),
      constant_coefficients<double>(aero_coefficients<double>{}, ref), 0.1);
  test::query_fixture<> fx;
  fx.state.p_WB_W = Eigen::Vector3d(0, 0, 1.0);
  const aero_coefficients<double> s = syn.coefficients(fx.query());
  // Same force: q S_cfd C = q S C'; same moment: q S_cfd L_cfd C = q S L C'.
  CHECK(s.CN == Approx(0.3 * 2.0).epsilon(1e-15));
  CHECK(s.CA == Approx(0.1 * 2.0).epsilon(1e-15));
  CHECK(s.Cm == Approx(0.05 * 0.5).epsilon(1e-15));
  CHECK(syn.reference().area == ref.area);
}

TEST_CASE("A synthesised model flies in the simulator from the tunnel's carriage loads, its load continuous through the blend (report 000)",
          "[aero][synthesis][validation]") {
  using model_t = decltype(make_synthesis(0.3));
  struct policies : default_policies<double> {
    using aero_model = model_t;
  };
  auto fly = [](double dt, std::vector<std::pair<double, vec6>>& loads) {
    simulator<policies> sim({.store = test::generic_store(), .flight = test::generic_flight(),
                             .aero = make_synthesis(0.3),
                             .step_controller = stepping::fixed_step<double>(dt)});
    run_options o;
    o.end_time = 0.4;
    return sim.run(rigid_body_state<double>{}, o, collect{&loads});
  };
  std::vector<std::pair<double, vec6>> coarse, fine;
  const auto r = fly(1e-3, coarse);
  (void)fly(5e-4, fine);
  REQUIRE(r.status == run_status::reached_end_time);
  CHECK(coarse.front().second == carriage_data().as_vector());
  CHECK(r.state.p_WB_W.z() > 0.3);  // it left the blend zone
  // A continuous load changes by O(dt) from one step to the next: halving dt halves the largest
  // step-to-step change. A jump (a switch from carriage data to synthesis) would not shrink.
  auto largest_jump = [](const std::vector<std::pair<double, vec6>>& l) {
    double j = 0.0;
    for (std::size_t i = 1; i < l.size(); ++i)
      j = std::max(j, (l[i].second - l[i - 1].second).cwiseAbs().maxCoeff());
    return j;
  };
  const double jc = largest_jump(coarse), jf = largest_jump(fine);
  INFO("largest step-to-step change of a coefficient: " << jc << " (1 ms), " << jf << " (0.5 ms)");
  CHECK(jc / jf == Approx(2.0).margin(0.2));
}

TEST_CASE("A blend radius that is not positive and finite is refused with invalid_input naming it",
          "[aero][synthesis][input]") {
  for (double D : {0.0, -1.0, std::nan(""), double(INFINITY)})
    CHECK(test::invalid_input_from([&] { (void)make_synthesis(D); }).field() ==
          "aero.synthesis.blend_radius");
}

namespace {
/// A source with one event (fins that open at t_open, report 004), to check hook forwarding.
struct fins_opening {
  using policy_kind = aero_model_tag;
  double t_open = 0.05;
  bool open = false;
  aero_coefficients<double> coefficients(const load_query<double>&) const {
    aero_coefficients<double> c;
    c.Cm = open ? -0.2 : 0.0;
    return c;
  }
  reference_geometry<double> reference() const { return test::generic_reference(); }
  std::size_t event_count() const { return 1; }
  std::string_view event_name(std::size_t) const { return "fins open"; }
  double event_function(std::size_t, double t, const rigid_body_state<double>&) const {
    return open ? 1.0 : t_open - t;
  }
  void on_event(std::size_t, double, rigid_body_state<double>&) { open = true; }
};
}  // namespace

TEST_CASE("A synthesis forwards its sources' hooks: a damped source and a source with an event (report 004 fins) compose",
          "[aero][synthesis][hooks]") {
  const auto ref = test::generic_reference();
  const auto damped = with_rate_damping<double, static_stability_model<double>>(
      static_stability_model<double>(tunnel_derivatives(), ref), {0.0, -100.0, 0.0});
  auto syn = make_data_synthesis<double>(
      damped, fins_opening{},
      static_stability_model<double>(static_derivatives<double>{}, ref),
      constant_coefficients<double>(aero_coefficients<double>{}, ref), 0.2);
  struct policies : default_policies<double> {
    using aero_model = decltype(syn);
  };
  simulator<policies> sim({.store = test::generic_store(), .flight = test::generic_flight(),
                           .aero = syn, .step_controller = stepping::fixed_step<double>(1e-3)});
  run_options o;
  o.end_time = 0.1;
  const auto r = sim.run(rigid_body_state<double>{}, o);
  REQUIRE(r.events.size() == 1);
  CHECK(r.events[0].name == "fins open");
  CHECK(r.events[0].t == Approx(0.05).margin(1e-9));
  CHECK(sim.aero_model().cfd().open);
}

}  // namespace STORESEP_UNITY_ID
