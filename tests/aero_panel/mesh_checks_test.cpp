// Mesh checks against meshes built by hand: a unit cube (exact volume, closure, edges), the
// same with a flipped face, a missing face, a degenerate panel, wrong neighbours, and an
// attached component closed by its root loop.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <string>

#include "support/helpers.hpp"

#include "storesep/aero/panel/influence.hpp"
#include "storesep/aero/panel/mesh_checks.hpp"
#include "storesep/aero/panel/paneling.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::aero::panel;
using storesep::test::field_of_error;

namespace {
/// The cube [0, 1]³, faces counter-clockwise seen from outside (written out by hand).
surface_mesh unit_cube() {
  surface_mesh m;
  for (int k = 0; k < 8; ++k) m.vertices.emplace_back(k & 1, (k >> 1) & 1, (k >> 2) & 1);
  // vertex index = x + 2y + 4z
  m.panels = {{0, 2, 3, 1},   // z = 0, normal −z
              {4, 5, 7, 6},   // z = 1, +z
              {0, 1, 5, 4},   // y = 0, −y
              {2, 6, 7, 3},   // y = 1, +y
              {0, 4, 6, 2},   // x = 0, −x
              {1, 3, 7, 5}};  // x = 1, +x
  component c;
  c.name = "cube";
  c.panel_count = 6;
  c.vertex_count = 8;
  m.components.push_back(c);
  compute_neighbours(m);
  return m;
}
}  // namespace

TEST_CASE("Mesh checks: a hand-built unit cube is closed, oriented, of volume 1", "[panel][mesh]") {
  const surface_mesh m = unit_cube();
  REQUIRE_NOTHROW(validate_mesh(m, "cube", 1e-15));
  CHECK(closure_residual(m, 0) == 0.0);
  CHECK(surface_area(m, 0) == 6.0);
  CHECK(enclosed_volume(m, 0) == Approx(1.0).epsilon(1e-15));
  CHECK(vector_area(m, 5).isApprox(Eigen::Vector3d(1, 0, 0)));
  const edge_report r = check_edges(m, 0);
  CHECK(r.interior == 12);
  CHECK(r.boundary == 0);
  CHECK(r.misoriented == 0);
  CHECK(r.neighbour_errors == 0);
  // Face 0 (z = 0: 0→2→3→1) and face 4 (x = 0: 0→4→6→2) share edge 0–2, face 0's edge 0.
  CHECK(m.neighbours[0][0] == 4);
}

TEST_CASE("Mesh checks: a flipped face, a hole, a degenerate panel and wrong neighbours are refused",
          "[panel][mesh]") {
  surface_mesh flipped = unit_cube();
  std::reverse(flipped.panels[1].begin(), flipped.panels[1].end());
  compute_neighbours(flipped);
  CHECK(check_edges(flipped, 0).misoriented == 4);
  CHECK(closure_residual(flipped, 0) == Approx(2.0 / 6.0));
  CHECK(field_of_error([&] { validate_mesh(flipped, "m"); }) == "m.components[0]");

  surface_mesh open = unit_cube();
  open.panels.pop_back();
  open.components[0].panel_count = 5;
  compute_neighbours(open);
  CHECK(check_edges(open, 0).boundary == 4);
  CHECK(check_edges(open, 0).root_loops == 1);
  CHECK(field_of_error([&] { validate_mesh(open, "m"); }) == "m.components[0]");
  // As an attached component (host = another one) the open square closes with its root loop.
  surface_mesh attached = unit_cube();
  attached.panels.pop_back();
  attached.components[0].panel_count = 5;
  attached.components[0].host = 1;
  append(attached, unit_cube());
  compute_neighbours(attached);
  CHECK(closure_residual(attached, 0) < 1e-16);
  CHECK(enclosed_volume(attached, 0) == Approx(1.0).epsilon(1e-15));
  REQUIRE_NOTHROW(validate_mesh(attached, "m"));

  surface_mesh degenerate = unit_cube();
  degenerate.vertices[2] = degenerate.vertices[0];  // face 0 (0, 2, 3, 1) folds onto the edge 0–1
  degenerate.vertices[3] = degenerate.vertices[1];
  CHECK(field_of_error([&] { validate_mesh(degenerate, "m"); }) == "m.panels[0]");

  surface_mesh wrong = unit_cube();
  wrong.neighbours[0][0] = 5;
  CHECK(check_edges(wrong, 0).neighbour_errors == 1);
  CHECK(field_of_error([&] { validate_mesh(wrong, "m"); }) == "m.components[0]");

  surface_mesh bad_index = unit_cube();
  bad_index.panels[2][1] = 99;
  CHECK(field_of_error([&] { validate_mesh(bad_index, "m"); }) == "m.panels[2]");

  // A trailing-edge segment whose upper panel runs a → b (the wrong way).
  surface_mesh te = unit_cube();
  te.components[0].trailing_edge.push_back({0, 4, 0, 2});  // panel 0 runs 0 → 2 = a → b: wrong
  compute_neighbours(te);
  CHECK(field_of_error([&] { validate_mesh(te, "m"); }) == "m.components[0].trailing_edge[0].vertex_a");
  std::swap(te.components[0].trailing_edge[0].vertex_a, te.components[0].trailing_edge[0].vertex_b);
  compute_neighbours(te);
  REQUIRE_NOTHROW(validate_mesh(te, "m"));
  CHECK(te.neighbours[0][0] == -1);  // the cut: no neighbour across the trailing edge
}

TEST_CASE("panel_geometries: the kernel's flat panels carry the mesh's vector areas", "[panel][mesh]") {
  // A warped wing mesh (non-planar quads): |S| and S/|S| are the projected panel's area and
  // normal (mesh_checks.hpp), so Σ area n over the kernel's panels closes like Σ S.
  const geometry::lifting_surface w = geometry::lifting_surface::trapezoidal_wing(
      "wing", Eigen::Vector3d::Zero(), 2.0, 0.8, 3.0, 0.5, 0.1, geometry::airfoil_section::naca_64a(0.1), false);
  const surface_mesh m = mesh_lifting_surface(w, surface_paneling{});
  const std::vector<panel_geometry> g = panel_geometries(m);
  REQUIRE(g.size() == m.panel_count());
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double area = 0.0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const Eigen::Vector3d S = vector_area(m, static_cast<int>(i));
    CHECK(g[i].area == Approx(S.norm()).epsilon(1e-12));
    CHECK((g[i].normal - S.normalized()).norm() < 1e-12);
    CHECK(g[i].corner_count == (m.panels[i][3] < 0 ? 3 : 4));
    sum += g[i].area * g[i].normal;
    area += g[i].area;
  }
  CHECK(sum.norm() / area < 1e-12);
}

}  // namespace STORESEP_UNITY_ID
