#pragma once
/// @file
/// The parent aircraft's flowfield from the 3-D panel method: the aircraft alone
/// (`mesh_aircraft`) solved by `panel_method` once per flight condition (V∞, α, β), as
/// `aircraft_flowfield` does with report 002's vortex lattice. A `panel_flowfield` is a cheap
/// immutable value (it shares the solver, with its factorised matrix, and the solution) that
/// satisfies `AircraftFlowfield` (aero/flowfield/concepts.hpp), so `slender_body_aero` runs in
/// it and `flowfield_grid<panel_flowfield>` tabulates it.
///
/// Conventions (aero/flowfield/concepts.hpp): A axes (x forward, y starboard, z down),
/// u∞_A = −V∞ (cα cβ, sβ, sα cβ); `perturbation_velocity` is the disturbance ∇φ only (the
/// total air velocity relative to the aircraft is u∞_A + it), in physical (unstretched) A axes
/// at the solver's Mach number (Göthert's rule inside `panel_method`).
///
/// Cost: the solution's cluster far field (cluster_field.hpp, built once here: its error and
/// cost are on `default_cluster_factor`) instead of the direct sum over every panel and wake
/// strip (about 28 µs CPU per point at 1,888 aircraft panels; the lattice: 8 µs at 436
/// unknowns; benchmarks/aero_panel_bench.cpp). For trajectories a grid is cheaper still
/// (`flowfield_grid`, flowfield "grid" with "source": "panel").
///
/// Validity (`flowfield_validity_warnings`, found by argument-dependent lookup from
/// slender_body_aero, also through a grid): where the solution's smallest surface Cp on the
/// wings (`minimum_surface_pressure`) lies below the critical pressure coefficient Cp*(M∞) (sonic local
/// flow: the isentropic relation with the local Mach number 1),
/// the flow is locally supersonic and the linear potential (Prandtl–Glauert / Göthert) method
/// is outside its validity: a warning naming the component and both values. It plays the part
/// that the Korn estimate (aero/aircraft/critical_mach.hpp) plays for the lattice, from the
/// panel solution's own pressures.

#include <Eigen/Core>
#include <cmath>
#include <iomanip>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "storesep/aero/aircraft/aircraft_configuration.hpp"
#include "storesep/aero/flowfield/aircraft_axes.hpp"
#include "storesep/aero/flowfield/concepts.hpp"
#include "storesep/aero/panel/panel_method.hpp"
#include "storesep/aero/panel/paneling.hpp"
#include "storesep/core/error.hpp"

namespace storesep::aero::panel {

/// The critical pressure coefficient: Cp at which the local Mach number is 1 in isentropic flow
/// from freestream Mach `mach` (γ = 1.4): Cp* = 2/(γM²) [((2 + (γ−1)M²)/(γ+1))^(γ/(γ−1)) − 1].
inline double critical_pressure_coefficient(double mach) {
  constexpr double g = 1.4;
  if (!(mach > 0.0)) return -std::numeric_limits<double>::infinity();
  return 2.0 / (g * mach * mach) * (std::pow((2.0 + (g - 1.0) * mach * mach) / (g + 1.0), g / (g - 1.0)) - 1.0);
}

/// The smallest Cp of a solution on the closed wings of its mesh and where it is: the wing's
/// suction peak is what sets the critical Mach number (as Korn's estimate uses the wing). Other
/// components are left out: pylons, fin roots, caps and flat bases have convex sharp edges where
/// potential flow's velocity is unbounded, so their panel Cp grows without bound with refinement
/// and says nothing about the freestream's critical Mach number; thin sheets carry ΔCp, not a
/// surface Cp. A mesh without a closed wing: every closed component.
struct surface_pressure_minimum {
  double cp = std::numeric_limits<double>::infinity();
  int panel = -1;
  std::string component;
};

inline surface_pressure_minimum minimum_surface_pressure(const surface_mesh& mesh, const Eigen::VectorXd& cp) {
  surface_pressure_minimum m;
  bool wings = false;
  for (const component& c : mesh.components) wings = wings || (c.type == surface_type::closed && c.role == component_role::wing);
  for (const component& c : mesh.components) {
    if (c.type != surface_type::closed || (wings && c.role != component_role::wing)) continue;
    for (int i = c.first_panel; i < c.first_panel + c.panel_count; ++i)
      if (cp[i] < m.cp) {
        m.cp = cp[i];
        m.panel = i;
        m.component = c.name;
      }
  }
  return m;
}

/// The warning text when the solution's smallest closed-surface Cp is below Cp*(mach).
inline std::optional<std::string> supercritical_warning(const surface_mesh& mesh, const Eigen::VectorXd& cp,
                                                        double mach) {
  const surface_pressure_minimum m = minimum_surface_pressure(mesh, cp);
  const double cp_star = critical_pressure_coefficient(mach);
  if (m.panel < 0 || !(m.cp < cp_star)) return std::nullopt;
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(2);
  os << "M " << mach << ": the panel solution's smallest wing surface Cp " << std::setprecision(3) << m.cp
     << " (component '" << m.component << "') is below the critical Cp* " << cp_star
     << ": the flow is locally supersonic there; the panel method (linear potential flow with "
        "Goethert's rule) is valid only below the critical Mach number; results are outside its validity";
  return os.str();
}

class panel_flowfield {
 public:
  /// The aircraft's panel solution at airspeed V [m/s], incidence α and sideslip β [rad].
  /// @throws invalid_input for a null solver, a non-positive speed or non-finite angles.
  panel_flowfield(std::shared_ptr<const panel_method> method, double airspeed, double alpha, double sideslip = 0.0)
      : method_(std::move(method)), V_(airspeed), alpha_(alpha), beta_(sideslip) {
    require(method_ != nullptr, "aero.flowfield", "null", "a panel_method of the aircraft");
    require(std::isfinite(V_) && V_ > 0.0, "flight.airspeed", V_, "an airspeed > 0 m/s");
    require(std::isfinite(alpha_) && std::isfinite(beta_), "flight.angle_of_attack", alpha_,
            "finite incidence and sideslip");
    u_inf_ = freestream_in_aircraft_axes(V_, alpha_, beta_);
    onset_flow onset;
    onset.freestream_A = u_inf_;
    solution_ = std::make_shared<const panel_solution>(method_->solve(onset));
    field_ = method_->cluster_field_of(*solution_);
  }

  /// A solution of `method` computed elsewhere for the onset u∞(V, α, β) — the field–panel
  /// coupling's (full_potential/field_panel_solver.hpp), whose sources answer the volume
  /// field's velocity as well (full_potential/field_panel_flowfield.hpp adds that velocity).
  /// @throws invalid_input for a null solver, a non-positive speed, non-finite angles or a
  ///         solution whose sizes are not the method's.
  panel_flowfield(std::shared_ptr<const panel_method> method, panel_solution solution, double airspeed, double alpha,
                  double sideslip = 0.0)
      : method_(std::move(method)), V_(airspeed), alpha_(alpha), beta_(sideslip) {
    require(method_ != nullptr, "aero.flowfield", "null", "a panel_method of the aircraft");
    require(std::isfinite(V_) && V_ > 0.0, "flight.airspeed", V_, "an airspeed > 0 m/s");
    require(std::isfinite(alpha_) && std::isfinite(beta_), "flight.angle_of_attack", alpha_,
            "finite incidence and sideslip");
    require(solution.doublet.size() == static_cast<Eigen::Index>(method_->physical_panels().size()), "aero.flowfield.solution",
            solution.doublet.size(), "one doublet per panel of the method");
    u_inf_ = freestream_in_aircraft_axes(V_, alpha_, beta_);
    solution_ = std::make_shared<const panel_solution>(std::move(solution));
    field_ = method_->cluster_field_of(*solution_);
  }

  /// Disturbance velocity at p_A [m], A axes [m/s].
  Eigen::Vector3d perturbation_velocity(const Eigen::Vector3d& p_A) const {
    Eigen::Matrix3Xd point(3, 1), out;
    point.col(0) = p_A;
    perturbation_velocities(point, out);
    return out.col(0);
  }
  /// The same for the columns of `points_A` (3×N); `out_A` is resized to 3×N (batched, parallel
  /// over the points with the solver's thread count: bit-identical for any count).
  void perturbation_velocities(const Eigen::Matrix3Xd& points_A, Eigen::Matrix3Xd& out_A) const {
    if (field_) return method_->perturbation_velocities(*field_, points_A, out_A);
    method_->perturbation_velocities(*solution_, points_A, out_A);
  }
  double freestream_speed() const { return V_; }
  const Eigen::Vector3d& freestream_A() const { return u_inf_; }
  double alpha() const { return alpha_; }
  double sideslip() const { return beta_; }
  double mach() const { return method_->mach(); }

  const panel_method& method() const { return *method_; }
  const panel_solution& solution() const { return *solution_; }
  const surface_mesh& mesh() const { return method_->mesh(); }

 private:
  std::shared_ptr<const panel_method> method_;
  double V_, alpha_, beta_;
  Eigen::Vector3d u_inf_ = Eigen::Vector3d::Zero();
  std::shared_ptr<const panel_solution> solution_;
  std::shared_ptr<const cluster_field> field_;  ///< the solution's cluster far field (null: the direct sum)
};

static_assert(AircraftFlowfield<panel_flowfield>);

/// The aircraft alone, paneled and factorised at `mach` (the solver a `panel_flowfield` shares).
/// @throws invalid_input for a bad configuration, paneling, Mach number or options (key paths
///         "aircraft.…", "aero.paneling.…", "flight.mach").
inline std::shared_ptr<const panel_method> aircraft_panel_method(const aircraft::aircraft_configuration& aircraft,
                                                                 double mach, const paneling_options& paneling,
                                                                 const panel_method_options& options = {}) {
  paneling.validate("aero.paneling");
  options.validate("aero");
  return std::make_shared<const panel_method>(mesh_aircraft(aircraft, paneling), mach, options);
}

/// The validity warnings of the flowfield at `mach` (see the file comment).
inline std::vector<std::string> flowfield_validity_warnings(const panel_flowfield& f, double mach) {
  std::vector<std::string> out;
  if (auto w = supercritical_warning(f.mesh(), f.solution().pressure_coefficient, mach)) out.push_back(*w);
  return out;
}

}  // namespace storesep::aero::panel
