#pragma once
/// @file
/// Where a slender-body store model evaluates the aircraft's flowfield, over the poses the store
/// can take along its path: the points at which a precomputed flowfield grid must be accurate
/// (`aircraft/flowfield_grid.hpp`, `refine` and `measure`).
///
/// `store_load_points` gives, for one pose (CG in A, attitude R_AB), exactly the points
/// `slender_body_aero::wrench` queries: the body's axis stations, the apparent-mass end, the
/// base and each fin panel's control point. `store_path_poses` spreads poses over the path box:
/// CG offsets from carriage aft by up to `aft_drift`, sideways by ± `lateral_half_width`, down by
/// up to `drop_distance` (denser near carriage, where the field varies fastest: the drop is
/// sampled as u², u uniform), and pitch, yaw and roll each within ± `max_angle` of the carriage
/// attitude (15° by default: the flagship pitches 10° in 0.4 s), from a Halton sequence (deterministic, even in 6-D; Niederreiter, "Random Number
/// Generation and Quasi-Monte Carlo Methods", 1992, ch. 3). Pose 0 is the carriage pose.
/// `refine_along_path` refines a flowfield grid at these points, cross-checked at fresh poses.

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "storesep/aero/aircraft/flowfield_grid.hpp"
#include "storesep/aero/slender_body_aero.hpp"
#include "storesep/core/config.hpp"
#include "storesep/core/error.hpp"

namespace storesep::aero {

/// The extent of the poses (see the file comment) [m, rad].
struct store_path_extent {
  double drop_distance = 1.0, lateral_half_width = 0.3, aft_drift = 0.5;
  double max_angle = 15.0 * 3.14159265358979323846 / 180.0;
};

/// The flowfield points of `model` for the store's CG at `cg_A` with attitude `R_AB`; the nose
/// tip lies `cg_from_nose` [m] ahead of the CG on the body axis (report 002 layout).
template <class Model>
Eigen::Matrix3Xd store_load_points(const Model& model, double cg_from_nose, const Eigen::Vector3d& cg_A,
                                   const Eigen::Matrix3d& R_AB) {
  const store::body_stations& st = model.body_stations();
  std::size_t panels = 0;
  for (const store::fin_set_aero& fs : model.fin_sets()) panels += fs.panels.size();
  Eigen::Matrix3Xd p(3, static_cast<Eigen::Index>(st.size() + 2 + panels));
  const Eigen::Vector3d nose(cg_from_nose, 0, 0);
  Eigen::Index col = 0;
  for (std::size_t i = 0; i < st.size(); ++i) p.col(col++) = cg_A + R_AB * (nose - Eigen::Vector3d(st.x[i], 0, 0));
  p.col(col++) = cg_A + R_AB * (nose - Eigen::Vector3d(st.apparent_mass_end, 0, 0));
  p.col(col++) = cg_A + R_AB * (nose - Eigen::Vector3d(st.base, 0, 0));
  for (const store::fin_set_aero& fs : model.fin_sets())
    for (const store::fin_panel& f : fs.panels)
      p.col(col++) = cg_A + R_AB * (nose + Eigen::Vector3d(-fs.control_point_station,
                                                           fs.control_point_radius * f.span_y,
                                                           fs.control_point_radius * f.span_z));
  return p;
}

namespace detail {
/// The radical inverse of i in `base` (the Halton sequence's coordinate), in [0, 1).
STORESEP_DECL double radical_inverse(unsigned i, unsigned base);
}  // namespace detail

/// `poses` poses over the path (see the file comment): the CG in A and R_AB of each.
STORESEP_DECL std::vector<std::pair<Eigen::Vector3d, Eigen::Matrix3d>> store_path_poses(
    const carriage_placement& carriage, const store_path_extent& e, int poses);

/// The load points of `model` at every pose of `store_path_poses`, one block per pose.
template <class Model>
Eigen::Matrix3Xd store_path_samples(const Model& model, double cg_from_nose, const carriage_placement& carriage,
                                    const store_path_extent& e, int poses) {
  const auto all = store_path_poses(carriage, e, poses);
  Eigen::Matrix3Xd first = store_load_points(model, cg_from_nose, all.front().first, all.front().second);
  Eigen::Matrix3Xd out(3, first.cols() * static_cast<Eigen::Index>(all.size()));
  for (std::size_t n = 0; n < all.size(); ++n)
    out.middleCols(static_cast<Eigen::Index>(n) * first.cols(), first.cols()) =
        store_load_points(model, cg_from_nose, all[n].first, all[n].second);
  return out;
}

/// What `refine_along_path` did: errors [m/s] at the store's load points.
struct path_refinement {
  aircraft::grid_refinement last;  ///< the last round's refinement (its error: at the steering poses)
  aircraft::grid_error initial;    ///< the starting grid at the first block of poses
  aircraft::grid_error held_out;   ///< the final grid at the last block of poses, not used to steer
  int rounds = 0;
  int steering_poses = 0;
  bool tolerance_met = false;      ///< held_out.max ≤ tolerance
};

/// Refines `grid` along the store's path, cross-checked: round k refines at the first k blocks
/// of `poses_per_round` poses to 80 % of `tolerance` [m/s], then measures block k + 1, which it
/// has not seen; when that block errs by more than `tolerance` it joins the steering set and the
/// next round refines again (at most `max_rounds`). A refinement from samples alone can miss a
/// thin feature between them (a filament passing between poses); the fresh block catches that.
/// `max_nodes`: the node budget (the grid's `refine`).
template <class Model, class Flowfield>
path_refinement refine_along_path(aircraft::flowfield_grid<Flowfield>& grid, const Model& model, double cg_from_nose,
                                  const carriage_placement& carriage, const store_path_extent& e, int poses_per_round,
                                  double tolerance, std::size_t max_nodes, int max_rounds = 5) {
  require(max_rounds >= 1, "grid.max_rounds", max_rounds, "at least 1 round");
  const Eigen::Matrix3Xd all = store_path_samples(model, cg_from_nose, carriage, e, poses_per_round * (max_rounds + 1));
  const Eigen::Index block = all.cols() / (max_rounds + 1);
  path_refinement out;
  out.initial = grid.measure(all.leftCols(block));
  for (int k = 1; k <= max_rounds; ++k) {
    out.last = grid.refine(all.leftCols(block * k), 0.8 * tolerance, max_nodes);
    out.held_out = grid.measure(all.middleCols(block * k, block));
    out.rounds = k;
    out.steering_poses = poses_per_round * k;
    out.tolerance_met = out.held_out.max <= tolerance && out.last.error.max <= tolerance;
    if (out.tolerance_met || !out.last.tolerance_met) break;
  }
  return out;
}

}  // namespace storesep::aero

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/aero/impl/store_path_samples.ipp"
#endif
