// Vortex-lattice validation against exact and classical results: flow tangency, the 2-D
// limit, Kinner's circular wing, Helmbold/DATCOM and lifting-line lift slopes, the elliptic
// wing's span load and induced drag, convergence with refinement, camber, twist and dihedral.
#include <catch2/catch.hpp>
#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "lattice_cases.hpp"
#include "storesep/aero/aircraft/wlad_configuration.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::test;
using aero::aircraft::model_options;

namespace {
/// Prandtl's lifting-line lift slope of a rectangular wing (Glauert's odd sine series with
/// collocation, section slope 2π; Anderson, "Fundamentals of Aerodynamics", §5.3.2). The load is
/// symmetric, so the points lie on one half span, θ in (0, π/2]: on the full span θ and π − θ
/// give the same equation for odd terms, a rank-deficient system whose least-squares answer
/// moved with round-off (A = 6: 4.532 /rad in the default build, 4.517 with -march=native);
/// this one converges to 4.5304 in both.
double lifting_line_rectangular(double aspect_ratio, int terms = 60) {
  const double mu = 2.0 * std::numbers::pi / (4.0 * aspect_ratio);
  Eigen::MatrixXd M(terms, terms);
  Eigen::VectorXd r(terms);
  for (int i = 0; i < terms; ++i) {
    const double th = 0.5 * std::numbers::pi * (i + 1) / terms;
    for (int j = 0; j < terms; ++j) {
      const int n = 2 * j + 1;
      M(i, j) = std::sin(n * th) * (mu * n + std::sin(th));
    }
    r[i] = mu * std::sin(th);
  }
  const Eigen::VectorXd a = M.partialPivLu().solve(r);
  return std::numbers::pi * aspect_ratio * a[0];
}
}  // namespace

TEST_CASE("Flow tangency holds at every control point to round-off, wing, pylon, thickness and a body (report 002 Wing-Pylon)",
          "[aero_aircraft][vortex_lattice]") {
  aero::aircraft::wlad_options o;
  o.port_dummy_store = true;
  const aircraft_model m(aero::aircraft::wlad_wing_pylon(o), 0.5);
  const auto f = m.flowfield(170.0, 4.0 * units::degree, 2.0 * units::degree);
  // The field is re-evaluated here point by point (not from the assembled matrix); the LU
  // solve is backward stable, so the residual is ~ cond(A)·ε ≈ 1e3·1e-16 relative to V∞.
  INFO("tangency residual / V = " << f.tangency_residual());
  CHECK(f.tangency_residual() < 1e-11);
}

TEST_CASE("A very long rectangular wing has the 2-D lift slope 2π at mid-span (thin-airfoil theory)",
          "[aero_aircraft][vortex_lattice]") {
  // AR 1000: the lifting-line correction 2π/(1 + 2/A) is 0.2 %; one to four chordwise panels give
  // the exact flat-plate result (the 1/4–3/4 rule is exact in 2-D for any uniform chordwise count).
  for (int nc : {1, 4}) {
    const aircraft_model m(single_surface(flat_wing(1.0, 1.0, 500.0, 0.0, nc, 100, panel_spacing::half_cosine_tip)), 0.0);
    const double d = 1.0 * units::degree;
    const auto span = m.flowfield(1.0, d).span_loading(0);
    INFO("chordwise panels " << nc << ": cl/alpha at the root = " << span.front().cl / d);
    CHECK(span.front().cl / d == Approx(2.0 * std::numbers::pi).epsilon(2.5e-3));
  }
}

TEST_CASE("The circular wing converges to Kinner's exact lift slope 1.790 at first order in the panel size (Kinner 1937)",
          "[aero_aircraft][vortex_lattice][convergence]") {
  // Kinner's exact lifting-surface solution for the circular planform (A = 4/π): C_Lα = 1.790.
  // Lattices N spanwise × N/3 chordwise per side, N = 12, 18, 27, 40 (refinement 1.5).
  const double kinner = 1.790;
  std::vector<double> err;
  double last = 0, previous = 0;
  for (int N : {12, 18, 27, 40}) {
    const auto disc = sectioned_wing(1.0, N, N / 3, [](double eta) { return 2.0 * std::sqrt(1.0 - eta * eta); },
                                     0.5, 1e-3);
    const aircraft_model m(single_surface(disc), 0.0);  // S_ref: the lattice polygon's area
    previous = last;
    last = lift_slope(m);
    err.push_back(std::abs(last / kinner - 1.0));
    INFO("N = " << N << ": C_La = " << last);
  }
  for (std::size_t i = 1; i < err.size(); ++i) {
    const double order = std::log(err[i - 1] / err[i]) / std::log(1.5);
    INFO("errors " << err[i - 1] << " -> " << err[i] << ", observed order " << order);
    CHECK(err[i] < err[i - 1]);
    CHECK(order > 0.5);
    CHECK(order < 2.5);
  }
  // Richardson extrapolation with the first-order rate: within 0.5 % of the exact value
  const double extrapolated = last + (last - previous) / (1.5 - 1.0);
  INFO("Richardson-extrapolated C_La = " << extrapolated);
  CHECK(extrapolated == Approx(kinner).epsilon(5e-3));
  CHECK(err.back() < 0.015);
}

TEST_CASE("Lift slopes of swept, tapered and clipped-delta wings agree with Helmbold/DATCOM (DATCOM 4.1.3.2)",
          "[aero_aircraft][vortex_lattice]") {
  // Helmbold's formula (DATCOM's straight-tapered wing method) is quoted within about ±3–5 % of
  // lifting-surface theory; the converged VLM lies below it for these planforms.
  struct planform {
    const char* name;
    double root, tip, semispan, sweep, tolerance;
  };
  const planform cases[] = {
      {"AR 5, taper 0.5, 30 deg leading edge", 1.0, 0.5, 1.875, 30.0 * units::degree, 0.04},
      {"WL/AD clipped delta, 45 deg, taper 0.133", 7.62, 1.016, 6.604, 45.0 * units::degree, 0.04},
  };
  for (const planform& p : cases) {
    const lifting_surface w = flat_wing(p.root, p.tip, p.semispan, p.sweep, 8, 24);
    const double A = 4.0 * p.semispan * p.semispan / w.total_area();
    const double datcom = helmbold_lift_slope(A, 1.0, std::tan(w.strip_sweep(0, 0.5)));
    const double vlm = lift_slope(aircraft_model(single_surface(w), 0.0));
    INFO(p.name << ": A = " << A << ", VLM " << vlm << ", Helmbold " << datcom);
    CHECK(vlm == Approx(datcom).epsilon(p.tolerance));
  }
}

TEST_CASE("The AR 6 rectangular wing lies below lifting-line theory and Helmbold by the known lifting-surface margin (Prandtl, Helmbold)",
          "[aero_aircraft][vortex_lattice]") {
  // Lifting-line (Glauert series) gives 4.53 /rad and Helmbold 4.53 /rad for A = 6; both neglect
  // the chordwise loading, which at this aspect ratio lowers the lifting-surface slope by a
  // further 5–7 % (the converged lattice tends to 4.22; cf. Kinner's circular wing above, where
  // the same lattice converges to the exact value). Expected: 4 % to 8 % below both references.
  const double vlm = lift_slope(aircraft_model(single_surface(flat_wing(1.0, 1.0, 3.0, 0.0, 8, 24)), 0.0));
  const double ll = lifting_line_rectangular(6.0);
  const double helmbold = helmbold_lift_slope(6.0, 1.0, 0.0);
  INFO("VLM " << vlm << ", lifting line " << ll << ", Helmbold " << helmbold);
  CHECK(ll == Approx(4.53).margin(0.01));
  CHECK(vlm / ll - 1.0 < -0.04);
  CHECK(vlm / ll - 1.0 > -0.08);
  CHECK(vlm / helmbold - 1.0 < -0.04);
  CHECK(vlm / helmbold - 1.0 > -0.08);
}

TEST_CASE("The elliptic wing carries an elliptic span load with span efficiency 1 (Prandtl 1918; Munk)",
          "[aero_aircraft][vortex_lattice]") {
  // Unswept quarter-chord line, A = 10.2, 40 uniform spanwise × 4 chordwise panels per side.
  // Tolerances: lifting-surface tip effects and the 2.5 % panel width make Γ(η) deviate from the
  // ellipse by < 3 % inboard of η = 0.8; the discrete Trefftz-plane drag converges like 1/N
  // (1.8 % at N = 20, 0.9 % at N = 40, 0.4 % at N = 80).
  const double semispan = 4.0;
  const auto w = sectioned_wing(semispan, 40, 4, [](double eta) { return std::sqrt(1.0 - eta * eta); }, 0.25, 0.02);
  const aircraft_model m(single_surface(w), 0.0);
  const auto f = m.flowfield(1.0, 2.0 * units::degree);
  const auto span = f.span_loading(0);
  const double CL = f.lift_coefficient();
  const double gamma0 = span.front().circulation / std::sqrt(1.0 - span.front().eta * span.front().eta);
  const double A = 4.0 * semispan * semispan / w.total_area();
  const double c_mean = w.total_area() / (2.0 * semispan);
  for (const auto& s : span) {
    if (s.eta > 0.8) continue;
    const double ellipse = std::sqrt(1.0 - s.eta * s.eta);
    INFO("eta " << s.eta << ": Gamma/Gamma0 " << s.circulation / gamma0 << ", ellipse " << ellipse);
    CHECK(s.circulation / gamma0 == Approx(ellipse).epsilon(0.03));
    // c·c_l / (c̄ C_L) = (4/π) √(1 − η²) for the elliptic load
    CHECK(s.chord_times_cl / (c_mean * CL) == Approx(4.0 / std::numbers::pi * ellipse).epsilon(0.03));
  }
  const double e = CL * CL / (std::numbers::pi * A * f.induced_drag_coefficient());
  INFO("span efficiency e = " << e);
  CHECK(e == Approx(1.0).margin(0.015));
}

TEST_CASE("The vortex core model does not bias the lift (core radius 0.1 vs 0.01 of the panel size)",
          "[aero_aircraft][vortex_lattice]") {
  // The rational core changes a filament's velocity by (r_c/h)⁴ relative; control points are at
  // least half a panel from any filament, so the effect is ≤ (0.2)⁴ on the nearest one.
  const auto c = single_surface(flat_wing(1.0, 1.0, 3.0, 0.0, 4, 16));
  model_options fine;
  fine.vortex_core_fraction = 0.01;
  const double a = lift_slope(aircraft_model(c, 0.0)), b = lift_slope(aircraft_model(c, 0.0, fine));
  CHECK(std::abs(a / b - 1.0) < 1e-3);
  // and the field is finite on the lattice itself (a bound vortex midpoint, a trailing-leg root)
  const aircraft_model m(c, 0.0);
  const auto f = m.flowfield(1.0, 0.1);
  const auto& p = m.panels()[5];
  CHECK(f.perturbation_velocity(0.5 * (p.bound_a + p.bound_b)).allFinite());
  CHECK(f.perturbation_velocity(p.bound_a).allFinite());
}

TEST_CASE("Camber shifts the zero-lift angle to the thin-airfoil value (thin-airfoil theory, Abbott & von Doenhoff ch. 4)",
          "[aero_aircraft][vortex_lattice]") {
  // NACA 2412 mean line: α_L0 = −(1/π)∫ dz/dx (cos θ − 1) dθ = −2.077°. An untwisted cambered wing of
  // A = 20 has α_L0 equal to the section's to within the finite-aspect-ratio and discretisation
  // error of a few per cent.
  const geometry::camber_line mean_line = geometry::camber_line::naca_four_digit(0.02, 0.4);
  double aL0 = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double th = std::numbers::pi * (i + 0.5) / n;
    aL0 -= mean_line.slope(0.5 * (1.0 - std::cos(th))) * (std::cos(th) - 1.0) / n;
  }
  REQUIRE(aL0 / units::degree == Approx(-2.077).margin(0.002));
  lifting_surface w = lifting_surface::trapezoidal_wing("wing", Eigen::Vector3d::Zero(), 1.0, 1.0, 10.0, 0.0, 0.0,
                                                        airfoil_section{mean_line, geometry::thickness_distribution::naca_four_digit(), 0.0},
                                                        true);
  w.chordwise_panels = 12;
  w.spanwise_panels = 20;
  const aircraft_model m(single_surface(w), 0.0);
  const double vlm_aL0 = -m.flowfield(1.0, 0.0).lift_coefficient() / lift_slope(m);
  INFO("VLM zero-lift angle " << vlm_aL0 / units::degree << " deg");
  CHECK(vlm_aL0 == Approx(aL0).epsilon(0.03));
}

TEST_CASE("Incidence of the sections acts like the same angle of attack (twist enters the normals)",
          "[aero_aircraft][vortex_lattice]") {
  // A wing set at incidence i in a freestream at α = 0 and the same wing at α = i differ only by
  // the trailing legs' direction (along −x in both): equal C_L to O(i²) ≈ 0.1 %.
  lifting_surface w = flat_wing(1.0, 0.6, 3.0, 20.0 * units::degree, 4, 12);
  const double i = 2.0 * units::degree;
  const double reference = aircraft_model(single_surface(w), 0.0).flowfield(1.0, i).lift_coefficient();
  for (auto& s : w.sections) s.incidence = i;
  const double twisted = aircraft_model(single_surface(w), 0.0).flowfield(1.0, 0.0).lift_coefficient();
  CHECK(twisted == Approx(reference).epsilon(3e-3));
}

TEST_CASE("Dihedral gives a stable rolling moment in sideslip, a planar wing none (dihedral effect)",
          "[aero_aircraft][vortex_lattice]") {
  const auto wing_with = [](double dihedral) {
    lifting_surface w = lifting_surface::trapezoidal_wing("wing", Eigen::Vector3d::Zero(), 1.0, 1.0, 3.0, 0.0, dihedral,
                                                          airfoil_section::flat_plate(), true);
    w.chordwise_panels = 4;
    w.spanwise_panels = 12;
    return single_surface(w);
  };
  const double beta = 5.0 * units::degree;
  const auto planar = aircraft_model(wing_with(0.0), 0.0).flowfield(1.0, 2.0 * units::degree, beta);
  const auto dihedral = aircraft_model(wing_with(5.0 * units::degree), 0.0).flowfield(1.0, 2.0 * units::degree, beta);
  const double cl_planar = planar.moment_coefficients_A(Eigen::Vector3d::Zero(), 6.0).x();
  const double cl_dihedral = dihedral.moment_coefficients_A(Eigen::Vector3d::Zero(), 6.0).x();
  INFO("C_l planar " << cl_planar << ", with 5 deg dihedral " << cl_dihedral);
  CHECK(std::abs(cl_planar) < 1e-12);  // normals have no y component: sideslip does not enter
  CHECK(cl_dihedral < -1e-3);           // windward (starboard) wing lifts more: left roll
  // symmetric flight: mirrored circulations equal the originals
  const aircraft_model m(wing_with(5.0 * units::degree), 0.0);
  const auto f = m.flowfield(1.0, 3.0 * units::degree);
  const Eigen::Index half = f.circulation().size() / 2;
  CHECK((f.circulation().head(half) - f.circulation().tail(half)).cwiseAbs().maxCoeff() <
        1e-12 * f.circulation().cwiseAbs().maxCoeff());
}

}  // namespace STORESEP_UNITY_ID
