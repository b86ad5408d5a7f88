// Slender-body theory of bodies alone (Munk, NACA Report 184; Nielsen, "Missile Aerodynamics"):
// C_Nα = 2 on the base area, centres of pressure from the volume, no load on a cylinder, and the
// apparent-mass plus buoyancy loads in a nonuniform stream (aero/store/slender_body.hpp eq. 1).
#include <cmath>
#include <numbers>

#include "store_query.hpp"
#include "storesep/aero/flowfield/uniform_flowfield.hpp"
#include "storesep/aero/slender_body_aero.hpp"
#include "support/helpers.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using aero::slender_body_aero;
using aero::uniform_flowfield;

namespace {
constexpr double pi = std::numbers::pi;

/// Potential-flow options: no viscous crossflow, nothing else changes in a uniform stream.
aero::slender_body_options potential_only() {
  aero::slender_body_options o;
  o.viscous.enabled = false;
  return o;
}

geometry::store_geometry body_only(geometry::body_of_revolution b, double reference_area = 0) {
  geometry::store_geometry g;
  g.body = std::move(b);
  g.reference_area = reference_area;
  return g;
}

slender_body_aero<double, uniform_flowfield> model_of(const geometry::store_geometry& g,
                                                       const flight_condition<double>& f,
                                                       aero::slender_body_options o) {
  return {g, 0.0, {}, uniform_flowfield(f.airspeed), o};
}

double cn_alpha(const slender_body_aero<double, uniform_flowfield>& m,
                const flight_condition<double>& f, const mass_properties<double>& mp) {
  const double h = 1e-5;
  return (test::coefficients_at(m, test::store_at(h), f, mp).CN -
          test::coefficients_at(m, test::store_at(-h), f, mp).CN) /
         (2 * h);
}
}  // namespace

TEST_CASE("A pointed body of revolution has C_N_alpha = 2 per radian on its base area (Munk, slender-body theory)",
          "[aero_store][slender_body]") {
  const auto f = test::flight_at_mach(0.5);
  const auto mp = test::cg_at(0.4);
  geometry::body_of_revolution cone, ogive_cylinder, boattailed;
  cone.conical_nose(1.0, 0.1);
  ogive_cylinder.tangent_ogive_nose(0.3, 0.05).cylinder(0.7);
  boattailed.tangent_ogive_nose(0.3, 0.05).cylinder(0.5).frustum(0.2, 0.03);
  for (const auto* b : {&cone, &ogive_cylinder}) {
    const auto g = body_only(*b, b->base_area());
    const auto m = model_of(g, f, potential_only());
    // The model's CN = 2 sin α cos α exactly, so the central difference with h = 1e-5 is
    // 2 (1 − (2h)²/6) = 2 − 1.3e-10; 1e-9 leaves room for round-off of (CN(h) − CN(−h)) / 2h.
    CHECK(cn_alpha(m, f, mp) == Approx(2.0).epsilon(1e-9));
    // At 10 degrees the slender-body load with the exact kinematics is S_b sin 2α (Munk).
    CHECK(test::coefficients_at(m, test::store_at(10 * pi / 180), f, mp).CN ==
          Approx(std::sin(20 * pi / 180)).epsilon(1e-12));
  }
  // A boattailed body in pure slender-body theory: 2 on the base area, the boattail's negative
  // load included; with the default the load stops at the maximum area (2 S_max / S_b).
  aero::slender_body_options pure = potential_only();
  pure.afterbody = aero::store::afterbody_loading::slender_body_to_base;
  const auto g = body_only(boattailed, boattailed.base_area());
  CHECK(cn_alpha(model_of(g, f, pure), f, mp) == Approx(2.0).epsilon(1e-9));
  CHECK(cn_alpha(model_of(g, f, potential_only()), f, mp) ==
        Approx(2.0 * boattailed.max_area() / boattailed.base_area()).epsilon(1e-9));
}

TEST_CASE("The centre of pressure of a cone is at 2/3 of its length and of a tangent ogive-cylinder at l - V/S_base (slender-body theory)",
          "[aero_store][slender_body]") {
  const auto f = test::flight_at_mach(0.3);
  const auto at_nose = test::cg_at(0.0);  // moments about the nose tip: x_cp = −Cm L / CN
  const double alpha = 2.0 * pi / 180;
  SECTION("cone") {
    geometry::body_of_revolution cone;
    cone.conical_nose(1.2, 0.15);
    const auto g = body_only(cone);
    const auto c = test::coefficients_at(model_of(g, f, potential_only()), test::store_at(alpha), f, at_nose);
    const double x_cp = -c.Cm * g.reference_length_or_default() / c.CN;
    // S(x) is quadratic on the cone, so the 6-point Gauss rule integrates eq. (3) exactly:
    // only round-off remains.
    CHECK(x_cp == Approx(2.0 / 3.0 * 1.2).epsilon(1e-12));
  }
  SECTION("tangent ogive-cylinder") {
    const double ln = 0.5, R = 0.08, lc = 0.9;
    geometry::body_of_revolution b;
    b.tangent_ogive_nose(ln, R).cylinder(lc);
    const auto g = body_only(b);
    const auto c = test::coefficients_at(model_of(g, f, potential_only()), test::store_at(alpha), f, at_nose);
    const double x_cp = -c.Cm * g.reference_length_or_default() / c.CN;
    const double volume = test::tangent_ogive_volume(ln, R) + pi * R * R * lc;  // closed form
    const double expected = (ln + lc) - volume / (pi * R * R);
    // The ogive's S(x) is not polynomial; 6 Gauss points per segment integrate it to about
    // 1e-9 of the volume (checked against the closed form), i.e. 1e-9 of the length here.
    CHECK(x_cp == Approx(expected).epsilon(1e-8));
    // The cylinder adds length and volume in equal measure: the ogive alone has the same x_cp.
    CHECK(expected == Approx(ln - test::tangent_ogive_volume(ln, R) / (pi * R * R)).epsilon(1e-12));
  }
}

TEST_CASE("A cylinder in a uniform stream carries no slender-body load; with viscous crossflow on, that is its only load (slender-body theory; Jorgensen NASA TR R-474)",
          "[aero_store][slender_body]") {
  const auto f = test::flight_at_mach(0.6);
  const auto mp = test::cg_at(0.5);
  const double ln = 0.4, R = 0.06, lc = 1.1, alpha = 15 * pi / 180;
  geometry::body_of_revolution nose_only, with_cylinder;
  nose_only.tangent_ogive_nose(ln, R);
  with_cylinder.tangent_ogive_nose(ln, R).cylinder(lc);
  const double S_ref = pi * R * R;
  auto opts = potential_only();
  const auto a = model_of(body_only(nose_only, S_ref), f, opts);
  const auto b = model_of(body_only(with_cylinder, S_ref), f, opts);
  const auto ca = test::coefficients_at(a, test::store_at(alpha), f, mp);
  const auto cb = test::coefficients_at(b, test::store_at(alpha), f, mp);
  // Viscous crossflow off: the cylinder adds nothing, force or moment (exact in eq. 2, 3).
  CHECK(cb.CN == Approx(ca.CN).epsilon(1e-13));
  CHECK(cb.Cm == Approx(ca.Cm).epsilon(1e-12));

  // Section loads on the cylinder: zero without viscous crossflow.
  const std::vector<double> on_cylinder = {ln + 0.1, ln + 0.5, ln + 1.0};
  const test::owned_query oq(test::store_at(alpha), f, mp);
  for (const auto& s : b.body_load_distribution(oq.query(), on_cylinder)) {
    CHECK(std::abs(s.dCN_dx) < 1e-12);
    CHECK(std::abs(s.dCY_dx) < 1e-12);
  }

  // Viscous crossflow on (same η for both bodies): the difference is the cylinder's crossflow
  // drag η C_dc(M sin α) (2 R l_c / S_ref) sin² α alone, and its section load η C_dc 2R sin²α / S_ref.
  opts.viscous.enabled = true;
  opts.viscous.eta = 0.7;
  const auto av = model_of(body_only(nose_only, S_ref), f, opts);
  const auto bv = model_of(body_only(with_cylinder, S_ref), f, opts);
  const double s2 = std::sin(alpha) * std::sin(alpha);
  const double cdc = aero::store::crossflow_drag_coefficient(0.6 * std::sin(alpha));
  const double expected = 0.7 * cdc * (2 * R * lc / S_ref) * s2;
  const double dCN = test::coefficients_at(bv, test::store_at(alpha), f, mp).CN -
                     test::coefficients_at(av, test::store_at(alpha), f, mp).CN;
  // Exact but for round-off: the cylinder's r is constant, Gauss integrates it exactly.
  CHECK(dCN == Approx(expected).epsilon(1e-10));
  for (const auto& s : bv.body_load_distribution(oq.query(), on_cylinder))
    CHECK(s.dCN_dx == Approx(0.7 * cdc * 2 * R * s2 / S_ref).epsilon(1e-10));
}

namespace {
/// A synthetic aircraft flowfield: an upwash that grows linearly along the store's axis,
/// w′_A = −(w0 + k ξ), ξ = x_nose_A − x_A (aft along the store, which is aligned with A).
struct linear_upwash {
  double V = 0, x_nose_A = 0, w0 = 0, k = 0;
  Eigen::Vector3d perturbation_velocity(const Eigen::Vector3d& p) const {
    return Eigen::Vector3d(0, 0, -(w0 + k * (x_nose_A - p.x())));
  }
  void perturbation_velocities(const Eigen::Matrix3Xd& pts, Eigen::Matrix3Xd& out) const {
    out.resize(3, pts.cols());
    for (Eigen::Index i = 0; i < pts.cols(); ++i) out.col(i) = perturbation_velocity(pts.col(i));
  }
  double freestream_speed() const { return V; }
};
static_assert(aero::AircraftFlowfield<linear_upwash>);
}  // namespace

TEST_CASE("A store in a linearly varying upwash gets the apparent-mass load plus the buoyancy of the pressure gradient (slender_body.hpp eq. 1, hand integral)",
          "[aero_store][slender_body]") {
  // Cone (0.3 m) + cylinder (0.8 m) + conical boattail (0.2 m to r = 0.03), r = 0.05 m.
  const double L1 = 0.3, L2 = 0.8, L3 = 0.2, R = 0.05, Rb = 0.03, x_cg = 0.6;
  geometry::body_of_revolution b;
  b.conical_nose(L1, R).cylinder(L2).frustum(L3, Rb);
  const double l = L1 + L2 + L3, xe = L1 + L2;
  // Profile piece by piece (0 cone, 1 cylinder, 2 boattail), so that Simpson's end points take
  // the slope of their own piece.
  auto radius = [&](double x, int piece) {
    return piece == 0 ? R * x / L1 : piece == 1 ? R : R + (Rb - R) * (x - xe) / L3;
  };
  auto area = [&](double x, int piece) { return pi * radius(x, piece) * radius(x, piece); };
  auto area_slope = [&](double x, int piece) {
    const double dr = piece == 0 ? R / L1 : piece == 1 ? 0.0 : (Rb - R) / L3;
    return 2 * pi * radius(x, piece) * dr;
  };
  const auto f = test::flight_at_mach(0.4);
  const double V = f.airspeed, rho = f.density, qinf = f.dynamic_pressure();
  const double w0 = 0.02 * V, k = 0.05 * V;  // upwash 2 % of V at the nose, +5 % of V per metre
  aero::carriage_placement carriage;
  carriage.cg_A = Eigen::Vector3d(-3.0, 1.0, 0.5);
  const linear_upwash field{V, carriage.cg_A.x() + x_cg, w0, k};
  const auto mp = test::cg_at(x_cg);
  const double S_ref = pi * R * R, L_ref = 2 * R;
  auto g = body_only(b, S_ref);

  // Hand integrals of eq. (1) in the differential form, by composite Simpson on each piece:
  // crossflow of the body relative to the air c(ξ) = w0 + k ξ (the air moves up past it), the
  // air's own crossflow f(ξ) = −(w0 + k ξ), so df/dξ = −k. Normal force per length
  //   n(ξ) = ρ V d/dξ [S (w0 + k ξ)]  (ξ ≤ x_e)  +  ρ V S k  (buoyancy, whole body).
  auto apparent = [&](double x, int p) {
    return rho * V * (area_slope(x, p) * (w0 + k * x) + area(x, p) * k);
  };
  auto buoyancy = [&](double x, int p) { return rho * V * area(x, p) * k; };
  auto piecewise = [&](auto&& fn, int pieces) {  // Simpson on each smooth piece
    double s = 0;
    const double joints[] = {0.0, L1, xe, l};
    for (int i = 0; i < pieces; ++i)
      s += test::simpson([&](double x) { return fn(x, i); }, joints[i], joints[i + 1]);
    return s;
  };
  const double N_apparent = piecewise(apparent, 2);  // to x_e (default afterbody loading)
  const double N_buoyancy = piecewise(buoyancy, 3);  // the whole body
  const double M_apparent = piecewise([&](double x, int p) { return (x_cg - x) * apparent(x, p); }, 2);
  const double M_buoyancy = piecewise([&](double x, int p) { return (x_cg - x) * buoyancy(x, p); }, 3);
  // Closed forms for the force: ρV S_e (w0 + k x_e) and ρ V k Volume.
  REQUIRE(N_apparent == Approx(rho * V * pi * R * R * (w0 + k * xe)).epsilon(1e-12));
  REQUIRE(N_buoyancy == Approx(rho * V * k * b.volume()).epsilon(1e-12));

  const test::owned_query oq(test::store_at(0.0), f, mp);
  auto opts = potential_only();
  opts.buoyancy = false;
  const slender_body_aero<double, linear_upwash> without(g, 0.0, carriage, field, opts);
  opts.buoyancy = true;
  const slender_body_aero<double, linear_upwash> with(g, 0.0, carriage, field, opts);
  const auto c0 = without.coefficients(oq.query());
  const auto c1 = with.coefficients(oq.query());
  // Gauss is exact here (S and the flow are polynomial on each piece), Simpson to ~1e-14:
  // the tolerance is round-off.
  CHECK(c0.CN == Approx(N_apparent / (qinf * S_ref)).epsilon(1e-10));
  CHECK(c0.Cm == Approx(M_apparent / (qinf * S_ref * L_ref)).epsilon(1e-10));
  CHECK(c1.CN == Approx((N_apparent + N_buoyancy) / (qinf * S_ref)).epsilon(1e-10));
  CHECK(c1.Cm == Approx((M_apparent + M_buoyancy) / (qinf * S_ref * L_ref)).epsilon(1e-10));
  CHECK(std::abs(c1.CY) < 1e-14);
  CHECK(std::abs(c1.Cn) < 1e-14);
  CHECK(std::abs(c1.Cl) < 1e-14);
  // On the cylinder the section load is 2 ρ V S k: apparent mass and buoyancy in equal parts,
  // the inertia coefficient C_M = 2 of a circle in an accelerating stream.
  const auto s = with.body_load_distribution(oq.query(), {0.7});
  CHECK(s[0].dCN_dx == Approx(2 * rho * V * pi * R * R * k / (qinf * S_ref)).epsilon(1e-8));
}

TEST_CASE("Gauss-Legendre nodes integrate polynomials of degree 2n-1 exactly (quadrature of the body loads)",
          "[aero_store][slender_body]") {
  for (int n = 1; n <= 10; ++n) {
    std::vector<double> x, w;
    aero::store::gauss_legendre(n, x, w);
    for (int p = 0; p <= 2 * n - 1; ++p) {
      double s = 0;
      for (int i = 0; i < n; ++i) s += w[static_cast<std::size_t>(i)] * std::pow(x[static_cast<std::size_t>(i)], p);
      const double exact = p % 2 ? 0.0 : 2.0 / (p + 1);
      CHECK(s == Approx(exact).margin(1e-14));  // round-off of n terms of order 1
    }
  }
}

}  // namespace STORESEP_UNITY_ID
