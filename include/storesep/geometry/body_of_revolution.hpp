#pragma once
/// @file
/// A body of revolution described by its radius profile r(x), x the axial station measured aft
/// from the nose tip [m]. Built from segments laid end to end: tangent-ogive or conical noses,
/// cylinders, conical boattails or flares, and a truncated (blunt) base when the last radius is
/// not zero. Used for stores, fuselages and racks (report 002: "bodies of revolution").
///
/// Tangent ogive of length l and base radius R (ogive radius ρ = (R² + l²) / (2R)):
///   r(x) = sqrt(ρ² − (l − x)²) − (ρ − R),  0 ≤ x ≤ l   (tangent to the following cylinder).
/// Tangent-ogive boattail of length l from radius R₀ down to R₁ (Δ = R₀ − R₁ > 0, ogive radius
/// ρ = (l² + Δ²) / (2Δ)), tangent to the preceding cylinder at its start (u = x − x_start):
///   r(u) = R₀ − (ρ − sqrt(ρ² − u²)),  0 ≤ u ≤ l   (report 003 §3.2.1: the generic store is a
///   "tangent-ogive/cylinder/tangent-ogive" body, its afterbody truncated).

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "storesep/core/config.hpp"
#include "storesep/core/error.hpp"

namespace storesep::geometry {

/// `tangent_ogive_boattail` was added after the first four; switches over this enum need it.
enum class segment_shape { tangent_ogive, cone, cylinder, frustum, tangent_ogive_boattail };

/// One segment: its length and the radii at its two ends.
struct profile_segment {
  segment_shape shape = segment_shape::cylinder;
  double length = 0;        ///< [m]
  double radius_start = 0;  ///< [m]
  double radius_end = 0;    ///< [m]
};

class body_of_revolution {
 public:
  body_of_revolution() = default;

  /// Adds a tangent-ogive nose of `length` ending at `base_radius` (must be the first segment).
  body_of_revolution& tangent_ogive_nose(double length, double base_radius);
  /// Adds a conical nose of `length` ending at `base_radius` (must be the first segment).
  body_of_revolution& conical_nose(double length, double base_radius);
  /// Adds a cylinder of `length` at the current radius.
  body_of_revolution& cylinder(double length);
  /// Adds a conical boattail (or flare) of `length` from the current radius to `radius_end`;
  /// a non-zero final radius leaves a truncated base.
  body_of_revolution& frustum(double length, double radius_end);
  /// Adds a tangent-ogive boattail of `length` from the current radius down to `radius_end`
  /// (< current radius; > 0 leaves a truncated base), tangent to the axis direction at its start.
  body_of_revolution& tangent_ogive_boattail(double length, double radius_end);

  double length() const { return stations_.empty() ? 0.0 : stations_.back(); }
  double max_radius() const;
  double base_radius() const { return end_radius(); }
  double base_area() const { return std::numbers::pi * base_radius() * base_radius(); }
  double max_area() const { return std::numbers::pi * max_radius() * max_radius(); }
  /// Fineness ratio l / d_max.
  double fineness_ratio() const { return length() / (2.0 * max_radius()); }
  const std::vector<profile_segment>& segments() const { return segments_; }
  bool empty() const { return segments_.empty(); }

  /// The aft-most station where the radius reaches its maximum [m]: the start of the boattail
  /// (or the base, for a body without one). Every segment shape is monotonic in r, so this is a
  /// segment joint.
  double max_area_station() const;

  /// Planform (side-view) area ∫ 2 r dx [m²] (Gauss–Legendre per segment, as `volume`).
  double planform_area() const;

  /// r(x) [m]; zero outside [0, length].
  double radius(double x) const;

  /// dr/dx at x (one-sided at segment joints: the segment that contains x).
  double slope(double x) const;

  /// Cross-section area S(x) = π r² [m²] and its derivative dS/dx = 2π r dr/dx [m].
  double area(double x) const { return std::numbers::pi * radius(x) * radius(x); }
  double area_slope(double x) const { return 2.0 * std::numbers::pi * radius(x) * slope(x); }

  /// Volume ∫ S dx [m³] (Gauss–Legendre per segment; exact for cones and cylinders).
  double volume() const;

  /// Station where segment i starts [m].
  double segment_start(std::size_t i) const { return stations_[i]; }
  /// Station where segment i ends [m].
  double segment_end(std::size_t i) const { return stations_[i + 1]; }

  /// ∫ f(x) dx over the body, 5-point Gauss–Legendre on each segment (each segment is smooth;
  /// the joints are where slopes jump).
  template <class F>
  double integrate(F&& f) const {
    static constexpr double xg[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                     0.5384693101056831, 0.9061798459386640};
    static constexpr double wg[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                     0.4786286704993665, 0.2369268850561891};
    double v = 0;
    for (std::size_t i = 0; i < segments_.size(); ++i) {
      const double a = stations_[i], h = segments_[i].length;
      for (int k = 0; k < 5; ++k) v += 0.5 * h * wg[k] * f(a + 0.5 * h * (xg[k] + 1.0));
    }
    return v;
  }

 private:
  void require_first(const char* what) const;
  body_of_revolution& add(const profile_segment& s, const char* what);
  double end_radius() const { return segments_.empty() ? 0.0 : segments_.back().radius_end; }
  static double boattail_ogive_radius(const profile_segment& s);
  int segment_at(double x) const;

  std::vector<profile_segment> segments_;
  std::vector<double> stations_;  ///< stations_[i] = start of segment i; back() = length
};

}  // namespace storesep::geometry

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/geometry/impl/body_of_revolution.ipp"
#endif
