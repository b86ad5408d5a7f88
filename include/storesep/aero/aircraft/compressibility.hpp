#pragma once
/// @file
/// Subsonic compressibility by the Prandtl–Glauert rule in Göthert's form (report 002,
/// "Summary of Analytical Method": "an application of the Prandtl–Glauert rule accounts for
/// compressibility effects"; Göthert, NACA TM 1105, 1946).
///
/// The linearised potential equation β²φ_xx + φ_yy + φ_zz = 0, β = √(1 − M∞²), x along the
/// freestream, becomes Laplace's equation in the stretched frame x' = x/β, y' = y, z' = z with
/// φ(x, y, z) = Φ(x/β, y, z). Hence every singularity is placed and evaluated in the stretched
/// frame with incompressible kernels, and the physical perturbation velocity is
///   (u, v, w) = (Φ_x'/β, Φ_y', Φ_z'),
/// while flow tangency on the true geometry, (u∞ + u)·n = 0, reads q'·(n_x/β, n_y, n_z) = −u∞·n
/// (the true slopes as boundary condition on the stretched geometry). For a 2-D airfoil this
/// gives c_l = 2πα/β, the Prandtl–Glauert law. The stretch is along the body x axis of A, the
/// usual small-incidence approximation (x_A within a few degrees of the freestream).
/// Valid below the critical Mach number (`critical_mach.hpp`).

#include <Eigen/Core>
#include <cmath>

#include "storesep/core/config.hpp"
#include "storesep/core/error.hpp"

namespace storesep::aero::aircraft {

/// β = √(1 − M²); requires 0 <= M < 1.
STORESEP_DECL double prandtl_glauert_factor(double mach);

/// The Göthert stretch for a given β.
struct gothert_frame {
  double beta = 1.0;

  /// Physical point [m] → stretched point.
  Eigen::Vector3d to_stretched(const Eigen::Vector3d& p) const {
    return {p.x() / beta, p.y(), p.z()};
  }
  /// Stretched perturbation velocity → physical (u = u'/β).
  Eigen::Vector3d to_physical_velocity(const Eigen::Vector3d& q) const {
    return {q.x() / beta, q.y(), q.z()};
  }
  /// Weight w such that the physical normal velocity is q'·w for a true normal n.
  Eigen::Vector3d normal_weight(const Eigen::Vector3d& n) const {
    return {n.x() / beta, n.y(), n.z()};
  }
};

}  // namespace storesep::aero::aircraft

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/aero/aircraft/impl/compressibility.ipp"
#endif
