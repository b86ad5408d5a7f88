#pragma once
/// @file
/// Issue 11 stage 2: a closed body for the cut cells of the field box, given implicitly by a
/// level function: negative inside, positive in the fluid, zero on the surface, with
/// |∇level| ≤ 1 (so |level| never exceeds the distance to the surface: `cut_cells` skips the
/// faces and cells farther than |level| from it without sampling them).
///
/// Analytic bodies for the validation: the sphere (level = |p − c| − R, the signed distance) and
/// the prolate spheroid with its axis along x (level = b (√((x/a)² + (r/b)²) − 1), whose gradient
/// is at most 1 for a ≥ b). Any function with the properties above can be passed in.
///
/// A body of revolution r = R(s), s = x − x_nose along +x (the freestream's direction: the
/// nose faces upstream): level = the signed distance, in the meridian plane (s, r), to the
/// closed profile (for a surface of revolution the nearest surface point lies in the point's
/// meridian plane, so this is the 3-D distance; beyond R_max of the body's bounding box, the
/// distance to that box, a lower bound, to keep far cells cheap). The profile is a polyline through
/// `profile_points` stations spaced as cos (dense at the nose and the base, where a blunt
/// profile turns fastest), closed by the disc s = 0 (a blunt nose, R(0) > 0) and the flat base
/// disc s = L (R(L) > 0). A distance has |∇level| = 1 and |level| = distance — at the nose
/// tip and the base corner as well, where (r − R)/√(1 + R'²) would not (R' unbounded at a
/// blunt nose's pole, a corner at the base); the far bound keeps |level| ≤ distance (what
/// cut_cells relies on; it jumps there, far from the surface, where only its size is read).
/// The polyline's error is the sagitta, (Δs)²/(8 ρ_c): on the generic store (L 3.02 m, 2048
/// stations) below 1e-6 m, on a b/a = 1/4 spheroid's pole below 1e-4 b. Cost: the segments
/// within the first distance bound of s (a binary search and a short scan).

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "storesep/core/error.hpp"
#include "storesep/geometry/body_of_revolution.hpp"

namespace storesep::aero::full_potential {

class implicit_body {
 public:
  using level_function = std::function<double(const Eigen::Vector3d&)>;

  /// `lower`/`upper`: a box holding the whole body [m].
  implicit_body(std::string name, level_function level, const Eigen::Vector3d& lower, const Eigen::Vector3d& upper)
      : name_(std::move(name)), level_(std::move(level)), lower_(lower), upper_(upper) {
    require(static_cast<bool>(level_), "body.level", name_, "a level function");
    require((upper_ - lower_).minCoeff() > 0.0, "body.upper", upper_.transpose(), "above body.lower");
  }

  static implicit_body sphere(const Eigen::Vector3d& centre, double radius) {
    require(radius > 0.0 && std::isfinite(radius), "body.radius", radius, "a positive radius [m]");
    const Eigen::Vector3d r = Eigen::Vector3d::Constant(radius);
    return {"sphere", [centre, radius](const Eigen::Vector3d& p) { return (p - centre).norm() - radius; },
            centre - r, centre + r};
  }

  /// Axis along x: semi-axes a (along x) ≥ b (radius of the equator).
  static implicit_body prolate_spheroid(const Eigen::Vector3d& centre, double a, double b) {
    require(b > 0.0 && std::isfinite(b), "body.minor_semi_axis", b, "a positive semi-axis [m]");
    require(a >= b && std::isfinite(a), "body.major_semi_axis", a, ">= the minor semi-axis " + storesep::detail::to_text(b));
    return {"prolate_spheroid",
            [centre, a, b](const Eigen::Vector3d& p) {
              const Eigen::Vector3d d = p - centre;
              return b * (std::sqrt(d.x() * d.x() / (a * a) + (d.y() * d.y() + d.z() * d.z()) / (b * b)) - 1.0);
            },
            centre - Eigen::Vector3d(a, b, b), centre + Eigen::Vector3d(a, b, b)};
  }

  /// A body of revolution about the x axis through `nose` (see above): radius(s) ≥ 0 for
  /// s ∈ [0, length], sampled at `profile_points` cosine-spaced stations.
  static implicit_body body_of_revolution(const Eigen::Vector3d& nose, double length,
                                          const std::function<double(double)>& radius, int profile_points = 2048,
                                          std::string name = "body_of_revolution") {
    require(length > 0.0 && std::isfinite(length), "body.length", length, "a positive body length [m]");
    require(static_cast<bool>(radius), "body.radius", name, "a radius function R(s)");
    require(profile_points >= 8 && profile_points <= 100000, "body.profile_points", profile_points, "in [8, 100000]");
    auto profile = std::make_shared<revolution_polyline>();
    double r_max = 0.0;
    for (int k = 0; k <= profile_points; ++k) {
      const double s = k == profile_points ? length : 0.5 * length * (1.0 - std::cos(std::numbers::pi * k / profile_points));
      const double r = radius(s);
      require(r >= 0.0 && std::isfinite(r), "body.radius", r, "R(s) >= 0 at s = " + storesep::detail::to_text(s) + " m");
      profile->s.push_back(s);
      profile->r.push_back(r);
      r_max = std::max(r_max, r);
    }
    require(r_max > 0.0, "body.radius", r_max, "a body with a positive radius somewhere");
    profile->r_max = r_max;
    return {std::move(name), [nose, profile](const Eigen::Vector3d& p) {
              const Eigen::Vector3d d = p - nose;
              return profile->signed_distance(d.x(), std::hypot(d.y(), d.z()));
            },
            nose - Eigen::Vector3d(0.0, r_max, r_max), nose + Eigen::Vector3d(length, r_max, r_max)};
  }

  /// The same for a geometry profile (a store's ogive–cylinder–boattail, geometry/body_of_revolution.hpp).
  static implicit_body body_of_revolution(const Eigen::Vector3d& nose, const geometry::body_of_revolution& shape,
                                          int profile_points = 2048) {
    require(!shape.empty(), "body.shape", "empty", "a body of revolution with segments");
    return body_of_revolution(nose, shape.length(), [&shape](double s) { return shape.radius(s); }, profile_points);
  }

  const std::string& name() const { return name_; }
  double level(const Eigen::Vector3d& p) const { return level_(p); }
  bool in_fluid(const Eigen::Vector3d& p) const { return level_(p) > 0.0; }
  const Eigen::Vector3d& lower() const { return lower_; }
  const Eigen::Vector3d& upper() const { return upper_; }
  Eigen::Vector3d centre() const { return 0.5 * (lower_ + upper_); }
  double size() const { return (upper_ - lower_).maxCoeff(); }

  /// The unit normal into the fluid at p (central differences of the level function).
  Eigen::Vector3d normal(const Eigen::Vector3d& p) const {
    const double e = 1e-6 * size();
    Eigen::Vector3d g;
    for (int d = 0; d < 3; ++d) {
      Eigen::Vector3d a = p, b = p;
      a[d] += e;
      b[d] -= e;
      g[d] = level_(a) - level_(b);
    }
    const double n = g.norm();
    return n > 0.0 ? Eigen::Vector3d(g / n) : Eigen::Vector3d::UnitX();
  }

  /// A surface point near p: Newton steps along the normal (the foot point for a sphere).
  Eigen::Vector3d project(Eigen::Vector3d p) const {
    for (int it = 0; it < 20; ++it) {
      const double f = level_(p);
      if (std::abs(f) < 1e-13 * size()) break;
      const Eigen::Vector3d n = normal(p);
      const double e = 1e-6 * size();
      const double slope = (level_(p + e * n) - level_(p - e * n)) / (2.0 * e);
      if (!(slope > 0.0)) break;
      p -= (f / slope) * n;
    }
    return p;
  }

 private:
  /// The closed meridian profile of a body of revolution: (s_k, r_k), s ascending.
  struct revolution_polyline {
    std::vector<double> s, r;
    double r_max = 0.0;

    static double segment_distance(double ps, double pr, double as, double ar, double bs, double br) {
      const double es = bs - as, er = br - ar, l2 = es * es + er * er;
      const double t = l2 > 0.0 ? std::clamp(((ps - as) * es + (pr - ar) * er) / l2, 0.0, 1.0) : 0.0;
      return std::hypot(ps - as - t * es, pr - ar - t * er);
    }
    /// Negative inside (0 < s < L, r < R(s)), the distance to the side polyline and the end discs.
    double signed_distance(double ps, double pr) const {
      const std::size_t n = s.size();
      const double length = s.back();
      // Far from the body (beyond r_max of the meridian box [0, L] × [0, r_max]) the box's
      // distance, a lower bound of the body's, keeps the search short (cut_cells reads such
      // values only to skip the cells).
      const double box = std::hypot(std::max({0.0, -ps, ps - length}), std::max(0.0, pr - r_max));
      if (box > r_max) return box;
      // The end discs (nose s = 0 if R(0) > 0, base s = L if R(L) > 0): the segments (s, 0)–(s, R).
      double best = std::numeric_limits<double>::infinity();
      if (r.front() > 0.0) best = segment_distance(ps, pr, 0.0, 0.0, 0.0, r.front());
      if (r.back() > 0.0) best = std::min(best, segment_distance(ps, pr, length, 0.0, length, r.back()));
      // A first bound from the profile point at the clamped station, then the segments whose
      // stations lie within it of ps (a segment farther along s is farther than the bound).
      const double sc = std::clamp(ps, 0.0, length);
      std::size_t k = static_cast<std::size_t>(std::upper_bound(s.begin(), s.end(), sc) - s.begin());
      k = std::clamp<std::size_t>(k, 1, n - 1);
      best = std::min(best, segment_distance(ps, pr, s[k - 1], r[k - 1], s[k], r[k]));
      const auto first = std::lower_bound(s.begin(), s.end(), ps - best);
      std::size_t lo = static_cast<std::size_t>(first - s.begin());
      lo = lo > 0 ? lo - 1 : 0;
      for (std::size_t q = lo; q + 1 < n && s[q] <= ps + best; ++q)
        best = std::min(best, segment_distance(ps, pr, s[q], r[q], s[q + 1], r[q + 1]));
      // Inside: strictly within the stations and below the interpolated radius.
      bool inside = false;
      if (ps > 0.0 && ps < length) {
        const double w = (ps - s[k - 1]) / (s[k] - s[k - 1]);
        inside = pr < r[k - 1] + w * (r[k] - r[k - 1]);
      }
      return inside ? -best : best;
    }
  };

  std::string name_;
  level_function level_;
  Eigen::Vector3d lower_, upper_;
};

}  // namespace storesep::aero::full_potential
