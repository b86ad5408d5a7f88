// The vortex-core model of the lattice on NON-UNIFORM lattices (cosine and sine spanwise
// spacing, taper, section breaks, the WL/AD wing and pylon), checked against an independent
// plain singular horseshoe lattice written here (scalar Biot–Savart, Katz & Plotkin,
// "Low-Speed Aerodynamics", 2nd ed., §10.4.5 and §12.3; own influence matrix and dense solve)
// on the same panel nodes, and the Trefftz-plane induced drag against Munk's theorem.
#include <catch2/catch.hpp>
#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <vector>

#include "lattice_cases.hpp"
#include "support/validation_figure.hpp"
#include "storesep/aero/aircraft/wlad_configuration.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::test;
using aero::aircraft::lattice_panel;
using aero::aircraft::model_options;

namespace {

/// Velocity of a straight vortex segment P1→P2 of unit circulation at P (Katz & Plotkin
/// eq. 10.115); zero on the segment's line (singular kernel, no core).
Eigen::Vector3d segment_velocity(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& p) {
  const Eigen::Vector3d r1 = p - p1, r2 = p - p2, r0 = p2 - p1;
  const Eigen::Vector3d c = r1.cross(r2);
  const double c2 = c.squaredNorm();
  if (c2 < 1e-20 * r0.squaredNorm() * r0.squaredNorm()) return Eigen::Vector3d::Zero();
  return c / (4.0 * std::numbers::pi * c2) * r0.dot(r1 / r1.norm() - r2 / r2.norm());
}

/// Semi-infinite straight vortex from Q along unit d (vorticity along d), unit circulation:
/// q = (d × r)(1 + d·r/|r|) / (4π |d × r|²), r = P − Q (the segment formula with P2 → Q + ∞ d).
Eigen::Vector3d semi_infinite_velocity(const Eigen::Vector3d& q, const Eigen::Vector3d& d, const Eigen::Vector3d& p) {
  const Eigen::Vector3d r = p - q;
  const Eigen::Vector3d c = d.cross(r);
  const double c2 = c.squaredNorm();
  if (c2 < 1e-24) return Eigen::Vector3d::Zero();
  return c / (4.0 * std::numbers::pi * c2) * (1.0 + d.dot(r) / r.norm());
}

/// Singular horseshoe of unit circulation: −∞ → A (leg along +x), A → B, B → −∞ (along −x).
Eigen::Vector3d horseshoe_velocity(const lattice_panel& h, const Eigen::Vector3d& p) {
  const Eigen::Vector3d aft = -Eigen::Vector3d::UnitX();
  return segment_velocity(h.bound_a, h.bound_b, p) + semi_infinite_velocity(h.bound_b, aft, p) -
         semi_infinite_velocity(h.bound_a, aft, p);
}

/// The independent singular lattice (incompressible) on the panels of every surface.
struct singular_lattice {
  std::vector<lattice_panel> panels;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  double reference_area = 1.0;

  explicit singular_lattice(const aircraft_configuration& c) : reference_area(c.effective_reference_area()) {
    for (std::size_t s = 0; s < c.surfaces.size(); ++s) {
      const auto p = aero::aircraft::build_lattice_panels(c.surfaces[s], static_cast<int>(s));
      panels.insert(panels.end(), p.begin(), p.end());
    }
    const Eigen::Index n = static_cast<Eigen::Index>(panels.size());
    Eigen::MatrixXd A(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j)
        A(i, j) = horseshoe_velocity(panels[std::size_t(j)], panels[std::size_t(i)].control_point)
                      .dot(panels[std::size_t(i)].normal);
    lu.compute(A);
  }
  Eigen::VectorXd circulation(const Eigen::Vector3d& u_inf) const {
    Eigen::VectorXd rhs(static_cast<Eigen::Index>(panels.size()));
    for (std::size_t i = 0; i < panels.size(); ++i) rhs[Eigen::Index(i)] = -u_inf.dot(panels[i].normal);
    return lu.solve(rhs);
  }
  /// Kutta–Joukowski lift coefficient at (V = 1, α), as the library defines it.
  double lift_coefficient(double alpha) const {
    const Eigen::Vector3d u = aero::freestream_in_aircraft_axes(1.0, alpha, 0.0);
    const Eigen::VectorXd g = circulation(u);
    Eigen::Vector3d F = Eigen::Vector3d::Zero();
    for (std::size_t j = 0; j < panels.size(); ++j) F += g[Eigen::Index(j)] * u.cross(panels[j].bound_b - panels[j].bound_a);
    return F.dot(Eigen::Vector3d(std::sin(alpha), 0.0, -std::cos(alpha))) / (0.5 * reference_area);
  }
  double lift_slope() const {
    const double d = 0.5 * units::degree;
    return (lift_coefficient(d) - lift_coefficient(-d)) / (2.0 * d);
  }
  Eigen::Vector3d perturbation_velocity(const Eigen::Vector3d& u_inf, const Eigen::Vector3d& p) const {
    const Eigen::VectorXd g = circulation(u_inf);
    Eigen::Vector3d q = Eigen::Vector3d::Zero();
    for (std::size_t j = 0; j < panels.size(); ++j) q += g[Eigen::Index(j)] * horseshoe_velocity(panels[j], p);
    return q;
  }
};

model_options lattice_only(double core_fraction = model_options{}.vortex_core_fraction) {
  model_options o;
  o.vortex_core_fraction = core_fraction;
  o.thickness_sources = false;  // the reference has no thickness
  o.fuselage_images = false;
  return o;
}

/// The WL/AD clipped delta (flat), `spanwise` × `chordwise` panels per side.
lifting_surface wlad_flat_wing(int chordwise, int spanwise, panel_spacing spacing) {
  return flat_wing(7.62, 1.016, 6.604, 45.0 * units::degree, chordwise, spanwise, spacing);
}

aircraft_configuration wlad_lattice(bool pylon) {
  aero::aircraft::wlad_options o;
  o.pylon = pylon;
  return aero::aircraft::wlad_wing_pylon(o);
}

double span_efficiency(const aircraft_configuration& c, const aero::aircraft::aircraft_flowfield& f) {
  const auto& w = c.surfaces.front();
  double b = 0.0;
  for (const auto& s : w.sections) b = std::max(b, 2.0 * std::abs(s.leading_edge_A.y()));
  const double A = b * b / c.effective_reference_area();
  const double CL = f.lift_coefficient();
  return CL * CL / (std::numbers::pi * A * f.induced_drag_coefficient());
}

/// Ratio of the lift of the Trefftz-plane sheet that the drag is computed for (Γ piecewise
/// linear in y between strip midpoints, flat across the root of a symmetric wing, 0 at the tip)
/// to the lattice's Kutta–Joukowski lift (Γ constant over each strip), for a planar mirrored
/// wing in symmetric flight: Munk's bound e ≤ 1 holds exactly for the sheet's own lift.
double sheet_to_lattice_lift(const aero::aircraft::aircraft_flowfield& f) {
  std::vector<double> g, ya, yb;
  for (std::size_t j = 0; j < f.panels().size(); ++j) {
    const lattice_panel& p = f.panels()[j];
    if (p.mirrored || p.surface != 0) continue;
    if (p.row == 0) g.push_back(0.0), ya.push_back(p.bound_a.y()), yb.push_back(p.bound_b.y());
    g.back() += f.circulation()[Eigen::Index(j)];
  }
  double lattice = 0.0, sheet = g.front() * 0.5 * (ya.front() + yb.front());  // root: flat to y = 0
  for (std::size_t i = 0; i < g.size(); ++i) {
    lattice += g[i] * (yb[i] - ya[i]);
    if (i + 1 < g.size()) sheet += 0.5 * (g[i] + g[i + 1]) * 0.5 * (yb[i + 1] + ya[i + 1] - yb[i] - ya[i]);
  }
  sheet += 0.5 * g.back() * 0.5 * (yb.back() - ya.back());  // tip half-strip: linear to 0
  return sheet / lattice;
}

}  // namespace

TEST_CASE("With its default core the lattice matches an independent singular lattice on non-uniform meshes (Katz & Plotkin ch. 12)",
          "[aero_aircraft][vortex_lattice][vortex_core]") {
  // Same nodes, same control points: the two differ only by the core. Coincident trailing legs
  // share one core (vortex_lattice.hpp), so the core changes the velocity of a filament at a
  // control point at distance h ≥ half a strip width by (r_c/h)⁴ ≤ (2 f)⁴ = 1.6e-3 (f = 0.1)
  // relative, and only the nearest filaments are that close: 1e-3 on the lift slope.
  struct lattice_case {
    const char* name;
    aircraft_configuration c;
  };
  const lattice_case cases[] = {
      {"clipped delta, cosine 8x20", single_surface(wlad_flat_wing(8, 20, panel_spacing::cosine))},
      {"clipped delta, cosine 16x40", single_surface(wlad_flat_wing(16, 40, panel_spacing::cosine))},
      {"AR 6 rectangle, sine (tip-clustered) 4x24", single_surface(flat_wing(1.0, 1.0, 3.0, 0.0, 4, 24, panel_spacing::half_cosine_tip))},
      {"AR 5 taper 0.4 swept 30 deg, uniform 6x16", single_surface(flat_wing(1.0, 0.4, 1.75, 30.0 * units::degree, 6, 16))},
      {"WL/AD wing, pylon-station break, sine 8x20", wlad_lattice(false)},
      {"WL/AD wing and pylon", wlad_lattice(true)},
  };
  for (const lattice_case& k : cases) {
    const double library = lift_slope(aircraft_model(k.c, 0.0, lattice_only()));
    const double reference = singular_lattice(k.c).lift_slope();
    INFO(k.name << ": C_La library " << library << ", singular reference " << reference << ", ratio - 1 = "
                << library / reference - 1.0);
    validation_figure("vortex lattice: non-uniform meshes vs an independent singular lattice",
                      std::string("C_La ") + k.name, library, reference, 1e-3 * reference, "1/rad",
                      "singular horseshoe lattice written in the test (Katz & Plotkin ch. 12)");
    CHECK(std::abs(library / reference - 1.0) < 1e-3);
  }
}

TEST_CASE("The library's lattice at core fraction 0.001 reproduces the independent singular lattice (check of the reference)",
          "[aero_aircraft][vortex_lattice][vortex_core]") {
  // With r_c = 0.001 of the smallest adjacent strip the core effect is (0.002)⁴ ≈ 2e-11: the two
  // codes must agree to the solve's round-off.
  const auto c = single_surface(wlad_flat_wing(8, 20, panel_spacing::cosine));
  const double library = lift_slope(aircraft_model(c, 0.0, lattice_only(0.001)));
  const double reference = singular_lattice(c).lift_slope();
  INFO("C_La library " << library << ", singular reference " << reference);
  CHECK(library == Approx(reference).epsilon(1e-8));
}

TEST_CASE("Lift slopes do not depend on the core fraction below 0.1 on non-uniform lattices",
          "[aero_aircraft][vortex_lattice][vortex_core]") {
  // (2f)⁴ scaling: 1.6e-3 on the nearest filament at f = 0.1, 1.6e-7 at f = 0.01.
  const aircraft_configuration cases[] = {single_surface(wlad_flat_wing(16, 40, panel_spacing::cosine)),
                                          wlad_lattice(false), wlad_lattice(true)};
  for (const auto& c : cases) {
    const double a = lift_slope(aircraft_model(c, 0.0, lattice_only(0.1)));
    const double b = lift_slope(aircraft_model(c, 0.0, lattice_only(0.01)));
    const double d = lift_slope(aircraft_model(c, 0.0, lattice_only(0.001)));
    INFO("C_La at f = 0.1, 0.01, 0.001: " << a << ", " << b << ", " << d);
    validation_figure("vortex lattice: core independence", "C_La at core 0.1 vs 0.001", a, d, 1e-3 * d, "1/rad",
                      "(2f)^4 core error bound, vortex_lattice.hpp");
    validation_figure("vortex lattice: core independence", "C_La at core 0.01 vs 0.001", b, d, 1e-6 * d, "1/rad",
                      "(2f)^4 core error bound, vortex_lattice.hpp");
    CHECK(std::abs(a / d - 1.0) < 1e-3);
    CHECK(std::abs(b / d - 1.0) < 1e-6);
  }
}

TEST_CASE("The cosine-spaced clipped delta's lift slope converges monotonically under refinement",
          "[aero_aircraft][vortex_lattice][vortex_core][convergence]") {
  // Refinement ×1.5, ×1.33 of both counts; the singular lattice on the same nodes converges
  // monotonically from below, and the cored lattice must follow it (within 1e-3, first test).
  std::vector<double> slope, reference;
  for (auto [nc, ns] : {std::pair{4, 10}, {6, 15}, {8, 20}, {12, 30}, {16, 40}}) {
    const auto c = single_surface(wlad_flat_wing(nc, ns, panel_spacing::cosine));
    slope.push_back(lift_slope(aircraft_model(c, 0.0)));
    reference.push_back(singular_lattice(c).lift_slope());
    INFO(nc << "x" << ns << ": C_La " << slope.back() << ", singular " << reference.back());
    validation_figure("vortex lattice: cosine clipped delta refinement", "C_La " + std::to_string(nc) + "x" + std::to_string(ns),
                      slope.back(), reference.back(), 1e-3 * reference.back(), "1/rad",
                      "singular lattice on the same nodes",
                      figure_series{"cosine clipped delta C_La (lattice)", "spanwise strips", double(ns)});
    CHECK(std::abs(slope.back() / reference.back() - 1.0) < 1e-3);
  }
  for (std::size_t i = 2; i < slope.size(); ++i) {
    const double step = slope[i] - slope[i - 1], before = slope[i - 1] - slope[i - 2];
    INFO("steps " << before << " then " << step);
    CHECK(step * before > 0.0);                      // one direction
    CHECK(std::abs(step) < 1.2 * std::abs(before));  // not growing (refinement ratio 1.33–1.5)
  }
}

TEST_CASE("The induced velocity below the clipped delta's root matches the singular lattice (store positions)",
          "[aero_aircraft][vortex_lattice][vortex_core]") {
  // Points 0.3–1 m below the chord plane under the root chord, where a store hangs; the nearest
  // filament is ≥ 0.3 m away, the largest core 0.1 × 0.5 m: the core itself contributes < 1e-5;
  // what is checked is that the circulations are right. Tolerance 0.5 % of |q|.
  for (auto spacing : {panel_spacing::cosine, panel_spacing::half_cosine_tip}) {
    const auto c = single_surface(wlad_flat_wing(8, 20, spacing));
    const singular_lattice ref(c);
    const aircraft_model m(c, 0.0, lattice_only());
    const double alpha = 4.0 * units::degree;
    const auto f = m.flowfield(1.0, alpha);
    for (double x : {-2.0, -3.8, -6.0})
      for (double z : {0.3, 0.6, 1.0}) {
        const Eigen::Vector3d p(x, 0.0, z);
        const Eigen::Vector3d q = f.perturbation_velocity(p), r = ref.perturbation_velocity(f.freestream_A(), p);
        INFO("x " << x << ", z " << z << ": library " << q.transpose() << ", singular " << r.transpose());
        validation_figure("vortex lattice: induced velocity below the delta root",
                          "|q - q_singular| at x " + number_text(x) + " z " + number_text(z), (q - r).norm(), 0.0,
                          5e-3 * r.norm(), "1/V", "singular lattice written in the test");
        CHECK((q - r).norm() < 5e-3 * r.norm());
      }
  }
}

TEST_CASE("Planar wings have span efficiency e <= 1 and positive induced drag (Munk's theorem)",
          "[aero_aircraft][vortex_lattice][induced_drag]") {
  // The drag is the exact energy of a sheet inside the span (quadrature error ~1e-6), so for
  // the sheet's own lift e_sheet ≤ 1 is Munk's theorem. The lattice's lift exceeds the sheet's
  // by the tip half-strip's Γ_tip w_tip/4 (the lattice's tip legs lie on the tip itself), which
  // vanishes under refinement: e with the lattice lift may exceed 1 by twice that (checked
  // against the measured defect, and < 0.5 %).
  struct wing_case {
    const char* name;
    lifting_surface w;
  };
  const wing_case cases[] = {
      {"rectangle AR 6 uniform", flat_wing(1.0, 1.0, 3.0, 0.0, 4, 24)},
      {"rectangle AR 6 cosine", flat_wing(1.0, 1.0, 3.0, 0.0, 4, 24, panel_spacing::cosine)},
      {"rectangle AR 6 sine", flat_wing(1.0, 1.0, 3.0, 0.0, 4, 24, panel_spacing::half_cosine_tip)},
      {"rectangle AR 12 sine", flat_wing(1.0, 1.0, 6.0, 0.0, 4, 30, panel_spacing::half_cosine_tip)},
      {"rectangle AR 2 cosine", flat_wing(1.0, 1.0, 1.0, 0.0, 6, 16, panel_spacing::cosine)},
      {"taper 0.4 AR 5 swept 30 deg sine", flat_wing(1.0, 0.4, 1.75, 30.0 * units::degree, 6, 20, panel_spacing::half_cosine_tip)},
      {"taper 0.4 AR 5 uniform", flat_wing(1.0, 0.4, 1.75, 0.0, 6, 20)},
      {"clipped delta cosine", wlad_flat_wing(8, 20, panel_spacing::cosine)},
      {"clipped delta sine", wlad_flat_wing(8, 20, panel_spacing::half_cosine_tip)},
      {"clipped delta uniform", wlad_flat_wing(8, 20, panel_spacing::uniform)},
  };
  for (const wing_case& k : cases) {
    const auto c = single_surface(k.w);
    const aircraft_model m(c, 0.0);
    const auto f = m.flowfield(1.0, 3.0 * units::degree);
    const double e = span_efficiency(c, f), ratio = sheet_to_lattice_lift(f);
    const double e_sheet = e * ratio * ratio;
    INFO(k.name << ": C_Di " << f.induced_drag_coefficient() << ", e = " << e << ", e (sheet lift) = " << e_sheet
                << ", lift ratio sheet/lattice " << ratio);
    validation_figure("induced drag: Munk's theorem on planar wings", std::string("e (sheet lift) ") + k.name, e_sheet,
                      1.0, 0.1, "-", "Munk: e <= 1 (asserted one-sided)");
    CHECK(f.induced_drag_coefficient() > 0.0);
    CHECK(e_sheet <= 1.0);
    CHECK(e - 1.0 < 2.0 * (1.0 - ratio) + 1e-6);
    CHECK(e < 1.005);
    CHECK(e > 0.9);
  }
  // C_Di >= 0 also for the non-planar WL/AD wing with pylon, in sideslip
  const auto c = wlad_lattice(true);
  const aircraft_model m(c, 0.3);
  for (double a : {-4.0, 0.0, 4.0}) {
    const double cdi = m.flowfield(1.0, a * units::degree, 3.0 * units::degree).induced_drag_coefficient();
    INFO("WL/AD with pylon, alpha " << a << " deg: C_Di " << cdi);
    CHECK(cdi >= 0.0);
  }
}

TEST_CASE("The elliptic wing's span efficiency converges to 1 (Prandtl; Munk)",
          "[aero_aircraft][vortex_lattice][induced_drag][convergence]") {
  // Uniform strips, 2 chordwise panels; e_sheet ≤ 1 exactly (above). The lattice's own span
  // load is elliptic only to the lifting-surface and tip-sliver error (~0.1 %), so e tends to
  // 1 within 2e-3, and the changes with refinement shrink.
  std::vector<double> es;
  for (int N : {10, 20, 40, 80}) {
    const double semispan = 4.0;
    const auto w = sectioned_wing(semispan, N, 2, [](double eta) { return std::sqrt(1.0 - eta * eta); }, 0.25, 0.02);
    const auto c = single_surface(w);
    const aircraft_model m(c, 0.0);
    const auto f = m.flowfield(1.0, 2.0 * units::degree);
    const double A = 4.0 * semispan * semispan / w.total_area();
    const double e = f.lift_coefficient() * f.lift_coefficient() / (std::numbers::pi * A * f.induced_drag_coefficient());
    const double ratio = sheet_to_lattice_lift(f);
    es.push_back(e);
    validation_figure("induced drag: elliptic wing", "e at N = " + std::to_string(N), e, 1.0,
                      N >= 20 ? 2e-3 : not_asserted, "-", "Prandtl lifting line: e = 1 for the elliptic load",
                      figure_series{"elliptic wing span efficiency e", "strips", double(N)});
    INFO("N = " << N << ": e = " << e << ", e (sheet lift) = " << e * ratio * ratio);
    CHECK(e * ratio * ratio <= 1.0);
    if (N >= 20) CHECK(std::abs(e - 1.0) < 2e-3);
  }
  for (std::size_t i = 2; i < es.size(); ++i) CHECK(std::abs(es[i] - es[i - 1]) < std::abs(es[i - 1] - es[i - 2]));
}

}  // namespace STORESEP_UNITY_ID
