#pragma once
/// @file
/// Lifting surfaces (wings, pylons) described by sections placed in aircraft axes A (x forward,
/// y starboard, z down; `aero/flowfield/aircraft_axes.hpp`).
///
/// A section is a streamwise chord: its leading-edge point in A, its chord c, its incidence i
/// and its airfoil. The chord points aft (−x_A) and is then turned by i about the section's span
/// direction ŝ (the root→tip direction projected on the y–z plane), right-handed: i > 0 lifts
/// the leading edge of a starboard wing (ŝ = +y) and turns the leading edge of a downward pylon
/// (ŝ = +z) towards starboard. Between two sections the surface is ruled (linear lofting of the
/// leading edge, the chord vector and the section ordinates), so sweep, taper, dihedral and
/// twist all follow from the sections. A pylon is a lifting surface whose sections are stacked
/// vertically (span along +z). `mirrored` adds the image of the surface in the plane y = 0
/// (the port half of a symmetric configuration).
///
/// Panelling (used by the vortex lattice, `aero/aircraft/`): `chordwise_panels` × about
/// `spanwise_panels`, each direction uniformly or cosine spaced. Section breaks are always panel
/// edges: the nearest spanwise node is moved onto each break, or one is added.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "storesep/core/config.hpp"
#include "storesep/core/error.hpp"
#include "storesep/geometry/airfoil_section.hpp"

namespace storesep::geometry {

enum class surface_kind { wing, pylon };

/// Node spacing along the chord or the span (η ∈ [0, 1], k = 0..N):
/// uniform η = k/N; cosine η = (1 − cos(πk/N))/2 (clustered at both ends); half-cosine
/// η = sin(πk/(2N)) (clustered at η = 1: the tip of a wing whose root is a symmetry plane).
enum class panel_spacing { uniform, cosine, half_cosine_tip };

STORESEP_DECL std::vector<double> spaced_nodes(int n, panel_spacing s);

/// One streamwise section of a lifting surface.
struct surface_section {
  Eigen::Vector3d leading_edge_A = Eigen::Vector3d::Zero();  ///< [m], A axes
  double chord = 0.0;                                         ///< c [m]
  double incidence = 0.0;  ///< i [rad], rotation of the chord about the span direction
  airfoil_section airfoil{};
};

struct lifting_surface {
  std::string name = "wing";
  surface_kind kind = surface_kind::wing;
  std::vector<surface_section> sections;  ///< ordered root → tip (top → bottom for a pylon)
  bool mirrored = false;                  ///< add the image in y = 0
  int chordwise_panels = 8;
  int spanwise_panels = 16;  ///< target count for one side (breaks may add a few)
  panel_spacing chordwise_spacing = panel_spacing::uniform;
  panel_spacing spanwise_spacing = panel_spacing::uniform;

  // ---------------------------------------------------------------------------------------
  // Factories
  // ---------------------------------------------------------------------------------------

  /// A straight-tapered wing panel: root leading edge at `root_le_A`, planform leading-edge
  /// sweep Λ_LE (seen from above) over the projected semispan s (along +y, starboard), dihedral
  /// Γ (tip up for Γ > 0), the same airfoil and no twist.
  static lifting_surface trapezoidal_wing(std::string name, const Eigen::Vector3d& root_le_A,
                                          double root_chord, double tip_chord, double semispan,
                                          double leading_edge_sweep, double dihedral,
                                          const airfoil_section& airfoil, bool mirrored);

  /// A vertical pylon hanging down from `root_le_A` (its top leading edge, on the wing's chord
  /// plane) to depth `depth` (+z), constant chord, no toe angle.
  static lifting_surface pylon(std::string name, const Eigen::Vector3d& root_le_A, double chord,
                               double depth, const airfoil_section& airfoil, bool mirrored);

  // ---------------------------------------------------------------------------------------
  // Derived geometry (valid after `validate`)
  // ---------------------------------------------------------------------------------------

  std::size_t section_count() const { return sections.size(); }

  /// Direction from section j to j+1 projected on the y–z plane (unit); j < count − 1.
  Eigen::Vector3d strip_direction(std::size_t j) const;
  /// Span length of strip j (between sections j and j+1) in the y–z plane [m].
  double strip_span(std::size_t j) const;
  /// The span direction ŝ at section j (mean of the adjacent strips' directions).
  Eigen::Vector3d span_direction(std::size_t j) const;
  /// Chord vector of section j, leading edge → trailing edge [m]: c R(ŝ, i) (−x̂).
  Eigen::Vector3d chord_vector(std::size_t j) const;
  /// Length of one side along the span (sum of strip spans) [m].
  double span_length() const;
  /// Normalised span station η_j of each section (0 at the root, 1 at the tip).
  std::vector<double> section_stations() const;
  /// Area of one side, chords times span in the surface's own plane [m²].
  double planform_area() const;
  /// Area including the mirrored side [m²].
  double total_area() const { return (mirrored ? 2.0 : 1.0) * planform_area(); }

  /// The strip containing station η and the local fraction t ∈ [0, 1] inside it.
  void locate(double eta, std::size_t& strip, double& t) const;
  /// Point on the (ruled) chord surface at span station η and chord fraction f [m], A axes.
  Eigen::Vector3d surface_point(double eta, double chord_fraction) const;
  /// Dimensional half-thickness z_t [m] at (η, f), lofted linearly between sections.
  double half_thickness(double eta, double chord_fraction) const;
  /// Mean-line slope dz_c/dx at (η, f), interpolated linearly between sections.
  double camber_slope(double eta, double chord_fraction) const;
  /// Sweep of the chord-fraction-f line of strip j [rad] in the surface's own plane (x against
  /// the strip's y–z span; equals the planform sweep without dihedral), positive swept back (x
  /// decreasing towards the tip).
  double strip_sweep(std::size_t j, double chord_fraction) const;

  /// Spanwise panel edges η_k (one side), section breaks included exactly.
  std::vector<double> spanwise_nodes() const;
  /// Chordwise panel edges f_r ∈ [0, 1].
  std::vector<double> chordwise_nodes() const { return spaced_nodes(chordwise_panels, chordwise_spacing); }

  /// Throws `invalid_input` naming the first offending field under `path` (e.g.
  /// "surfaces[1].sections[2].chord"). Checks finiteness, positive chords, incidences below
  /// 30°, thin airfoils, distinct span stations (no zero-span panel), sections that do not fold
  /// back or cross (the span direction may turn by less than 90° from strip to strip, and every
  /// section lies further along the root strip's span direction than the one before), mirrored
  /// surfaces entirely on one side of y = 0, and sane panel counts.
  void validate(const std::string& path) const;
};

}  // namespace storesep::geometry

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/geometry/impl/lifting_surface.ipp"
#endif
