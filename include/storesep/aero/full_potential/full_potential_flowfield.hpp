#pragma once
/// @file
/// Issue 11 stage 4, first product (the design brief §5 stage 4): a solved 3-D full-potential
/// field (`field_solver`) as an `AircraftFlowfield` (aero/flowfield/concepts.hpp), so that
/// `slender_body_aero` runs in the aircraft's transonic field and `flowfield_grid` tabulates it
/// ("report 002 with an FP parent field").
///
/// What it keeps: a copy of the box, the body's level function, the far field and the
/// velocities on the lattice of cell centres, so the solver and its cut cells may be discarded.
/// Immutable after construction; copies share the data (a shared_ptr), so it is cheap to pass
/// by value (flowfield_grid, slender_body_aero) and safe to query from many threads.
///
/// Frames. The solver's frame S: U∞ = 1 along +x_S (the air moves along +x_S), lengths in
/// metres. Its placement in A (x forward, y starboard, z down): p_A = origin_A + R p_S, the
/// columns of R the S axes in A. The air moves along u∞_A = −V∞ (cα cβ, sβ, sα cβ), so
/// R e_x = u∞_A/V∞ (aft at α = β = 0; `freestream_A()` returns V∞ R e_x). `for_flight(α, β,
/// origin)` takes R = C_AW(α, β) diag(−1, 1, −1) (aircraft_axes.hpp): x_S = −x_W (downstream),
/// y_S = y_W (starboard), z_S = −z_W (up), a proper rotation, so the aircraft's plane y_A = 0 is
/// the solver's y_S = 0 at β = 0 (its `symmetry_y` mirror plane) and incidence is the bodies
/// rotated by α in the box (the box stays aligned with the flow: Göthert's stretch is along x_S).
/// perturbation_velocity(p_A) = V∞ R (v_S − e_x)(R^T (p_A − origin_A)) [m/s].
///
/// Inside the box: trilinear interpolation of velocities on the lattice of cell centres (a
/// continuous, piecewise-trilinear field, first order in the gradient at worst), extended by
/// one ghost layer beyond each box face. Node velocities:
///  - a fluid cell (uncut or cut, its own unknown): central differences of Φ across its two
///    neighbours per axis, one-sided where one of them has no value or the face to it is
///    closed (aperture 0: never across a wall, e.g. to a thin body's other side); second order
///    in uncut cells away from the wall, first order next to it (a cut cell's Φ is the value at
///    its centre, continued through the wall, as the solver's face gradients treat it);
///  - a ghost node beyond a box face: Φ there and its velocity from the far field (the dipole,
///    far_field.hpp: the box's Dirichlet data), so the last cells' central differences use it;
///    beyond a symmetry face, the mirror image of the node inside;
///  - a solid cell, or a merged sliver (no value of its own): the mean of its face neighbours'
///    node velocities, layer by layer into the body (Jacobi passes: the nearest fluid values).
/// So the field is continuous across the wall, and a point inside the body whose stencil
/// touches such extended nodes gets the extended value if its level (implicit_body: below the
/// distance in magnitude) is above −`interior_depth` cells, and an invalid_input error naming
/// the point if it is deeper (a store station inside the aircraft is a set-up error, not a
/// flow). Set `interior_depth` to infinity to accept every point (a grid whose box cuts a body).
/// Outside the box: the far field's PG dipole velocity, ∇φ with φ = m·r'/|r'|³ in the stretched
/// r' = ((x − x_c)/β, y − y_c, z − z_c): ∂/∂x = (1/β) ∂/∂ξ (β the flow's, not the grid's).
/// With symmetry planes a point on the far side is mirrored into the box and the velocity
/// mirrored back.
///
/// Errors, measured on the sphere at M 0 against the exact dipole (|u'|/U, max; tests/
/// aero_full_potential/flowfield_test.cpp): at R/8, 0.026 within 0.1 R of the wall, 0.0049 at
/// 1.5 R (the interpolation's h²/8 |u''| dominates), 0.0016 at 1.9 R, 1.5e-4 outside the box, a
/// jump of 5.4e-4 across the box face; each about 3-8× smaller than at R/4 (second order, the
/// wall's first order near it). Cost: about 55 ns a point on one core (a trilinear lookup;
/// benchmarks/aero_full_potential_flowfield_bench.cpp), against 10 µs for the panel flowfield
/// of the same sphere (1,152 panels).
///
/// For the case-file wiring (not built here): a `"flowfield": {"type": "full_potential"}` key
/// with the box (extent, spacing, stretch Mach), the bodies of the aircraft placed in S
/// (p_S = R^T (p_A − origin_A), R from `for_flight`), the solver's Mach/bias settings and the
/// continuation; it solves once per flight condition and passes the solver, its diagnostics
/// and the placement here. A lifting aircraft (wing + pylon: the fplift helper's wake jump and
/// horseshoe far field) needs the far-field velocity of that far field here (only the dipole's
/// is coded: `far_field_perturbation`), and the wake's potential jump kept out of the central
/// differences across the wake sheet.

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "storesep/aero/flowfield/aircraft_axes.hpp"
#include "storesep/aero/flowfield/concepts.hpp"
#include "storesep/aero/full_potential/box_grid.hpp"
#include "storesep/aero/full_potential/far_field.hpp"
#include "storesep/aero/full_potential/field_solver.hpp"
#include "storesep/aero/full_potential/implicit_body.hpp"
#include "storesep/core/config.hpp"
#include "storesep/core/error.hpp"

namespace storesep::aero::full_potential {

/// Where the solver's frame S sits in A: p_A = origin_A + axes_A p_S.
struct solver_placement {
  Eigen::Vector3d origin_A = Eigen::Vector3d::Zero();  ///< S's origin in A [m]
  /// Columns: S's x, y, z axes in A (default: α = β = 0, `for_flight`).
  Eigen::Matrix3d axes_A = Eigen::Vector3d(-1.0, 1.0, -1.0).asDiagonal();

  /// R = C_AW(α, β) diag(−1, 1, −1): x_S along u∞_A (see the file comment).
  static solver_placement for_flight(double alpha, double sideslip, const Eigen::Vector3d& origin_A) {
    require(std::isfinite(alpha) && std::isfinite(sideslip), "flight.angle_of_attack", alpha,
            "finite incidence and sideslip [rad]");
    solver_placement p;
    p.origin_A = origin_A;
    p.axes_A = aircraft_from_flight_path(alpha, sideslip) * Eigen::Vector3d(-1.0, 1.0, -1.0).asDiagonal();
    return p;
  }

  void validate(const std::string& path) const {
    require(origin_A.allFinite(), path + ".origin_A", origin_A.transpose(), "finite coordinates [m]");
    const double orthogonality = (axes_A.transpose() * axes_A - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    require(axes_A.allFinite() && orthogonality < 1e-9 && axes_A.determinant() > 0.0, path + ".axes_A", axes_A,
            "a rotation (orthonormal columns, determinant +1)");
  }
};

struct full_potential_flowfield_options {
  /// Points inside the body deeper than this many cells (by the body's level) are an error.
  double interior_depth = 1.0;
  int threads = 1;  ///< for the batched evaluation (0: all cores; results identical for any count)

  void validate(const std::string& path) const {
    require(interior_depth >= 0.0, path + ".interior_depth", interior_depth, ">= 0 cells (infinity: no check)");
    require(threads >= 0, path + ".threads", threads, ">= 0 (0: all cores)");
  }
};

/// The PG dipole's perturbation velocity ∇φ at a physical point of S (freestream units).
inline Eigen::Vector3d far_field_perturbation(const dipole_far_field& f, const Eigen::Vector3d& p_S) {
  const Eigen::Vector3d r = f.stretched_offset(p_S);
  const double r2 = r.squaredNorm(), r3 = r2 * std::sqrt(r2);
  Eigen::Vector3d g = f.moment / r3 - (3.0 * f.moment.dot(r) / (r2 * r3)) * r;  // ∇' in (ξ, y, z)
  g.x() /= f.beta;                                                             // ∂/∂x = (1/β) ∂/∂ξ
  return g;
}

class full_potential_flowfield {
 public:
  /// From a solved field: `solved` is what `solver.solve()` returned last (it must have
  /// converged); V∞ [m/s] > 0. The solver may be discarded afterwards.
  /// @throws invalid_input naming "flowfield.solver", "flight.airspeed", "flowfield.placement…".
  STORESEP_DECL full_potential_flowfield(const field_solver& solver, const field_diagnostics& solved,
                                         const solver_placement& placement, double airspeed,
                                         const full_potential_flowfield_options& options = {});

  /// Disturbance velocity at p_A [m], A axes [m/s].
  STORESEP_DECL Eigen::Vector3d perturbation_velocity(const Eigen::Vector3d& p_A) const;
  /// The same for the columns of `points_A` (3×N); `out_A` resized to 3×N.
  STORESEP_DECL void perturbation_velocities(const Eigen::Matrix3Xd& points_A, Eigen::Matrix3Xd& out_A) const;
  double freestream_speed() const { return d_->airspeed; }
  /// u∞_A = V∞ R e_x [m/s].
  Eigen::Vector3d freestream_A() const { return d_->airspeed * d_->placement.axes_A.col(0); }
  double mach() const { return d_->mach; }
  const solver_placement& placement() const { return d_->placement; }
  const box_grid& grid() const { return d_->grid; }
  const dipole_far_field& far_field() const { return d_->far; }
  /// The solve's diagnostics (local Mach figures for the validity warnings).
  const field_diagnostics& diagnostics() const { return d_->diagnostics; }
  /// The perturbation velocity in S (freestream units) at a point of S: the field without the
  /// placement (what the tests compare with the solver).
  STORESEP_DECL Eigen::Vector3d solver_frame_perturbation(const Eigen::Vector3d& p_S) const;
  /// Whether a point of S is inside the box (after mirroring across the symmetry planes).
  STORESEP_DECL bool in_box(const Eigen::Vector3d& p_S) const;

 private:
  struct data {
    box_grid grid;
    implicit_body body;
    dipole_far_field far;
    field_diagnostics diagnostics;
    solver_placement placement;
    full_potential_flowfield_options options;
    double airspeed = 0.0, mach = 0.0;
    std::array<int, 3> nodes{};                ///< lattice nodes per axis (cells + 2 ghosts)
    std::vector<Eigen::Vector3d> velocity;     ///< perturbation (freestream units) per node
    std::vector<unsigned char> extended;       ///< 1: a value extended from the fluid
  };
  std::shared_ptr<const data> d_;
};

static_assert(AircraftFlowfield<full_potential_flowfield>);

/// Validity warnings (found by argument-dependent lookup from slender_body_aero): the field
/// used at another Mach number than it was solved for, and a local Mach number above 1.3 (the
/// isentropic shock is then too strong: brief P4).
STORESEP_DECL std::vector<std::string> flowfield_validity_warnings(const full_potential_flowfield& f, double mach);

}  // namespace storesep::aero::full_potential

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/aero/full_potential/impl/full_potential_flowfield.ipp"
#endif
