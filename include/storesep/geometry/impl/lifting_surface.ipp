#pragma once
/// @file
/// Definitions of `lifting_surface.hpp` (the compiled-once form: src/geometry.cpp; see core/config.hpp).

#include "storesep/geometry/lifting_surface.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace storesep::geometry {

STORESEP_DECL std::vector<double> spaced_nodes(int n, panel_spacing s) {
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

STORESEP_DECL lifting_surface lifting_surface::trapezoidal_wing(std::string name, const Eigen::Vector3d& root_le_A,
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

STORESEP_DECL lifting_surface lifting_surface::pylon(std::string name, const Eigen::Vector3d& root_le_A, double chord,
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

STORESEP_DECL Eigen::Vector3d lifting_surface::strip_direction(std::size_t j) const {
  Eigen::Vector3d d = sections[j + 1].leading_edge_A - sections[j].leading_edge_A;
  d.x() = 0.0;
  return d.normalized();
}

STORESEP_DECL double lifting_surface::strip_span(std::size_t j) const {
  Eigen::Vector3d d = sections[j + 1].leading_edge_A - sections[j].leading_edge_A;
  d.x() = 0.0;
  return d.norm();
}

STORESEP_DECL Eigen::Vector3d lifting_surface::span_direction(std::size_t j) const {
  const std::size_t n = sections.size();
  if (j == 0) return strip_direction(0);
  if (j == n - 1) return strip_direction(n - 2);
  return (strip_direction(j - 1) + strip_direction(j)).normalized();
}

STORESEP_DECL Eigen::Vector3d lifting_surface::chord_vector(std::size_t j) const {
  const Eigen::AngleAxisd turn(sections[j].incidence, span_direction(j));
  return sections[j].chord * (turn * Eigen::Vector3d(-1.0, 0.0, 0.0));
}

STORESEP_DECL double lifting_surface::span_length() const {
  double s = 0;
  for (std::size_t j = 0; j + 1 < sections.size(); ++j) s += strip_span(j);
  return s;
}

STORESEP_DECL std::vector<double> lifting_surface::section_stations() const {
  std::vector<double> eta(sections.size(), 0.0);
  const double total = span_length();
  for (std::size_t j = 1; j < sections.size(); ++j) eta[j] = eta[j - 1] + strip_span(j - 1) / total;
  eta.back() = 1.0;
  return eta;
}

STORESEP_DECL double lifting_surface::planform_area() const {
  double a = 0;
  for (std::size_t j = 0; j + 1 < sections.size(); ++j)
    a += 0.5 * (sections[j].chord + sections[j + 1].chord) * strip_span(j);
  return a;
}

STORESEP_DECL void lifting_surface::locate(double eta, std::size_t& strip, double& t) const {
  const std::vector<double> st = section_stations();
  strip = 0;
  while (strip + 2 < st.size() && eta > st[strip + 1]) ++strip;
  t = std::clamp((eta - st[strip]) / (st[strip + 1] - st[strip]), 0.0, 1.0);
}

STORESEP_DECL Eigen::Vector3d lifting_surface::surface_point(double eta, double chord_fraction) const {
  std::size_t j;
  double t;
  locate(eta, j, t);
  const Eigen::Vector3d le =
      (1 - t) * sections[j].leading_edge_A + t * sections[j + 1].leading_edge_A;
  const Eigen::Vector3d c = (1 - t) * chord_vector(j) + t * chord_vector(j + 1);
  return le + chord_fraction * c;
}

STORESEP_DECL double lifting_surface::half_thickness(double eta, double chord_fraction) const {
  std::size_t j;
  double t;
  locate(eta, j, t);
  const auto& a = sections[j];
  const auto& b = sections[j + 1];
  return (1 - t) * a.chord * a.airfoil.thickness.half_thickness(chord_fraction, a.airfoil.thickness_ratio) +
         t * b.chord * b.airfoil.thickness.half_thickness(chord_fraction, b.airfoil.thickness_ratio);
}

STORESEP_DECL double lifting_surface::camber_slope(double eta, double chord_fraction) const {
  std::size_t j;
  double t;
  locate(eta, j, t);
  return (1 - t) * sections[j].airfoil.camber.slope(chord_fraction) +
         t * sections[j + 1].airfoil.camber.slope(chord_fraction);
}

STORESEP_DECL double lifting_surface::strip_sweep(std::size_t j, double chord_fraction) const {
  const Eigen::Vector3d a = sections[j].leading_edge_A + chord_fraction * chord_vector(j);
  const Eigen::Vector3d b = sections[j + 1].leading_edge_A + chord_fraction * chord_vector(j + 1);
  return std::atan2(-(b.x() - a.x()), strip_span(j));
}

STORESEP_DECL std::vector<double> lifting_surface::spanwise_nodes() const {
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

STORESEP_DECL void lifting_surface::validate(const std::string& path) const {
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

}  // namespace storesep::geometry
