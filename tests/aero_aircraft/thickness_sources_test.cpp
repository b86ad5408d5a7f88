// Thickness by source lines narrow in the streamwise direction: zero lift of a symmetric wing,
// the exact linear-theory field of an elliptic section, and the Göthert rule for thickness.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>

#include "lattice_cases.hpp"
#include "storesep/aero/aircraft/wlad_configuration.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::test;

namespace {
/// Linear-theory 2-D perturbation (u along the flow, w up) / V∞ of an elliptic thickness form
/// z_t = τ√(x(1 − x)) at (x, z_up) in chords: u − i w = τ (1 − ζ'/√(ζ'² − 1/4)), ζ' = x − 1/2 + i z
/// (the branch ~ ζ' at infinity; on the chord u = τ exactly). Thwaites (ed.), "Incompressible
/// Aerodynamics", 1960 (thin-airfoil thickness problem, source sheet of strength 2V dz_t/dx).
std::complex<double> elliptic_section_velocity(double x, double z_up, double tau) {
  const std::complex<double> zp(x - 0.5, z_up);
  const std::complex<double> root = std::sqrt(zp - 0.5) * std::sqrt(zp + 0.5);
  return tau * (1.0 - zp / root);
}

lifting_surface elliptic_section_wing(double tau) {
  const airfoil_section s{geometry::camber_line::none(),
                          geometry::thickness_distribution::from_function(
                              [](double x) { return std::sqrt(std::max(0.0, x * (1.0 - x))); }),
                          tau};
  lifting_surface w = lifting_surface::trapezoidal_wing("wing", Eigen::Vector3d::Zero(), 1.0, 1.0, 10.0, 0.0, 0.0, s, true);
  w.chordwise_panels = 32;
  w.chordwise_spacing = panel_spacing::cosine;
  // The source lines of a rectangular wing of constant section have the same strength along
  // the span, and collinear line sources add exactly: the spanwise count does not change the
  // sheet (nor Γ = 0). 4 per side keeps the lattice set-up cheap (CI runs this under ASan).
  w.spanwise_panels = 4;
  return w;
}
}  // namespace

TEST_CASE("A symmetric wing at zero incidence has zero lift with thickness sources on (report 002 Wing-Pylon)",
          "[aero_aircraft][thickness]") {
  aero::aircraft::wlad_options o;
  o.pylon = false;
  const aircraft_model m(aero::aircraft::wlad_wing_pylon(o), 0.5);
  const auto f = m.flowfield(170.0, 0.0);
  // a planar sheet's sources induce no normal velocity in its own plane: Γ = 0 to round-off
  CHECK(std::abs(f.lift_coefficient()) < 1e-13);
  CHECK(f.circulation().cwiseAbs().maxCoeff() < 1e-12 * 170.0);
}

TEST_CASE("Thickness sources reproduce the exact linear-theory field of an elliptic section, flow accelerated over both surfaces (thin-airfoil theory, Thwaites 1960)",
          "[aero_aircraft][thickness]") {
  // A = 20 rectangular wing, mid-span (3-D relief from the tips ~ (c/b)² ≈ 0.3 %), 32 cosine-spaced
  // chordwise source lines; points at least 2 % chord from the sheet, where the lumped lines act
  // as the continuous sheet (their error decays like exp(−2πh/Δx)). Tolerance 1.5 % of τV.
  const double tau = 0.1;
  const aircraft_model m(single_surface(elliptic_section_wing(tau)), 0.0);
  const auto f = m.flowfield(1.0, 0.0);
  const struct {
    double x, z_up;
  } points[] = {{0.5, 0.02}, {0.5, 0.05}, {0.5, 0.10}, {0.25, 0.05}, {0.75, 0.05}, {0.5, -0.05}, {0.1, 0.03}};
  for (const auto& p : points) {
    const Eigen::Vector3d q = f.perturbation_velocity(Eigen::Vector3d(-p.x, 0.0, -p.z_up));
    const std::complex<double> exact = elliptic_section_velocity(p.x, std::abs(p.z_up), tau);
    const double u_flow = -q.x();                    // A's x points forward: flow direction is −x
    const double w_up = -q.z() * (p.z_up > 0 ? 1 : -1);  // away from the chord plane
    INFO("x/c " << p.x << ", z/c " << p.z_up << ": u " << u_flow << " (exact " << exact.real() << "), w " << w_up
                << " (exact " << -exact.imag() << ")");
    CHECK(u_flow > 0.0);  // accelerated over both surfaces
    CHECK(u_flow == Approx(exact.real()).margin(0.015 * tau));
    CHECK(w_up == Approx(-exact.imag()).margin(0.015 * tau));
  }
}

TEST_CASE("The thickness field obeys Goethert's rule u(M; x, z) = u_inc(x, beta z)/beta (Goethert 1946)",
          "[aero_aircraft][thickness][compressibility]") {
  const double tau = 0.1, M = 0.6, beta = std::sqrt(1.0 - M * M);
  const aircraft_model m(single_surface(elliptic_section_wing(tau)), M);
  const auto f = m.flowfield(1.0, 0.0);
  for (double z : {0.03, 0.06}) {
    const double u = -f.perturbation_velocity(Eigen::Vector3d(-0.5, 0.0, -z)).x();
    const double exact = elliptic_section_velocity(0.5, beta * z, tau).real() / beta;
    INFO("z/c " << z << ": u " << u << ", Goethert " << exact);
    CHECK(u == Approx(exact).margin(0.015 * tau));
  }
}

}  // namespace STORESEP_UNITY_ID
