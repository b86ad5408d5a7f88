#pragma once
/// @file
/// The parent aircraft's flowfield by report 002's engineering method, composed from:
///  - the vortex lattice of the wing and pylon with full mutual interference
///    (`vortex_lattice.hpp`), optionally imaged in a circular fuselage;
///  - thickness source lines on the wing and pylon (`thickness_sources.hpp`);
///  - axial sources and doublets for the fuselage, racks and neighbouring stores
///    (`body_sources.hpp`);
///  - Prandtl–Glauert compressibility in Göthert's form (`compressibility.hpp`).
///
/// `aircraft_model` holds the geometry of all singularities for one Mach number and the LU
/// factorisation of the lattice's influence matrix. Every singularity strength is linear in the
/// freestream vector u∞_A (the lattice right-hand side −u∞·n − (thickness + body velocity)·w is),
/// so the model solves once for u∞ = x̂, ŷ, ẑ and a flight condition (V∞, α, β) costs a 3-column
/// product. `aircraft_model::flowfield(V, α, β)` returns an `aircraft_flowfield`, a cheap
/// immutable value (it shares the model's geometry) that satisfies `AircraftFlowfield`
/// (`aero/flowfield/concepts.hpp`): the perturbation velocity at any point of A.
///
/// Conventions: A axes (x forward, y starboard, z down); u∞_A = −V∞ (cα cβ, sβ, sα cβ)
/// (`aero/flowfield/aircraft_axes.hpp`). Upwash is −w (z is down). The trailing legs run
/// parallel to −x_A and the Göthert stretch is along x_A (small-incidence linear theory).
/// The store itself is not part of this flowfield (report 002: the store is then immersed in it).

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "storesep/aero/aircraft/aircraft_configuration.hpp"
#include "storesep/aero/aircraft/body_sources.hpp"
#include "storesep/aero/aircraft/compressibility.hpp"
#include "storesep/aero/aircraft/detail/singularity_kernels.hpp"
#include "storesep/aero/aircraft/lattice_mesh.hpp"
#include "storesep/aero/aircraft/thickness_sources.hpp"
#include "storesep/aero/aircraft/vortex_lattice.hpp"
#include "storesep/aero/flowfield/aircraft_axes.hpp"
#include "storesep/aero/flowfield/concepts.hpp"
#include "storesep/core/config.hpp"

namespace storesep::aero::aircraft {

namespace detail {

/// Everything that depends on the geometry and the Mach number only (shared, immutable).
struct aircraft_singularities {
  aircraft_configuration configuration;
  model_options options;
  double mach = 0.0;
  gothert_frame frame;
  std::vector<lattice_panel> panels;
  horseshoe_system horseshoes;
  thickness_source_system thickness;
  std::vector<body_segment> segments;
  line_source_elements body_sources;       ///< stretched
  Eigen::MatrixXd body_unit_strength;      ///< m' per unit u∞ component (segments × 3)
  line_doublet_elements body_doublets;     ///< stretched geometry; μ set per flowfield
  std::vector<Eigen::Matrix3d> doublet_map;  ///< μ_k = M_k u∞
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;   ///< of the lattice influence matrix
  Eigen::MatrixXd circulation_unit;          ///< Γ per unit u∞ component (panels × 3)
};

STORESEP_DECL Eigen::ArrayXd padded(const Eigen::VectorXd& v, Eigen::Index padded_size);

}  // namespace detail

/// Span-load station of a lifting surface (one spanwise column of panels).
struct span_station {
  double eta = 0.0;                                   ///< span station (0 root, 1 tip)
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    ///< leading-edge midpoint of the column [m]
  double chord = 0.0;                                 ///< local chord [m]
  double width = 0.0;                                 ///< column width [m]
  double circulation = 0.0;                           ///< Γ summed over the chord [m²/s]
  double chord_times_cl = 0.0;                        ///< c·c_l = 2Γ/V∞ [m]
  double cl = 0.0;                                    ///< section lift coefficient 2Γ/(V∞ c)
};

class aircraft_flowfield {
 public:
  /// Disturbance velocity (u, v, w) at p_A [m], A axes [m/s] (total = u∞_A + this).
  Eigen::Vector3d perturbation_velocity(const Eigen::Vector3d& p_A) const;
  /// The same for the columns of `points_A` (3×N); `out_A` is resized to 3×N.
  void perturbation_velocities(const Eigen::Matrix3Xd& points_A, Eigen::Matrix3Xd& out_A) const;
  double freestream_speed() const { return V_; }

  /// u∞_A = −V∞ (cα cβ, sβ, sα cβ) [m/s].
  const Eigen::Vector3d& freestream_A() const { return u_inf_; }
  double alpha() const { return alpha_; }
  double sideslip() const { return beta_; }
  double mach() const { return sys_->mach; }

  const std::vector<lattice_panel>& panels() const { return sys_->panels; }
  const aircraft_configuration& configuration() const { return sys_->configuration; }
  /// Γ_j of every panel [m²/s].
  const Eigen::VectorXd& circulation() const { return gamma_; }

  /// Kutta–Joukowski force of the bound vortices (own and image), ρΣ g_k (u∞ × l_k), divided
  /// by q∞ S_ref: the linear-theory force coefficients in A axes. The image bound vortices carry
  /// the wing-induced lift on the fuselage.
  Eigen::Vector3d force_coefficients_A() const;
  /// Moment coefficients about `about_A` [m] in A axes (roll about +x, pitch about +y, yaw
  /// about +z), Σ g_k (r_k − about) × (u∞ × l_k) / (q∞ S_ref L_ref), r_k the bound midpoints.
  Eigen::Vector3d moment_coefficients_A(const Eigen::Vector3d& about_A, double reference_length) const;
  /// Lift coefficient C_L: the force along the lift direction (sα, 0, −cα)_A.
  double lift_coefficient() const;

  /// Span loading of surface `surface` (its own side, or the mirrored side).
  std::vector<span_station> span_loading(int surface, bool mirrored_side = false) const;

  /// Induced drag coefficient from the Trefftz plane: the kinetic energy per unit length of the
  /// wake's cross-flow (Katz & Plotkin, "Low-Speed Aerodynamics", 2nd ed., §8.3; Munk's
  /// theorems), for the trailing legs of all horseshoes (own, mirrored and image) spread into a
  /// continuous sheet:
  ///  - the legs meeting at one point of the y–z plane (a spanwise node: neighbouring strips,
  ///    all rows, other surfaces and the other side joined there) are one node vortex g_n;
  ///  - g_n is spread uniformly over the half-strips attached to the node (node → strip
  ///    midpoint): on a sheet of strips this is Γ piecewise linear in arc length between strip
  ///    midpoints and falling linearly to 0 over the last half-strip at a free edge;
  ///  - D/ρ = −(1/4π) Σ_s Σ_t γ_s γ_t ∫_s∫_t ln|p − q|, γ_s the uniform vorticity of
  ///    half-strip s (exact inner integral, 4 × 8-point Gauss–Legendre outer; exact self terms).
  /// Since Σ g_n = 0 (every horseshoe sheds +Γ and −Γ), this is the energy of a zero-net
  /// vorticity distribution, positive for any circulations (−ln is positive definite on such
  /// measures), and, on planar wings, bounded below by Munk's elliptic minimum. (The former
  /// midpoint collocation of 2-D point-vortex normalwash gave e = 1.02–1.07 on non-uniform
  /// strips, forbidden by Munk's theorem.)
  double induced_drag_coefficient() const;

  /// max_i |(u∞ + q(P_i))·n_i| / V∞ over the control points, by direct evaluation of the field
  /// (an independent check of the assembled and solved system).
  double tangency_residual() const;

 private:
  /// ∫₀^L ln|p − (a + τ ê)| dτ for the segment a→b of length L (exact).
  static double log_segment_integral(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p);
  /// ∫_s∫_t ln|p − q| over two segments: the inner integral exact, the outer one by 8-point
  /// Gauss–Legendre on 4 sub-intervals (the integrand is continuous; its derivative has a log
  /// singularity only where the segments touch).
  static double log_double_integral(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                                    const Eigen::Vector2d& d);

  friend class aircraft_model;
  aircraft_flowfield(std::shared_ptr<const detail::aircraft_singularities> sys, double V, double alpha,
                     double beta);

  std::shared_ptr<const detail::aircraft_singularities> sys_;
  double V_, alpha_, beta_;
  Eigen::Vector3d u_inf_;
  Eigen::VectorXd gamma_;
  Eigen::ArrayXd g_horseshoe_, m_thickness_, m_body_;
  detail::line_doublet_elements doublets_;
};

static_assert(AircraftFlowfield<aircraft_flowfield>);

/// Report 002's aircraft model for one Mach number: builds the singularities, assembles and
/// LU-factorises the lattice influence matrix once, and returns flowfields per flight condition.
class aircraft_model {
 public:
  /// @param configuration the aircraft (validated here; `invalid_input` names the field)
  /// @param mach freestream Mach number, 0 <= M < 1 (see `critical_mach.hpp` for validity)
  /// @throws invalid_input for bad geometry, options or Mach number, before any work.
  aircraft_model(aircraft_configuration configuration, double mach, model_options options = {});

  /// The flowfield at airspeed V∞ [m/s], incidence α and sideslip β [rad] (the Mach number is
  /// the model's). @throws invalid_input for a non-positive speed or non-finite angles.
  aircraft_flowfield flowfield(double airspeed, double alpha, double sideslip = 0.0) const;

  double mach() const { return sys_->mach; }
  double prandtl_glauert_beta() const { return sys_->frame.beta; }
  Eigen::Index unknowns() const { return sys_->horseshoes.unknowns; }
  const std::vector<lattice_panel>& panels() const { return sys_->panels; }
  const aircraft_configuration& configuration() const { return sys_->configuration; }
  /// The kept LU factorisation of the lattice influence matrix (any further right-hand side).
  const Eigen::PartialPivLU<Eigen::MatrixXd>& factorisation() const { return sys_->lu; }

 private:
  std::shared_ptr<const detail::aircraft_singularities> sys_;
};

}  // namespace storesep::aero::aircraft

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/aero/aircraft/impl/aircraft_flowfield.ipp"
#endif

// The flowfield's validity warnings (`flowfield_validity_warnings`, found by argument-dependent
// lookup from slender_body_aero) wherever an aircraft_flowfield is: every translation unit
// sees the same overloads.
#include "storesep/aero/aircraft/critical_mach.hpp"
