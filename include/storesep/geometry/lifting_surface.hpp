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

#include "storesep/core/error.hpp"
#include "storesep/geometry/airfoil_section.hpp"

namespace storesep::geometry {

enum class surface_kind { wing, pylon };

/// Node spacing along the chord or the span (η ∈ [0, 1], k = 0..N):
/// uniform η = k/N; cosine η = (1 − cos(πk/N))/2 (clustered at both ends); half-cosine
/// η = sin(πk/(2N)) (clustered at η = 1: the tip of a wing whose root is a symmetry plane).
enum class panel_spacing { uniform, cosine, half_cosine_tip };

inline std::vector<double> spaced_nodes(int n, panel_spacing s) {
  std::vector<double> eta(static_cast<std::size_t>(n) + 1);
  for (int k = 0; k <= n; ++k) {
    const double f = static_cast<double>(k) / n;
    switch (s) {
      case panel_spacing::uniform: eta[static_cast<std::size_t>(k)] = f; break;
      case panel_spacing::cosine:
        eta[static_cast<std::size_t>(k)] = 0.5 * (1.0 - std::cos(std::numbers::pi * f));
        break;
      case panel_spacing::half_cosine_tip:
        eta[static_cast<std::size_t>(k)] = std::sin(0.5 * std::numbers::pi * f);
        break;
    }
  }
  eta.front() = 0.0;
  eta.back() = 1.0;
  return eta;
}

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
                                          const airfoil_section& airfoil, bool mirrored) {
    lifting_surface w;
    w.name = std::move(name);
    w.kind = surface_kind::wing;
    w.mirrored = mirrored;
    const Eigen::Vector3d tip_le =
        root_le_A + Eigen::Vector3d(-semispan * std::tan(leading_edge_sweep),
                                    semispan, -semispan * std::tan(dihedral));
    w.sections = {{root_le_A, root_chord, 0.0, airfoil}, {tip_le, tip_chord, 0.0, airfoil}};
    return w;
  }

  /// A vertical pylon hanging down from `root_le_A` (its top leading edge, on the wing's chord
  /// plane) to depth `depth` (+z), constant chord, no toe angle.
  static lifting_surface pylon(std::string name, const Eigen::Vector3d& root_le_A, double chord,
                               double depth, const airfoil_section& airfoil, bool mirrored) {
    lifting_surface p;
    p.name = std::move(name);
    p.kind = surface_kind::pylon;
    p.mirrored = mirrored;
    p.sections = {{root_le_A, chord, 0.0, airfoil},
                  {root_le_A + Eigen::Vector3d(0, 0, depth), chord, 0.0, airfoil}};
    p.chordwise_panels = 6;
    p.spanwise_panels = 4;
    return p;
  }

  // ---------------------------------------------------------------------------------------
  // Derived geometry (valid after `validate`)
  // ---------------------------------------------------------------------------------------

  std::size_t section_count() const { return sections.size(); }

  /// Direction from section j to j+1 projected on the y–z plane (unit); j < count − 1.
  Eigen::Vector3d strip_direction(std::size_t j) const {
    Eigen::Vector3d d = sections[j + 1].leading_edge_A - sections[j].leading_edge_A;
    d.x() = 0.0;
    return d.normalized();
  }
  /// Span length of strip j (between sections j and j+1) in the y–z plane [m].
  double strip_span(std::size_t j) const {
    Eigen::Vector3d d = sections[j + 1].leading_edge_A - sections[j].leading_edge_A;
    d.x() = 0.0;
    return d.norm();
  }
  /// The span direction ŝ at section j (mean of the adjacent strips' directions).
  Eigen::Vector3d span_direction(std::size_t j) const {
    const std::size_t n = sections.size();
    if (j == 0) return strip_direction(0);
    if (j == n - 1) return strip_direction(n - 2);
    return (strip_direction(j - 1) + strip_direction(j)).normalized();
  }
  /// Chord vector of section j, leading edge → trailing edge [m]: c R(ŝ, i) (−x̂).
  Eigen::Vector3d chord_vector(std::size_t j) const {
    const Eigen::AngleAxisd turn(sections[j].incidence, span_direction(j));
    return sections[j].chord * (turn * Eigen::Vector3d(-1.0, 0.0, 0.0));
  }
  /// Length of one side along the span (sum of strip spans) [m].
  double span_length() const {
    double s = 0;
    for (std::size_t j = 0; j + 1 < sections.size(); ++j) s += strip_span(j);
    return s;
  }
  /// Normalised span station η_j of each section (0 at the root, 1 at the tip).
  std::vector<double> section_stations() const {
    std::vector<double> eta(sections.size(), 0.0);
    const double total = span_length();
    for (std::size_t j = 1; j < sections.size(); ++j) eta[j] = eta[j - 1] + strip_span(j - 1) / total;
    eta.back() = 1.0;
    return eta;
  }
  /// Area of one side, chords times span in the surface's own plane [m²].
  double planform_area() const {
    double a = 0;
    for (std::size_t j = 0; j + 1 < sections.size(); ++j)
      a += 0.5 * (sections[j].chord + sections[j + 1].chord) * strip_span(j);
    return a;
  }
  /// Area including the mirrored side [m²].
  double total_area() const { return (mirrored ? 2.0 : 1.0) * planform_area(); }

  /// The strip containing station η and the local fraction t ∈ [0, 1] inside it.
  void locate(double eta, std::size_t& strip, double& t) const {
    const std::vector<double> st = section_stations();
    strip = 0;
    while (strip + 2 < st.size() && eta > st[strip + 1]) ++strip;
    t = std::clamp((eta - st[strip]) / (st[strip + 1] - st[strip]), 0.0, 1.0);
  }
  /// Point on the (ruled) chord surface at span station η and chord fraction f [m], A axes.
  Eigen::Vector3d surface_point(double eta, double chord_fraction) const {
    std::size_t j;
    double t;
    locate(eta, j, t);
    const Eigen::Vector3d le =
        (1 - t) * sections[j].leading_edge_A + t * sections[j + 1].leading_edge_A;
    const Eigen::Vector3d c = (1 - t) * chord_vector(j) + t * chord_vector(j + 1);
    return le + chord_fraction * c;
  }
  /// Dimensional half-thickness z_t [m] at (η, f), lofted linearly between sections.
  double half_thickness(double eta, double chord_fraction) const {
    std::size_t j;
    double t;
    locate(eta, j, t);
    const auto& a = sections[j];
    const auto& b = sections[j + 1];
    return (1 - t) * a.chord * a.airfoil.thickness.half_thickness(chord_fraction, a.airfoil.thickness_ratio) +
           t * b.chord * b.airfoil.thickness.half_thickness(chord_fraction, b.airfoil.thickness_ratio);
  }
  /// Mean-line slope dz_c/dx at (η, f), interpolated linearly between sections.
  double camber_slope(double eta, double chord_fraction) const {
    std::size_t j;
    double t;
    locate(eta, j, t);
    return (1 - t) * sections[j].airfoil.camber.slope(chord_fraction) +
           t * sections[j + 1].airfoil.camber.slope(chord_fraction);
  }
  /// Sweep of the chord-fraction-f line of strip j [rad] in the surface's own plane (x against
  /// the strip's y–z span; equals the planform sweep without dihedral), positive swept back (x
  /// decreasing towards the tip).
  double strip_sweep(std::size_t j, double chord_fraction) const {
    const Eigen::Vector3d a = sections[j].leading_edge_A + chord_fraction * chord_vector(j);
    const Eigen::Vector3d b = sections[j + 1].leading_edge_A + chord_fraction * chord_vector(j + 1);
    return std::atan2(-(b.x() - a.x()), strip_span(j));
  }

  /// Spanwise panel edges η_k (one side), section breaks included exactly.
  std::vector<double> spanwise_nodes() const {
    std::vector<double> eta = spaced_nodes(spanwise_panels, spanwise_spacing);
    const std::vector<double> st = section_stations();
    std::vector<double> placed;  // breaks already on a node: those nodes stay
    for (std::size_t j = 1; j + 1 < st.size(); ++j) {
      std::size_t best = 0;
      for (std::size_t m = 1; m + 1 < eta.size(); ++m) {
        if (std::find(placed.begin(), placed.end(), eta[m]) != placed.end()) continue;
        if (best == 0 || std::abs(eta[m] - st[j]) < std::abs(eta[best] - st[j])) best = m;
      }
      bool moved = false;
      if (best != 0) {
        const double gap = std::min(eta[best] - eta[best - 1], eta[best + 1] - eta[best]);
        if (std::abs(eta[best] - st[j]) < 0.5 * gap) {
          eta[best] = st[j];
          moved = true;
        }
      }
      if (!moved) eta.push_back(st[j]);
      placed.push_back(st[j]);
      std::sort(eta.begin(), eta.end());
    }
    eta.erase(std::unique(eta.begin(), eta.end()), eta.end());
    return eta;
  }
  /// Chordwise panel edges f_r ∈ [0, 1].
  std::vector<double> chordwise_nodes() const { return spaced_nodes(chordwise_panels, chordwise_spacing); }

  /// Throws `invalid_input` naming the first offending field under `path` (e.g.
  /// "surfaces[1].sections[2].chord"). Checks finiteness, positive chords, incidences below
  /// 30°, thin airfoils, distinct span stations (no zero-span panel), sections that do not fold
  /// back or cross (the span direction may turn by less than 90° from strip to strip, and every
  /// section lies further along the root strip's span direction than the one before), mirrored
  /// surfaces entirely on one side of y = 0, and sane panel counts.
  void validate(const std::string& path) const {
    require(!name.empty(), path + ".name", "\"\"", "a non-empty surface name");
    require(sections.size() >= 2, path + ".sections", sections.size(), "at least 2 sections");
    double max_chord = 0.0;
    for (std::size_t j = 0; j < sections.size(); ++j) {
      const std::string f = path + ".sections[" + std::to_string(j) + "]";
      const surface_section& s = sections[j];
      require(s.leading_edge_A.allFinite(), f + ".leading_edge_A", "non-finite",
              "finite coordinates [m]");
      require(std::isfinite(s.chord) && s.chord > 0.0, f + ".chord", s.chord, "a chord > 0 m");
      require(std::isfinite(s.incidence) && std::abs(s.incidence) <= std::numbers::pi / 6.0,
              f + ".incidence", s.incidence, "an incidence with |i| <= 30 deg (0.5236 rad)");
      s.airfoil.validate(f + ".airfoil");
      max_chord = std::max(max_chord, s.chord);
    }
    for (std::size_t j = 1; j < sections.size(); ++j) {
      const std::string f = path + ".sections[" + std::to_string(j) + "].leading_edge_A";
      require(strip_span(j - 1) > 1e-6 * max_chord, f, strip_span(j - 1),
              "a span station distinct from the previous section's (a zero-span panel otherwise)",
              "sections must advance along the span; the chord direction is x");
      if (j >= 2) {
        require(strip_direction(j - 2).dot(strip_direction(j - 1)) > 0.0, f,
                "a span direction reversing by >= 90 deg",
                "sections that do not fold back or cross each other");
        // A surface that curls round by more than 90° in all (each strip turning less) can
        // come back across itself: the leading edges' projection on the root strip's span
        // direction must increase monotonically, which keeps the y–z trace of the leading
        // edge (and with it the ruled surface, whose chords run along x) free of crossings.
        const Eigen::Vector3d d0 = strip_direction(0);
        const auto along = [&](std::size_t i) {
          Eigen::Vector3d r = sections[i].leading_edge_A - sections[0].leading_edge_A;
          r.x() = 0.0;
          return r.dot(d0);
        };
        require(along(j) > along(j - 1) + 1e-6 * max_chord, f,
                "a section that does not advance along the root strip's span direction",
                "sections that do not curl back across each other (a self-intersecting surface)");
      }
    }
    if (mirrored) {
      double ymin = 1e300, ymax = -1e300;
      for (const auto& s : sections) {
        ymin = std::min(ymin, s.leading_edge_A.y());
        ymax = std::max(ymax, s.leading_edge_A.y());
      }
      const double tol = 1e-9 * std::max(1.0, max_chord);
      require(ymin >= -tol, path + ".mirrored", ymin,
              "all sections at y >= 0 for a mirrored surface (the image is added at −y)");
      require(ymax > tol, path + ".mirrored", ymax,
              "a mirrored surface that does not lie in the symmetry plane y = 0");
    }
    require(chordwise_panels >= 1 && chordwise_panels <= 100, path + ".chordwise_panels",
            chordwise_panels, "between 1 and 100 chordwise panels");
    require(spanwise_panels >= 1 && spanwise_panels <= 1000, path + ".spanwise_panels",
            spanwise_panels, "between 1 and 1000 spanwise panels");
  }
};

}  // namespace storesep::geometry
