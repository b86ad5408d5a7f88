// Grid convergence of the flagship's M 0.95 full-potential flowfield (examples/cases/
// generic_store_release_fp.json, report 000's coupled method): the store's carriage loads
// (slender body, report 002) in the DIRECT coupled flowfield (flowfield "full_potential", the
// case's own box rule and settings; no grid, so the figures are the field's, not the path
// grid's) at three cell edges h (stretched: 1.25, 1, 0.75 m), with the band field by Newton after one Picard step
// (`band_newton`, `band_picard_steps` 1: from the freestream 3 Picard steps run away at the
// upstream box face for h ≤ 0.75 m, see the case's note) and an outer budget of 80 iterations.
// Printed: CN, Cm, CY, Cn per level, the coupling's figures, whether each load changes
// monotonically, and the Richardson estimate from the three levels (order p from
// (f₁ − f₂)/(f₂ − f₃) = (h₁ᵖ − h₂ᵖ)/(h₂ᵖ − h₃ᵖ), extrapolated f₃ + (f₃ − f₂)/((h₂/h₃)ᵖ − 1)).
// Asserted: every level's coupling converges (a refused build throws) and its loads are finite;
// the convergence itself is reported, not asserted (the study's figures are in the case's note).
// Opt-in (minutes): build/tests/storesep_case_file_tests "[fp_grid_slow]" -s
//
// And where the flagship's path grid over that field errs ("[fp_path_slow]", ~1 min a case):
// the grid built and refined exactly as the case's (build_slender_body.ipp), then its error at
// every sampled load point against the direct field, split by the point's distance from the
// pylon's bounding box, and the volume sources' part alone along lines through the worst point.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "aero_store/store_query.hpp"
#include "storesep/aero/aircraft/flowfield_grid.hpp"
#include "storesep/aero/flowfield/uniform_flowfield.hpp"
#include "storesep/aero/store_path_samples.hpp"
#include "storesep/io/case_file/build.hpp"
#include "storesep/io/case_file/build_full_potential.hpp"
#include "storesep/io/case_file/build_slender_body.hpp"
#include "storesep/io/case_file/parse.hpp"

namespace STORESEP_UNITY_ID {

namespace {

using namespace storesep;
using namespace storesep::io::case_file;

/// Richardson's order p for three levels h1 > h2 > h3 (bisection on p in (0.1, 8)); NaN when the
/// differences change sign (no monotone convergence) or no root lies in the range.
double richardson_order(const double h[3], const double f[3]) {
  const double ratio = (f[0] - f[1]) / (f[1] - f[2]);
  if (!(ratio > 0.0) || !std::isfinite(ratio)) return std::nan("");
  auto g = [&](double p) { return (std::pow(h[0], p) - std::pow(h[1], p)) / (std::pow(h[1], p) - std::pow(h[2], p)) - ratio; };
  double lo = 0.1, hi = 8.0;
  if (g(lo) * g(hi) > 0.0) return std::nan("");
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (g(lo) * g(mid) <= 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

TEST_CASE("The M 0.95 full-potential flowfield's carriage loads on three grids (the study)", "[.][fp_grid_slow]") {
  const std::filesystem::path file = std::filesystem::path(STORESEP_TEST_DATA_DIR) / "generic_store_release_fp.json";
  // 0.5 m does not finish in 10 min on one core: the band's conjugate gradients on the
  // incomplete Cholesky of the solve's first operator take 97 % of the time (perf), also with
  // Newton and with the factor refreshed at every iterate (tried). So the levels are 1.25, 1, 0.75.
  const double h[3] = {1.25, 1.0, 0.75};
  double CN[3], Cm[3], CY[3], Cn[3];
  std::ostringstream report;
  for (int level = 0; level < 3; ++level) {
    case_spec c = parse_case_file(file);
    auto& sb = std::get<slender_body_spec>(c.aero);
    sb.flowfield.model = flowfield_kind::full_potential;
    full_potential_spec fs = sb.flowfield.full_potential_settings();
    fs.spacing = h[level];
    fs.band_newton = true;
    fs.band_picard_steps = 1;
    fs.max_outer_iterations = 80;
    sb.flowfield.full_potential = fs;
    const auto t0 = std::chrono::steady_clock::now();
    const case_setup s = build_case(c);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const aero_coefficients<double> k = test::coefficients_at(s.aero, s.carriage, s.flight, s.store);
    CN[level] = k.CN;
    Cm[level] = k.Cm;
    CY[level] = k.CY;
    Cn[level] = k.Cn;
    report << std::fixed << std::setprecision(4) << "h " << h[level] << " m: CN " << k.CN << ", Cm " << k.Cm << ", CY " << k.CY
           << ", Cn " << k.Cn << " (" << std::setprecision(1) << seconds << " s; " << s.aero_description << ")\n";
    CHECK(std::isfinite(k.CN));
    CHECK(std::isfinite(k.Cm));
    CHECK(std::isfinite(k.CY));
    CHECK(std::isfinite(k.Cn));
  }
  const char* names[4] = {"CN", "Cm", "CY", "Cn"};
  const double* loads[4] = {CN, Cm, CY, Cn};
  for (int q = 0; q < 4; ++q) {
    const double* f = loads[q];
    const bool monotone = (f[0] - f[1]) * (f[1] - f[2]) > 0.0;
    const double p = richardson_order(h, f);
    report << std::setprecision(4) << names[q] << ": " << (monotone ? "monotone" : "NOT monotone") << ", changes "
           << f[1] - f[0] << " then " << f[2] - f[1];
    if (std::isfinite(p))
      report << ", Richardson order " << std::setprecision(2) << p << ", extrapolated " << std::setprecision(4)
             << f[2] + (f[2] - f[1]) / (std::pow(h[1] / h[2], p) - 1.0);
    report << "\n";
  }
  WARN(report.str());
}

TEST_CASE("Where the flagship's path grid over the full-potential field misses its tolerance", "[.][fp_path_slow]") {
  // The grid's measured error at the store's load points along the path (refine_along_path's
  // held-out poses; the run's warning) is the panel part's singular near field at the pylon: a
  // pose of the Halton set (±15° pitch at carriage) puts a load point inside the pylon, another
  // 5–9 mm under its lower edge, where the panels' velocity changes by O(V) within 1 cm. The
  // volume sources' part is smooth there (it changes by ≲ 1e-3 V per cm) and the path box lies
  // inside the field's box (no point meets the box face). Measured (Dec 2026): M 0.95 (h 1 m)
  // held-out max 13.5 % of V at one point inside the pylon; every other held-out point 1.15 %;
  // all 2400 poses, points ≥ 5 cm off the pylon's box 1.15 %. M 0.6 (h 0.5 m): 4.05 % 9 mm
  // under the pylon's trailing edge; ≥ 2 cm off 1.00 %, ≥ 5 cm off 0.81 %, ≥ 10 cm off 0.64 %.
  // Asserted: off the pylon (≥ 5 cm) within 1.5 × the case's path tolerance, and the volume part's
  // largest change over 1 cm steps through the worst point below 1e-2 V (it is a smooth field).
  for (const char* name : {"generic_store_release_fp.json", "generic_store_release_m06_fp.json"}) {
    const case_spec c = parse_case_file(std::filesystem::path(STORESEP_TEST_DATA_DIR) / name);
    const auto fc = build_flight(c.flight);
    const double V = fc.airspeed;
    full_potential_build b = make_full_potential_flowfield(c, fc);
    REQUIRE(b.field);
    const aero::full_potential::field_panel_flowfield& F = *b.field;
    const slender_body_spec& s = std::get<slender_body_spec>(c.aero);
    const flowfield_spec& f = s.flowfield;
    const geometry::store_geometry g = make_store_geometry(c.store);
    const aero::carriage_placement carriage = make_carriage_placement(c.carriage);
    const aero::aircraft::grid_box box =
        aero::aircraft::store_path_box(carriage.cg_A, g.body.length(), f.drop_distance, f.lateral_half_width, f.aft_drift, f.margin);
    for (int k = 0; k < 8; ++k) {  // the path box inside the field's box
      const Eigen::Vector3d p(k & 1 ? box.upper_A.x() : box.lower_A.x(), k & 2 ? box.upper_A.y() : box.lower_A.y(),
                              k & 4 ? box.upper_A.z() : box.lower_A.z());
      CHECK(F.volume().in_lookup(F.placement().axes_A.transpose() * (p - F.placement().origin_A)));
    }
    const aero::slender_body_aero<double, aero::uniform_flowfield> probe(g, s.axial_force_coefficient, carriage,
                                                                         aero::uniform_flowfield(V), aero::slender_body_options{});
    const aero::store_path_extent extent{f.drop_distance, f.lateral_half_width, f.aft_drift};
    aero::aircraft::flowfield_grid<aero::full_potential::field_panel_flowfield> grid(F, box, f.spacing);
    const aero::path_refinement pr = aero::refine_along_path(grid, probe, c.store.cg_from_nose, carriage, extent, path_poses,
                                                             f.path_tolerance * V, static_cast<std::size_t>(f.max_nodes));
    // The pylon's bounding box (the case's pylon: root and tip sections at the same x, chord, t/c)
    const auto& pylon = c.aircraft->surfaces.at(1);
    REQUIRE(pylon.name == "pylon");
    const auto& root = pylon.sections.front();
    const auto& tip = pylon.sections.back();
    const double chord = root.chord, half_thickness = 0.5 * 0.1 * chord;
    const Eigen::Vector3d lo(root.leading_edge_A[0] - chord, root.leading_edge_A[1] - half_thickness, root.leading_edge_A[2]),
        hi(root.leading_edge_A[0], root.leading_edge_A[1] + half_thickness, tip.leading_edge_A[2]);
    const Eigen::Matrix3Xd all = aero::store_path_samples(probe, c.store.cg_from_nose, carriage, extent, path_poses * 6);
    const double thresholds[4] = {0.0, 0.02, 0.05, 0.1};
    double worst[4] = {0, 0, 0, 0}, worst_all = 0.0;
    Eigen::Vector3d worst_point = Eigen::Vector3d::Zero();
    for (Eigen::Index j = 0; j < all.cols(); ++j) {
      const Eigen::Vector3d p = all.col(j);
      if (!box.contains(p)) continue;
      const bool inside = (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
      const double distance = inside ? -1.0 : (lo - p).cwiseMax(p - hi).cwiseMax(Eigen::Vector3d::Zero()).norm();
      const double e = (grid.perturbation_velocity(p) - F.perturbation_velocity(p)).norm() / V;
      if (e > worst_all) {
        worst_all = e;
        worst_point = p;
      }
      for (int t = 0; t < 4; ++t)
        if (distance >= thresholds[t]) worst[t] = std::max(worst[t], e);
    }
    double volume_step = 0.0;
    for (int a = 0; a < 3; ++a)
      for (int k = -10; k < 10; ++k) {
        Eigen::Vector3d p = worst_point, q = worst_point;
        p[a] += 0.01 * k;
        q[a] += 0.01 * (k + 1);
        volume_step = std::max(volume_step, (F.volume_velocity_A(q) - F.volume_velocity_A(p)).norm() / V);
      }
    WARN(name << ": path grid " << grid.nodes().transpose() << " nodes; held-out max " << 100 * pr.held_out.max / V
              << " % of V, steering " << 100 * pr.last.error.max / V << " %; over all " << all.cols()
              << " sampled points max " << 100 * worst_all << " % at " << worst_point.transpose()
              << "; points off the pylon's box by >= 0 / 2 / 5 / 10 cm: " << 100 * worst[0] << " / " << 100 * worst[1] << " / "
              << 100 * worst[2] << " / " << 100 * worst[3] << " %; the volume part's largest change over 1 cm through the worst point "
              << volume_step << " V (tolerance " << 100 * f.path_tolerance << " %)");
    CHECK(worst[2] <= 1.5 * f.path_tolerance);
    CHECK(volume_step < 1e-2);
  }
}

}  // namespace STORESEP_UNITY_ID
