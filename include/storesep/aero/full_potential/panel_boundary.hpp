#pragma once
/// @file
/// Issue 11 stage 2: the field box's Dirichlet value from the panel method's integral
/// representation (report 000 eq. 4, the far field "satisfied by the integral representation";
/// the design brief §5 stage 2 "Box boundary"): Φ = x + φ_panels/V∞ at points of the solver's
/// frame S (full_potential_flowfield.hpp: `solver_placement`, x_S along the freestream, U∞ = 1,
/// lengths in metres). φ_panels is `panel_method::perturbation_potentials` in A axes, linear PG
/// (the Göthert kernel), so it holds the lift (the wakes' jump across a box face crossing a wake
/// sheet) and the whole aircraft's thickness, also outside the box. The field-source term of
/// eq. 4 (the volume integral of the nonlinear remainder G_nl, volume_integral.hpp) is the next
/// part: it adds to the same points.
///
/// `field_solver_settings::boundary_potentials` takes it (closed bodies for now; a lifting body
/// needs the coupling, whose Γ the box faces must carry). The values are evaluated once per solution (a box of n cells a side has 6 n² boundary faces:
/// evaluate them in one `potentials` call, in parallel through the panel method's threads).

#include <Eigen/Core>

#include <string>

#include "storesep/aero/full_potential/full_potential_flowfield.hpp"
#include "storesep/aero/panel/panel_method.hpp"
#include "storesep/core/error.hpp"

namespace storesep::aero::full_potential {

class panel_boundary {
 public:
  /// `method` and `solution` must outlive this object (it keeps references); V∞ [m/s].
  panel_boundary(const panel::panel_method& method, const panel::panel_solution& solution,
                 const solver_placement& placement, double airspeed)
      : method_(method), solution_(solution), placement_(placement), airspeed_(airspeed) {
    placement_.validate("boundary.placement");
    require(airspeed > 0.0 && std::isfinite(airspeed), "boundary.airspeed", airspeed, "a positive airspeed [m/s]");
  }

  /// Total potential Φ = x_S + φ/V∞ (freestream units × m) at the columns of `points_S` (physical, S).
  void potentials(const Eigen::Matrix3Xd& points_S, Eigen::VectorXd& out) const {
    const Eigen::Matrix3Xd points_A = (placement_.axes_A * points_S).colwise() + placement_.origin_A;
    method_.perturbation_potentials(solution_, points_A, out);
    out = points_S.row(0).transpose() + out / airspeed_;
  }
  double potential(const Eigen::Vector3d& p_S) const {
    Eigen::VectorXd out;
    potentials(p_S, out);
    return out[0];
  }

  const solver_placement& placement() const { return placement_; }

 private:
  const panel::panel_method& method_;
  const panel::panel_solution& solution_;
  solver_placement placement_;
  double airspeed_;
};

}  // namespace storesep::aero::full_potential
