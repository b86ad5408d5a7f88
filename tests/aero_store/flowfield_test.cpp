// The slender-body policy reads the aircraft flowfield through aircraft axes A: a uniform
// perturbation in A acts on body and fins exactly like the equivalent change of the store's own
// air-relative velocity (the frame chain W -> A -> B of aircraft_axes.hpp and slender_body_aero.hpp).
#include <cmath>
#include <numbers>

#include "store_query.hpp"
#include "storesep/aero/flowfield/uniform_flowfield.hpp"
#include "storesep/aero/slender_body_aero.hpp"
#include "storesep/aero/store/generic_store.hpp"
#include "support/helpers.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;

namespace {
/// A constant perturbation velocity in A.
struct constant_perturbation {
  double V = 0;
  Eigen::Vector3d u_A = Eigen::Vector3d::Zero();
  Eigen::Vector3d perturbation_velocity(const Eigen::Vector3d&) const { return u_A; }
  void perturbation_velocities(const Eigen::Matrix3Xd& pts, Eigen::Matrix3Xd& out) const {
    out.resize(3, pts.cols());
    out.colwise() = u_A;
  }
  double freestream_speed() const { return V; }
};
}  // namespace

TEST_CASE("A uniform upwash and sidewash in aircraft axes load the finned store like the equivalent store velocity (frames W, A, B)",
          "[aero_store][policy][flowfield]") {
  auto f = test::flight_at_mach(0.2);
  f.angle_of_attack = 4 * std::numbers::pi / 180;  // aircraft incidence: A is pitched 4° in W
  const auto mp = test::generic_store();
  aero::carriage_placement carriage;
  carriage.cg_A = Eigen::Vector3d(-1.0, 2.5, 0.8);
  // Store rolled 20° and yawed 3° relative to the aircraft at carriage.
  carriage.attitude_AB = Eigen::Quaterniond(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitZ()) *
                                            Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitX()));
  const double V = f.airspeed;
  const Eigen::Vector3d u_A(0.0, 0.01 * V, -0.02 * V);  // outboard and upward
  aero::slender_body_options o;
  o.viscous.enabled = false;  // its cos(α/2) uses the store's own incidence, not the local one
  const auto g = aero::generic_store_geometry();
  const aero::slender_body_aero<double, constant_perturbation> in_field(g, 0.0, carriage, constant_perturbation{V, u_A}, o);
  const aero::slender_body_aero<double, aero::uniform_flowfield> free(g, 0.0, carriage, aero::uniform_flowfield(V), o);

  rigid_body_state<double> x = carriage.carriage_state(f);
  x.w_WB_B = Eigen::Vector3d(0.2, -0.1, 0.05);
  const auto c_field = test::coefficients_at(in_field, x, f, mp);
  // The same relative velocity from the store's own motion: v_WB_W = −C_WA u′_A.
  rigid_body_state<double> y = x;
  y.v_WB_W = -(aero::aircraft_from_flight_path(f.angle_of_attack, 0.0).transpose() * u_A);
  const auto c_free = test::coefficients_at(free, y, f, mp);
  INFO("CN " << c_field.CN << " / " << c_free.CN << ", Cm " << c_field.Cm << " / " << c_free.Cm);
  // Every station sees the same body-relative velocity. What differs: the store's own speed
  // (its Mach number sets the fins' C_Nα: ΔM/M ≈ 2e-3 changes C_Nα by ~2e-5 at M 0.2) and the
  // axial speed U of the slender-body term, which is the store's own: the perturbation's
  // component along the axis (here ≈ 5e-4 V from the 3° yaw) is left out of U, a first-order
  // simplification of the method. 1e-3 of each coefficient's scale covers both.
  const double scale = std::abs(c_free.CN) + std::abs(c_free.CY);
  CHECK(c_field.CN == Approx(c_free.CN).margin(1e-3 * scale));
  CHECK(c_field.CY == Approx(c_free.CY).margin(1e-3 * scale));
  CHECK(c_field.Cm == Approx(c_free.Cm).margin(1e-3 * (std::abs(c_free.Cm) + std::abs(c_free.Cn))));
  CHECK(c_field.Cn == Approx(c_free.Cn).margin(1e-3 * (std::abs(c_free.Cm) + std::abs(c_free.Cn))));
  CHECK(c_field.Cl == Approx(c_free.Cl).margin(1e-3 * std::abs(c_free.Cl) + 1e-12));
  // And it is not trivially zero: the perturbation changes the loads substantially.
  const auto c_none = test::coefficients_at(free, x, f, mp);
  CHECK(std::abs(c_field.CN - c_none.CN) > 0.05);
}

namespace {
/// An upwash that grows linearly outboard in A: w′_A = −k y_A (a spanwise upwash gradient).
struct spanwise_upwash {
  double V = 0, k = 0;
  Eigen::Vector3d perturbation_velocity(const Eigen::Vector3d& p) const {
    return Eigen::Vector3d(0, 0, -k * p.y());
  }
  void perturbation_velocities(const Eigen::Matrix3Xd& pts, Eigen::Matrix3Xd& out) const {
    out.resize(3, pts.cols());
    for (Eigen::Index i = 0; i < pts.cols(); ++i) out.col(i) = perturbation_velocity(pts.col(i));
  }
  double freestream_speed() const { return V; }
};
}  // namespace

TEST_CASE("A spanwise upwash gradient rolls the finned store through its differential panel loads, alike for + and x fins (fin_loads.hpp, hand computation)",
          "[aero_store][fins][flowfield]") {
  const auto f = test::flight_at_mach(0.5);
  const auto mp = test::generic_store();
  const double V = f.airspeed, k = 0.01 * V;  // upwash 1 % of V per metre outboard
  aero::slender_body_options o;
  o.viscous.enabled = false;
  for (auto arrangement : {geometry::fin_arrangement::plus, geometry::fin_arrangement::cross}) {
    auto g = aero::generic_store_geometry();
    g.fins[0].arrangement = arrangement;
    // Carriage on the aircraft's centre plane (y_A = 0), store aligned with A.
    const aero::slender_body_aero<double, spanwise_upwash> m(g, 0.0, {}, spanwise_upwash{V, k}, o);
    const auto c = test::coefficients_at(m, rigid_body_state<double>{}, f, mp);
    const auto& fs = m.fin_sets()[0];
    const double rho_cp = fs.control_point_radius;
    const double cn = aero::store::panel_normal_force_slope(fs.aspect_ratio, fs.tan_half_chord_sweep, 0.5);
    // Each panel at y = ρ sin φ sees the crossflow k ρ sin φ; its normal force, amplified by
    // K_W(B), has the roll arm ρ: summed over four panels (Σ sin² φ = 2),
    //   Cl = −2 K_W(B) C_Nα (S_p/S_ref) (k ρ_cp / V) (ρ_cp / L).
    const double Cl = -2 * fs.interference.wing_in_body * cn * (fs.panel_area / m.reference().area) *
                      (k * rho_cp / V) * (rho_cp / m.reference().length);
    // The panels' local speed differs from V by (kρ/V)² ≈ 1e-5: tolerance 1e-4.
    CHECK(c.Cl == Approx(Cl).epsilon(1e-4));
    CHECK(c.Cl < 0.0);  // more upwash outboard on the right: right panel up, left down
    // The symmetric pair cancels in force: no net normal or side force from the fins.
    CHECK(std::abs(c.CN) < 1e-12);
    CHECK(std::abs(c.CY) < 1e-12);
  }
}

}  // namespace STORESEP_UNITY_ID
