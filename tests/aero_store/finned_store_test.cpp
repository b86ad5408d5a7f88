// A finned store in the freestream: static derivatives against the component build-up of NACA
// Report 1307 (nose + fins with K_W(B), K_B(W)), computed by hand here, and the slender-body
// damping derivatives against a hand computation.
#include <cmath>
#include <numbers>

#include "store_query.hpp"
#include "storesep/aero/flowfield/uniform_flowfield.hpp"
#include "storesep/aero/slender_body_aero.hpp"
#include "storesep/aero/store/damping.hpp"
#include "storesep/aero/store/generic_store.hpp"
#include "support/helpers.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using aero::slender_body_aero;
using aero::uniform_flowfield;

namespace {
constexpr double pi = std::numbers::pi;
using model_t = slender_body_aero<double, uniform_flowfield>;

model_t generic_model(const flight_condition<double>& f, aero::slender_body_options o = {},
                      geometry::fin_arrangement arrangement = geometry::fin_arrangement::cross) {
  auto g = aero::generic_store_geometry();
  g.fins[0].arrangement = arrangement;
  return model_t(g, 0.25, {}, uniform_flowfield(f.airspeed), o);
}

/// What the hand build-up needs, computed from the geometry alone (formulas written out here,
/// not taken from the model).
struct build_up {
  double cn_alpha_nose, x_nose, cn_alpha_fins, x_fins, S_ref, L_ref;
  double cn_alpha_wing;  // Helmbold/DATCOM slope of the two-panel wing
  double K_sum, panel_area, cp_radius;
};

build_up hand_build_up(double mach) {
  const auto g = aero::generic_store_geometry();
  const auto& body = g.body;
  const auto& fin = g.fins[0];
  build_up h{};
  h.S_ref = g.reference_area;
  h.L_ref = g.reference_length;
  // Nose + cylinder (slender body, NACA 1307's "nose" lift): 2 S_max on the reference area,
  // acting at x_e − V(0..x_e)/S_max; x_e is the start of the boattail.
  const double R = body.max_radius(), ln = body.segments()[0].length, lc = body.segments()[1].length;
  const double S_max = pi * R * R;
  const double volume_to_xe = test::tangent_ogive_volume(ln, R) + S_max * lc;
  h.cn_alpha_nose = 2 * S_max / h.S_ref;
  h.x_nose = (ln + lc) - volume_to_xe / S_max;
  // Fins: C_Nα of the exposed panels joined (A = (2s)²/(2 S_p), DATCOM 4.1.3.2), times
  // K_W(B) + K_B(W) at λ = r/(r + s), r at the root mid-chord.
  const auto& p = fin.planform;
  const double S_p = 0.5 * (p.root_chord + p.tip_chord) * p.semispan;
  const double A = (2 * p.semispan) * (2 * p.semispan) / (2 * S_p);
  const double tan_c2 = std::tan(p.leading_edge_sweep) - 0.5 * (p.root_chord - p.tip_chord) / p.semispan;
  const double beta2 = 1 - mach * mach;
  h.cn_alpha_wing = 2 * pi * A / (2 + std::sqrt(A * A * (beta2 + tan_c2 * tan_c2) + 4));
  const double r = body.radius(fin.root_leading_edge_station + 0.5 * p.root_chord);
  const auto k = aero::store::slender_body_interference(r / (r + p.semispan));
  h.K_sum = k.wing_in_body + k.body_by_wing;
  h.cn_alpha_fins = h.K_sum * h.cn_alpha_wing * 2 * S_p / h.S_ref;
  // Panel centre of pressure: quarter chord of the mean aerodynamic chord.
  const double taper = p.tip_chord / p.root_chord;
  const double mac = 2.0 / 3.0 * p.root_chord * (1 + taper + taper * taper) / (1 + taper);
  const double y_mac = p.semispan / 3 * (1 + 2 * taper) / (1 + taper);
  h.x_fins = fin.root_leading_edge_station + y_mac * std::tan(p.leading_edge_sweep) + 0.25 * mac;
  h.panel_area = S_p;
  h.cp_radius = r + y_mac;
  return h;
}

double derivative(const model_t& m, const flight_condition<double>& f,
                  const mass_properties<double>& mp, bool moment) {
  const double h = 1e-5;
  const auto cp = test::coefficients_at(m, test::store_at(h), f, mp);
  const auto cm = test::coefficients_at(m, test::store_at(-h), f, mp);
  return moment ? (cp.Cm - cm.Cm) / (2 * h) : (cp.CN - cm.CN) / (2 * h);
}
}  // namespace

TEST_CASE("A finned store's C_N_alpha and C_m_alpha in the freestream equal the nose + fins build-up with NACA Report 1307 factors, and it is stable",
          "[aero_store][fins]") {
  const auto f = test::generic_flight();  // M 0.95 (report 003 D.5)
  const auto mp = test::generic_store();  // CG 4.65 ft aft of the nose
  const double x_cg = aero::generic_store_cg_station;
  const auto h = hand_build_up(f.mach());
  const double CNa = h.cn_alpha_nose + h.cn_alpha_fins;
  const double Cma = (h.cn_alpha_nose * (x_cg - h.x_nose) + h.cn_alpha_fins * (x_cg - h.x_fins)) / h.L_ref;
  for (auto arrangement : {geometry::fin_arrangement::cross, geometry::fin_arrangement::plus}) {
    const auto m = generic_model(f, {}, arrangement);
    const double model_CNa = derivative(m, f, mp, false), model_Cma = derivative(m, f, mp, true);
    INFO("C_N_alpha " << model_CNa << " (hand " << CNa << "), C_m_alpha " << model_Cma << " (hand " << Cma << ")");
    // Both are the same linear theory; the model's ogive volume comes from 6-point Gauss
    // (≈1e-9 relative), the central difference of sin 2α-type terms is O(h²) = 1e-10; the
    // viscous crossflow's |c|c is odd and leaves O(h) = 1e-5 × η C_dc S_p/S_ref ≈ 1e-4 in C_N_alpha.
    CHECK(model_CNa == Approx(CNa).epsilon(3e-5));
    CHECK(model_Cma == Approx(Cma).epsilon(3e-5));
    CHECK(model_Cma < 0.0);  // CG ahead of the centre of pressure: statically stable
  }
  // The centre of pressure lies aft of the CG (a static margin of more than one calibre here).
  const double x_cp = x_cg - Cma / CNa * h.L_ref;
  CHECK(x_cp - x_cg > h.L_ref);
}

TEST_CASE("A cruciform store's lift does not depend on roll angle and combined pitch and yaw induce no rolling moment (linear slender-body theory)",
          "[aero_store][fins]") {
  const auto f = test::generic_flight();
  const auto mp = test::generic_store();
  const auto x = generic_model(f, {}, geometry::fin_arrangement::cross);
  const auto p = generic_model(f, {}, geometry::fin_arrangement::plus);
  const double a = 4 * pi / 180, b = 3 * pi / 180;
  const auto cx = test::coefficients_at(x, test::store_at(a, b), f, mp);
  const auto cp = test::coefficients_at(p, test::store_at(a, b), f, mp);
  // Identical by superposition; only round-off of the sin/cos of 45° differs.
  CHECK(cx.CN == Approx(cp.CN).epsilon(1e-12));
  CHECK(cx.CY == Approx(cp.CY).epsilon(1e-12));
  CHECK(cx.Cm == Approx(cp.Cm).epsilon(1e-12));
  CHECK(cx.Cn == Approx(cp.Cn).epsilon(1e-12));
  CHECK(std::abs(cx.Cl) < 1e-14);
  CHECK(std::abs(cp.Cl) < 1e-14);
  // Sideslip to starboard gives a negative side force and a weathercock yawing moment
  // restoring the nose towards the wind (Cn > 0 for beta > 0: report 003 conventions).
  CHECK(cx.CY < 0.0);
  CHECK(cx.Cn > 0.0);
}

TEST_CASE("The slender-body pitch, yaw and roll damping of a finned store match a hand computation and damp (Munk/NACA 1307 with rotation terms)",
          "[aero_store][damping]") {
  const auto f = test::generic_flight();
  const auto mp = test::generic_store();
  const double x_cg = aero::generic_store_cg_station;
  const auto g = aero::generic_store_geometry();
  const auto h = hand_build_up(f.mach());
  const double L = h.L_ref, S = h.S_ref;
  // Body: a pitch rate q gives the crossflow −q a(ξ), a = x_cg − ξ; eq. (3) to x_e gives
  //   Cmq_body = −4 [S_e a_e² + ∫₀^{x_e} S a dξ] / (S_ref L²)   (per unit qL/2V).
  const auto& body = g.body;
  const double xe = body.max_area_station(), S_e = body.max_area();
  double integral = 0;
  for (std::size_t i = 0; i < 2; ++i)  // nose, cylinder: Simpson, independent of the model's Gauss
    integral += test::simpson([&](double x) { return body.area(x) * (x_cg - x); },
                              body.segment_start(i), body.segment_end(i));
  const double Cmq_body = -4 * (S_e * (x_cg - xe) * (x_cg - xe) + integral) / (S * L * L);
  // Fins: the crossflow −q a_f at the fin station, amplified by K_W(B) + K_B(W):
  //   Cmq_fins = −2 (K_W + K_B) C_Nα,W (S_W/S_ref) (a_f/L)².
  const double a_f = x_cg - h.x_fins;
  const double Cmq_fins = -2 * h.cn_alpha_fins * (a_f / L) * (a_f / L);
  // Roll: each panel sees −p ρ_cp / V (no body upwash for a tangential flow):
  //   Clp = −2 n C_Nα,W (S_p/S_ref) (ρ_cp/L)².
  const double Clp = -2 * 4 * h.cn_alpha_wing * (h.panel_area / S) * (h.cp_radius / L) * (h.cp_radius / L);

  aero::slender_body_options o;
  o.viscous.enabled = false;
  const auto m = generic_model(f, o);
  const auto d = aero::equivalent_damping_derivatives(m, f, mp);
  INFO("Cmq " << d.Cmq << " (hand " << Cmq_body + Cmq_fins << "), Clp " << d.Clp << " (hand " << Clp << ")");
  // Linear in the rates without viscous crossflow: central differences are exact to round-off
  // (Cm ~ 1e-4 at the step, so 1e-9 relative); Simpson's error on the ogive is ~1e-12.
  CHECK(d.Cmq == Approx(Cmq_body + Cmq_fins).epsilon(1e-7));
  CHECK(d.Cnr == Approx(d.Cmq).epsilon(1e-9));  // "×" fins: pitch and yaw alike
  CHECK(d.Clp == Approx(Clp).epsilon(1e-7));
  CHECK(d.Cmq < 0.0);
  CHECK(d.Clp < 0.0);
  // The fins make most of it (about 80 % here), the body the rest.
  CHECK(std::abs(Cmq_fins) > 0.75 * std::abs(Cmq_body + Cmq_fins));
  CHECK(Cmq_body < 0.0);

  // With viscous crossflow on, its |c| c adds O(step) to the central difference (default
  // step 1e-6 in qL/2V): the derivatives agree to 1e-4.
  const auto dv = aero::equivalent_damping_derivatives(generic_model(f), f, mp);
  CHECK(dv.Cmq == Approx(d.Cmq).epsilon(1e-4));
}

}  // namespace STORESEP_UNITY_ID
