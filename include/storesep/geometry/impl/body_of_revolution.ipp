#pragma once
/// @file
/// Definitions of `body_of_revolution.hpp` (the compiled-once form: src/geometry.cpp; see core/config.hpp).

#include "storesep/geometry/body_of_revolution.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace storesep::geometry {

STORESEP_DECL body_of_revolution& body_of_revolution::tangent_ogive_nose(double length, double base_radius) {
  require_first("tangent_ogive_nose");
  return add({segment_shape::tangent_ogive, length, 0.0, base_radius}, "tangent_ogive_nose");
}

STORESEP_DECL body_of_revolution& body_of_revolution::conical_nose(double length, double base_radius) {
  require_first("conical_nose");
  return add({segment_shape::cone, length, 0.0, base_radius}, "conical_nose");
}

STORESEP_DECL body_of_revolution& body_of_revolution::cylinder(double length) {
  return add({segment_shape::cylinder, length, end_radius(), end_radius()}, "cylinder");
}

STORESEP_DECL body_of_revolution& body_of_revolution::frustum(double length, double radius_end) {
  return add({segment_shape::frustum, length, end_radius(), radius_end}, "frustum");
}

STORESEP_DECL body_of_revolution& body_of_revolution::tangent_ogive_boattail(double length, double radius_end) {
  const std::string f = "body.segments[" + std::to_string(segments_.size()) +
                        "] (tangent_ogive_boattail).radius_end";
  require(!segments_.empty(), f, radius_end, "a boattail after a nose and body");
  require(std::isfinite(radius_end) && radius_end < end_radius(), f, radius_end,
          "a final radius below the current radius " + detail::to_text(end_radius()) + " m");
  return add({segment_shape::tangent_ogive_boattail, length, end_radius(), radius_end},
             "tangent_ogive_boattail");
}

STORESEP_DECL double body_of_revolution::max_radius() const {
  double r = 0;
  for (const auto& s : segments_) r = std::max({r, s.radius_start, s.radius_end});
  return r;
}

STORESEP_DECL double body_of_revolution::max_area_station() const {
  const double rmax = max_radius();
  double x = 0;
  for (std::size_t i = 0; i < segments_.size(); ++i)
    if (segments_[i].radius_end >= rmax * (1.0 - 1e-12)) x = stations_[i + 1];
  return x;
}

STORESEP_DECL double body_of_revolution::planform_area() const {
  return integrate([this](double x) { return 2.0 * radius(x); });
}

STORESEP_DECL double body_of_revolution::radius(double x) const {
  const int i = segment_at(x);
  if (i < 0) return 0.0;
  const profile_segment& s = segments_[static_cast<std::size_t>(i)];
  const double u = x - stations_[static_cast<std::size_t>(i)];
  switch (s.shape) {
    case segment_shape::tangent_ogive: {
      const double R = s.radius_end, l = s.length;
      const double rho = (R * R + l * l) / (2.0 * R);
      return std::sqrt(std::max(0.0, rho * rho - (l - u) * (l - u))) - (rho - R);
    }
    case segment_shape::tangent_ogive_boattail: {
      const double rho = boattail_ogive_radius(s);
      return s.radius_start - (rho - std::sqrt(std::max(0.0, rho * rho - u * u)));
    }
    case segment_shape::cylinder: return s.radius_start;
    case segment_shape::cone:
    case segment_shape::frustum:
      return s.radius_start + (s.radius_end - s.radius_start) * u / s.length;
  }
  return 0.0;
}

STORESEP_DECL double body_of_revolution::slope(double x) const {
  const int i = segment_at(x);
  if (i < 0) return 0.0;
  const profile_segment& s = segments_[static_cast<std::size_t>(i)];
  const double u = x - stations_[static_cast<std::size_t>(i)];
  switch (s.shape) {
    case segment_shape::tangent_ogive: {
      const double R = s.radius_end, l = s.length;
      const double rho = (R * R + l * l) / (2.0 * R);
      const double root = std::sqrt(std::max(1e-300, rho * rho - (l - u) * (l - u)));
      return (l - u) / root;
    }
    case segment_shape::tangent_ogive_boattail: {
      const double rho = boattail_ogive_radius(s);
      return -u / std::sqrt(std::max(1e-300, rho * rho - u * u));
    }
    case segment_shape::cylinder: return 0.0;
    case segment_shape::cone:
    case segment_shape::frustum: return (s.radius_end - s.radius_start) / s.length;
  }
  return 0.0;
}

STORESEP_DECL double body_of_revolution::volume() const {
  return integrate([this](double x) { return area(x); });
}

STORESEP_DECL void body_of_revolution::require_first(const char* what) const {
  require(segments_.empty(), std::string("body.") + what, segments_.size(),
          "a nose as the first segment", "the nose must start the profile");
}

STORESEP_DECL body_of_revolution& body_of_revolution::add(const profile_segment& s, const char* what) {
  const std::string f = "body.segments[" + std::to_string(segments_.size()) + "] (" + what + ")";
  require(std::isfinite(s.length) && s.length > 0.0, f + ".length", s.length, "a length > 0 m");
  require(std::isfinite(s.radius_end) && s.radius_end >= 0.0, f + ".radius", s.radius_end,
          "a radius >= 0 m");
  if (s.shape == segment_shape::tangent_ogive || s.shape == segment_shape::cone)
    require(s.radius_end > 0.0, f + ".base_radius", s.radius_end, "a nose base radius > 0 m");
  if (segments_.empty())
    require(s.shape == segment_shape::tangent_ogive || s.shape == segment_shape::cone, f,
            "a " + std::string(what), "a nose (tangent ogive or cone) first");
  if (s.shape == segment_shape::cylinder)
    require(s.radius_start > 0.0, f + ".radius", s.radius_start,
            "a cylinder after a segment with a non-zero end radius");
  stations_.push_back(length() + s.length);
  if (stations_.size() == 1) stations_.insert(stations_.begin(), 0.0);
  segments_.push_back(s);
  return *this;
}

STORESEP_DECL double body_of_revolution::boattail_ogive_radius(const profile_segment& s) {
  const double d = s.radius_start - s.radius_end;
  return (s.length * s.length + d * d) / (2.0 * d);
}

STORESEP_DECL int body_of_revolution::segment_at(double x) const {
  if (segments_.empty() || x < 0.0 || x > length()) return -1;
  for (std::size_t i = 0; i < segments_.size(); ++i)
    if (x <= stations_[i + 1]) return static_cast<int>(i);
  return static_cast<int>(segments_.size()) - 1;
}

}  // namespace storesep::geometry
