#pragma once
// The field box of the full_potential_aero tests (fp_aero, fp_unsteady): the coarse WL/AD half
// wing and pylon and the store's path 1 m down from carriage, in the solver frame S of
// solver_placement::for_flight(0, 0, carriage CG), stretched (ξ = x_S/β) and padded by 1 m.
#include <Eigen/Core>

#include <cmath>

#include "aero_panel/policy_fixtures.hpp"
#include "storesep/aero/full_potential/box_grid.hpp"
#include "storesep/aero/full_potential/full_potential_flowfield.hpp"
#include "storesep/aero/panel/paneling.hpp"
#include "storesep/aero/store/generic_store.hpp"

namespace storesep::test {

inline aero::full_potential::box_grid_settings store_path_box(double mach, double h) {
  const auto p = aero::full_potential::solver_placement::for_flight(0.0, 0.0, carriage_cg_A());
  const aero::panel::surface_mesh a = aero::panel::mesh_aircraft(coarse_wlad(), coarse_paneling());
  const aero::panel::surface_mesh s =
      aero::panel::mesh_store(aero::generic_store_geometry(), aero::generic_store_cg_station, coarse_paneling());
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  auto add = [&](const Eigen::Vector3d& x_A) {
    const Eigen::Vector3d x_S = p.axes_A.transpose() * (x_A - p.origin_A);
    lo = lo.cwiseMin(x_S);
    hi = hi.cwiseMax(x_S);
  };
  for (const Eigen::Vector3d& v : a.vertices) add(v);
  for (const Eigen::Vector3d& v : s.vertices) {
    add(v + carriage_cg_A());
    add(v + carriage_cg_A() + Eigen::Vector3d(0, 0, 1.0));
  }
  const double beta = std::sqrt(1.0 - mach * mach);
  aero::full_potential::box_grid_settings g;
  g.spacing = h;
  g.stretch_mach = mach;
  g.lower = Eigen::Vector3d((lo.x() - 1.0) / beta, lo.y() - 1.0, lo.z() - 1.0);
  g.upper = Eigen::Vector3d((hi.x() + 1.0) / beta, hi.y() + 1.0, hi.z() + 1.0);
  return g;
}

}  // namespace storesep::test
