#pragma once
/// @file
/// Forces and moments from panel pressure coefficients (design brief §5 stage 1 "Loads").
/// Closed panels: dF = −q Cp A n (n into the fluid: the pressure pushes the surface inwards);
/// thin sheets carry ΔCp = Cp_lower − Cp_upper: dF = +q ΔCp A n. Each panel's load acts at its
/// centroid (physical geometry, A axes); the moment is Σ (c − about) × dF.

#include <Eigen/Core>

#include "storesep/aero/panel/surface_mesh.hpp"
#include "storesep/core/config.hpp"

namespace storesep::aero::panel {

struct pressure_loads {
  Eigen::Vector3d force_A = Eigen::Vector3d::Zero();   ///< [N], A axes
  Eigen::Vector3d moment_A = Eigen::Vector3d::Zero();  ///< [N·m] about `about_A`, A axes
};

/// Integrates `cp` (one per panel, `panel_solution::pressure_coefficient`'s convention) times
/// `dynamic_pressure` [Pa] over the panels, of the on_store components only if `store_only`.
STORESEP_DECL pressure_loads integrate_pressure(const surface_mesh& mesh, const Eigen::VectorXd& cp,
                                                double dynamic_pressure, const Eigen::Vector3d& about_A,
                                                bool store_only);

}  // namespace storesep::aero::panel

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/aero/panel/impl/pressure_loads.ipp"
#endif
