// Bodies of revolution as axial sources and doublets: tangency on the body surface in axial
// flow and in crossflow, and wing–fuselage images.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "lattice_cases.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::test;
using aero::aircraft::body_source_method;
using aero::aircraft::model_options;

namespace {
/// An ogive–cylinder–boattail body like the generic store (3.02 m, 0.508 m diameter), placed
/// off the origin.
geometry::placed_body store_like_body() {
  geometry::placed_body b;
  b.name = "store";
  b.shape.tangent_ogive_nose(0.762, 0.254).cylinder(1.75).frustum(0.508, 0.127);
  b.nose_A = Eigen::Vector3d(1.0, 2.0, 3.0);
  return b;
}

struct surface_residual {
  double max_smooth = 0.0;  ///< max |V·n|/V away from the tip and the slope jumps
  double rms_all = 0.0;     ///< rms over the whole surface (2 % to 98 % of the length)
};

/// |(u∞ + q)·n| / V on the body surface at 301 stations × 2 azimuths.
surface_residual axial_flow_residual(body_source_method method) {
  const geometry::placed_body b = store_like_body();
  aircraft_configuration c;
  c.bodies.push_back(b);
  model_options o;
  o.body_sources = method;
  const aircraft_model m(c, 0.0, o);
  const auto f = m.flowfield(1.0, 0.0);
  const double L = b.shape.length();
  surface_residual r;
  int n = 0;
  for (int i = 0; i <= 300; ++i) {
    const double xi = L * (0.02 + 0.96 * i / 300.0);
    const double radius = b.shape.radius(xi), slope = b.shape.slope(xi);
    bool near_jump = xi < 0.03 * L;
    for (double jump : {0.762, 2.512, 3.02}) near_jump = near_jump || std::abs(xi - jump) < 0.254;
    for (double phi : {0.3, 1.9}) {
      const Eigen::Vector3d radial(0.0, std::cos(phi), std::sin(phi));
      const Eigen::Vector3d normal = (radial - slope * b.aft_direction_A()).normalized();
      const double vn = std::abs((f.freestream_A() + f.perturbation_velocity(b.axis_point(xi) + radius * radial)).dot(normal));
      if (!near_jump) r.max_smooth = std::max(r.max_smooth, vn);
      r.rms_all += vn * vn;
      ++n;
    }
  }
  r.rms_all = std::sqrt(r.rms_all / n);
  return r;
}
}  // namespace

TEST_CASE("A body of revolution in axial flow satisfies tangency on its surface (report 002 bodies of revolution)",
          "[aero_aircraft][bodies]") {
  // Surface tangency solve (40 segments): measured max 0.7 % of V∞ on the smooth parts; at the
  // cylinder/boattail slope jump (0.25) any smooth singularity model errs by about half the jump,
  // which dominates the rms. Slender-body strengths: 8 % max on the smooth parts (the nose).
  const surface_residual tangency = axial_flow_residual(body_source_method::surface_tangency);
  const surface_residual slender = axial_flow_residual(body_source_method::slender_body);
  INFO("tangency solve: max " << tangency.max_smooth << ", rms " << tangency.rms_all << "; slender body: max "
                              << slender.max_smooth << ", rms " << slender.rms_all);
  CHECK(tangency.max_smooth < 0.015);
  CHECK(tangency.rms_all < 0.03);
  CHECK(tangency.max_smooth < 0.5 * slender.max_smooth);
  CHECK(tangency.rms_all < slender.rms_all);
}

TEST_CASE("Axial doublets make a fuselage at incidence a streamline of the crossflow (report 002, slender-body doublets)",
          "[aero_aircraft][bodies]") {
  // μ = 2 S U_c is the 2-D doublet that cancels the crossflow on the circle; on the parallel
  // mid-body of a fineness-14 fuselage the residual is the finite-length effect of the segments
  // (measured 5 % of U_c); without doublets the full crossflow U_c would cross the surface.
  aircraft_configuration c;
  geometry::placed_body fuselage;
  fuselage.name = "fuselage";
  fuselage.kind = geometry::body_kind::fuselage;
  fuselage.shape.tangent_ogive_nose(2.0, 0.5).cylinder(10.0).frustum(2.0, 0.2);
  c.bodies.push_back(fuselage);
  const double alpha = 0.1;
  const auto f = aircraft_model(c, 0.0).flowfield(1.0, alpha);
  double worst = 0.0;
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j < 12; ++j) {
      const double xi = 3.0 + 8.0 * i / 40.0, phi = 2.0 * std::numbers::pi * j / 12.0;
      const Eigen::Vector3d radial(0.0, std::cos(phi), std::sin(phi));
      worst = std::max(worst, std::abs((f.freestream_A() + f.perturbation_velocity(fuselage.axis_point(xi) + 0.5 * radial)).dot(radial)));
    }
  INFO("max |V n| / V on the mid-body: " << worst << " (crossflow " << std::sin(alpha) << ")");
  CHECK(worst < 0.1 * std::sin(alpha));
}

TEST_CASE("Imaging the wing lattice in the fuselage closes the fuselage surface to the trailing vortices (report 002 wing-fuselage interference)",
          "[aero_aircraft][bodies][images]") {
  // Exposed swept wing on a long circular fuselage (radius 0.6) at α = 6°: behind the wing the
  // image legs cancel the trailing legs' normal velocity on the cylinder (Milne-Thomson circle
  // theorem, exact in the Trefftz plane); measured 0.3 % of V∞ with images, 31 % without.
  const double a = 0.6, s = 4.0;
  aircraft_configuration c;
  geometry::placed_body fuselage;
  fuselage.name = "fuselage";
  fuselage.kind = geometry::body_kind::fuselage;
  fuselage.shape.tangent_ogive_nose(2.5, a).cylinder(20.0).frustum(2.0, 0.3);
  fuselage.nose_A = Eigen::Vector3d(3.0, 0.0, 0.0);
  c.bodies.push_back(fuselage);
  lifting_surface w;
  w.name = "wing";
  w.mirrored = true;
  for (double y : {a, s})
    w.sections.push_back({Eigen::Vector3d(-(y - a), y, 0.0), 3.0 - 2.1 * (y - a) / (s - a), 0.0, airfoil_section::flat_plate()});
  w.chordwise_panels = 8;
  w.spanwise_panels = 16;
  c.surfaces.push_back(w);
  const auto normal_velocity = [&](bool images) {
    model_options o;
    o.fuselage_images = images;
    const auto f = aircraft_model(c, 0.0, o).flowfield(1.0, 6.0 * units::degree);
    double worst = 0.0;
    for (double x : {-8.0, -12.0})
      for (int j = 0; j < 36; ++j) {
        const double phi = 2.0 * std::numbers::pi * j / 36.0;
        const Eigen::Vector3d radial(0.0, std::cos(phi), std::sin(phi));
        worst = std::max(worst, std::abs((f.freestream_A() + f.perturbation_velocity(Eigen::Vector3d(x, 0, 0) + a * radial)).dot(radial)));
      }
    return worst;
  };
  const double with = normal_velocity(true), without = normal_velocity(false);
  INFO("max |V n| / V behind the wing: with images " << with << ", without " << without);
  CHECK(with < 0.01);
  CHECK(without > 0.2);
}

}  // namespace STORESEP_UNITY_ID
