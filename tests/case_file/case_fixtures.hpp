#pragma once
// Shared fixtures of the case-file tests: a small valid case (the generic store of report 003
// Table 1 in ft-slug-lbf), temporary directories, and a matcher for invalid_input's key path.

#include <catch2/catch.hpp>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <variant>

#include <nlohmann/json.hpp>

#include "storesep/core/error.hpp"
#include "storesep/core/units.hpp"
#include "storesep/io/case_file/case_spec.hpp"
#include "support/coarse_settings.hpp"

namespace storesep::test {

/// A valid case: the generic store released by its two pistons, aero none, 0.1 s.
inline nlohmann::json valid_case() {
  return nlohmann::json::parse(R"({
    "schema": "storesep-case/1",
    "name": "fixture",
    "units": "ft-slug-lbf",
    "store": {
      "weight": 2000, "cg_from_nose": 4.65,
      "inertia": {"Ixx": 20, "Iyy": 360, "Izz": 360},
      "reference": {"area": 2.18166, "length": 1.6667}
    },
    "flight": {"density": 0.0010292, "airspeed": 961.3, "mach": 0.95},
    "ejector": {"model": "pistons", "pistons": [
      {"name": "forward piston", "station": 4.06, "height_above_axis": 0.8333333, "force": 2400, "stroke": 0.33},
      {"name": "aft piston", "station": 5.73, "height_above_axis": 0.8333333, "force": 9600, "stroke": 0.33}]},
    "aero": {"model": "none"},
    "integrator": "classic_rk4",
    "step_controller": {"model": "fixed", "dt": 1e-4},
    "termination": {"end_time": 0.1}
  })");
}

/// A fresh, empty temporary directory, removed when the object goes.
class temp_dir {
 public:
  temp_dir() {
    static std::atomic<int> counter{0};
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    path_ = std::filesystem::temp_directory_path() /
            ("storesep_case_file_test_" + std::to_string(stamp) + "_" + std::to_string(counter++));
    std::filesystem::create_directories(path_);
  }
  ~temp_dir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  temp_dir(const temp_dir&) = delete;
  temp_dir& operator=(const temp_dir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  /// Writes `text` to `name` in the directory; returns its path.
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = path_ / name;
    std::ofstream(p) << text;
    return p;
  }

 private:
  std::filesystem::path path_;
};

/// The invalid_input that `f` throws (the test fails if it throws nothing).
template <class F>
invalid_input thrown_by(F&& f) {
  try {
    f();
  } catch (const invalid_input& e) {
    return e;
  }
  FAIL("expected an invalid_input exception, but nothing was thrown");
  throw std::logic_error("unreachable");
}

/// The spec a test builds: as read, except that under the sanitizers (support/coarse_settings.hpp)
/// a precomputed flowfield grid becomes the direct lattice field it interpolates. The grid's
/// set-up (minutes under ASan at the flagship's 267,546 nodes) is checked by
/// tests/aero_aircraft/flowfield_grid_test.cpp and tests/case_file/grid_trajectory_test.cpp.
/// The slender body a case's aero model holds: the model itself, or a synthesis's computation
/// (io/case_file/aero/synthesis.hpp), or null.
/// The coarse wing, pylon and generic store of full_potential_case_test.cpp at M 0.6 (SI), aero
/// model "full_potential" (the coupled full-potential store loads) with few panels and 0.5 m cells.
/// The store at carriage: CG at (-5.1562, 3.302, 0.6096) m in A, zero attitude. Used by
/// full_potential_aero_case_test.cpp and hostile_fp_inputs_test.cpp.
inline nlohmann::json coarse_fp_aero_case() {
  const double d = 1.6667 * units::foot, r = 0.5 * d;
  nlohmann::json c = nlohmann::json::parse(R"({
    "schema": "storesep-case/1",
    "name": "fp",
    "units": "SI",
    "store": {
      "mass": 907.185, "cg_from_nose": 1.41732,
      "inertia": {"Ixx": 27.116, "Iyy": 488.09, "Izz": 488.09},
      "reference": {"area": {"value": 2.18166, "unit": "ft^2"}, "length": {"value": 1.6667, "unit": "ft"}}
    },
    "flight": {"density": 0.53043, "airspeed": 200.0, "mach": 0.6, "angle_of_attack": 2},
    "ejector": {"model": "pistons", "pistons": [
      {"name": "forward piston", "station": 1.2375, "height_above_axis": 0.254, "force": 10675.7, "stroke": 0.1},
      {"name": "aft piston", "station": 1.7465, "height_above_axis": 0.254, "force": 42702.9, "stroke": 0.1}]},
    "aero": {"model": "full_potential", "CA": 0.3,
             "paneling": {"body": {"axial": 12, "circumferential": 8}, "surface": {"chordwise": 4},
                          "fins": {"chordwise": 2, "spanwise": 1}},
             "drop_distance": 0.5, "lateral_half_width": 0.2, "aft_drift": 0.2,
             "full_potential": {"spacing": 0.5, "margin": 0.5}},
    "aircraft": {
      "surfaces": [
        {"name": "wing", "kind": "wing", "mirrored": true, "chordwise_panels": 4, "spanwise_panels": 8,
         "spanwise_spacing": "half_cosine_tip",
         "sections": [
           {"leading_edge_A": [0, 0, 0], "chord": 7.62, "airfoil": {"name": "NACA 64A010"}},
           {"leading_edge_A": [-3.302, 3.302, 0], "chord": 4.318, "airfoil": {"name": "NACA 64A010"}},
           {"leading_edge_A": [-6.604, 6.604, 0], "chord": 1.016, "airfoil": {"name": "NACA 64A010"}}]},
        {"name": "pylon", "kind": "pylon", "mirrored": true, "chordwise_panels": 3, "spanwise_panels": 2,
         "sections": [
           {"leading_edge_A": [-4.1402, 3.302, 0], "chord": 2.032,
            "airfoil": {"thickness": "ogive_flat_ogive", "thickness_ratio": 0.1}},
           {"leading_edge_A": [-4.1402, 3.302, 0.3556], "chord": 2.032,
            "airfoil": {"thickness": "ogive_flat_ogive", "thickness_ratio": 0.1}}]}]
    },
    "integrator": "classic_rk4",
    "step_controller": {"model": "fixed", "dt": 5e-4},
    "termination": {"end_time": 0.02}
  })");
  c["store"]["geometry"] = {
      {"body", nlohmann::json::array({{{"shape", "tangent_ogive_nose"}, {"length", 0.762}, {"radius", r}},
                            {{"shape", "cylinder"}, {"length", 1.524}},
                            {{"shape", "tangent_ogive_boattail"}, {"length", 0.7366}, {"radius", 0.1524}}})},
      {"fins", nlohmann::json::array({{{"count", 4},
                             {"orientation", "x"},
                             {"root_chord", 0.38},
                             {"tip_chord", 0.10},
                             {"semispan", 0.28},
                             {"leading_edge_sweep", 45},
                             {"root_leading_edge_station", 0.762 + 1.524 + 0.7366 - 0.38}}})}};
  c["carriage"] = {{"cg_A", {-4.1402 - 1.016, 3.302, 0.3556 + r}}};
  return c;
}

inline io::case_file::slender_body_spec* slender_body_of(io::case_file::case_spec& s) {
  if (auto* syn = std::get_if<io::case_file::synthesis_spec>(&s.aero))
    return std::get_if<io::case_file::slender_body_spec>(&syn->computed.model);
  return std::get_if<io::case_file::slender_body_spec>(&s.aero);
}

inline io::case_file::case_spec coarse_for_sanitizers(io::case_file::case_spec s) {
  auto* sb = slender_body_of(s);
  if (coarse_under_sanitizers && sb && sb->flowfield.model == io::case_file::flowfield_kind::grid)
    sb->flowfield.model = io::case_file::flowfield_kind::vortex_lattice;
  return s;
}

/// An example case's coupled full-potential flowfield (aero/slender_body.hpp full_potential_spec)
/// at a test's cost, for the tests that build every example case: evaluated directly (no grid),
/// 1 m field cells, coarse aircraft panels, at most 4 outer iterations and a warning instead of
/// a refusal when the coupling has not converged by then. Other cases are returned unchanged;
/// the spec's reading and writing are checked on the case as written. A synthesis's computation
/// (aero model "synthesis") is made cheap the same way.
inline io::case_file::case_spec cheap_full_potential(io::case_file::case_spec s) {
  if (auto* fa = std::get_if<io::case_file::full_potential_aero_spec>(&s.aero)) {
    // Aero model "full_potential": the same, its box's spacing kept (the store path's box is
    // shallow), coarse store and aircraft panels.
    io::case_file::full_potential_spec fp = fa->full_potential_settings();
    fp.max_outer_iterations = fp.max_outer_iterations < 4 ? fp.max_outer_iterations : 4;
    fp.unconverged = io::case_file::full_potential_unconverged::warn;
    fa->full_potential = fp;
    fa->solver.paneling.surface = {4, 0};
    fa->solver.paneling.body = {12, 8};
    fa->solver.paneling.fins.chordwise = 2;
    fa->solver.paneling.fins.spanwise = 1;
    return s;
  }
  auto* sb = slender_body_of(s);
  if (!sb || !sb->flowfield.uses_full_potential()) return s;
  io::case_file::flowfield_spec& f = sb->flowfield;
  f.model = io::case_file::flowfield_kind::full_potential;
  io::case_file::full_potential_spec fp = f.full_potential_settings();
  fp.spacing = fp.spacing > 1.0 ? fp.spacing : 1.0;
  fp.max_outer_iterations = fp.max_outer_iterations < 4 ? fp.max_outer_iterations : 4;
  fp.unconverged = io::case_file::full_potential_unconverged::warn;
  f.full_potential = fp;
  io::case_file::panel_solver_spec ps = f.panel_settings();
  ps.paneling.surface = {4, 0};
  f.panel = ps;
  return s;
}

}  // namespace storesep::test
