// The VTK surface writer: the legacy .vtk and XML .vtp files of a sphere mesh with fields and
// wake quads parse back to the same counts and values; bad input is refused before writing.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "support/helpers.hpp"

#include "storesep/aero/panel/mesh_checks.hpp"
#include "storesep/aero/panel/paneling.hpp"
#include "storesep/io/output/vtk_surface.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::aero::panel;
using storesep::io::output::vtk_cell_field;
using storesep::io::output::vtk_quad;
using storesep::io::output::write_vtk_surface;
using storesep::test::field_of_error;

namespace {
surface_mesh small_sphere() {
  const revolution_profile p = spheroid_profile(1.0, 1.0, 6);
  return mesh_revolution("sphere", component_role::other, p.station, p.radius, 8, Eigen::Vector3d(1, 0, 0),
                         -Eigen::Vector3d::UnitX());
}
std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("storesep_vtk_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}
std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST_CASE("VTK: the legacy file parses back (points, cells, a scalar and a vector field)", "[panel][mesh][vtk]") {
  const surface_mesh m = small_sphere();
  const std::size_t np = m.panel_count();
  vtk_cell_field cp{"cp", 1, {}};
  vtk_cell_field n{"normal", 3, {}};
  for (std::size_t i = 0; i < np; ++i) {
    cp.values.push_back(0.25 * static_cast<double>(i));
    const Eigen::Vector3d a = vector_area(m, static_cast<int>(i)).normalized();
    n.values.insert(n.values.end(), {a.x(), a.y(), a.z()});
  }
  const std::vector<vtk_quad> wake = {
      {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(-5, 1, 0), Eigen::Vector3d(-5, 0, 0)},
      {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 2, 0), Eigen::Vector3d(-5, 2, 0), Eigen::Vector3d(-5, 1, 0)}};
  const auto file = scratch("sphere.vtk");
  write_vtk_surface(file, m, {cp, n}, wake);
  CHECK_FALSE(std::filesystem::exists(file.string() + ".tmp-" + std::to_string(::getpid())));

  std::istringstream in(slurp(file));
  std::string line, word;
  std::getline(in, line);
  CHECK(line == "# vtk DataFile Version 3.0");
  std::getline(in, line);
  std::getline(in, line);
  CHECK(line == "ASCII");
  std::getline(in, line);
  CHECK(line == "DATASET POLYDATA");
  std::size_t points = 0, cells = 0, size = 0;
  in >> word >> points >> word;
  CHECK(points == m.vertices.size() + 8);
  std::vector<Eigen::Vector3d> xyz(points);
  for (auto& v : xyz) in >> v.x() >> v.y() >> v.z();
  CHECK(xyz[5] == m.vertices[5]);  // 17 significant digits: the doubles round-trip
  in >> word >> cells >> size;
  CHECK(word == "POLYGONS");
  CHECK(cells == np + 2);
  std::size_t triangles = 0, count = 0;
  std::vector<std::size_t> cell7;
  for (std::size_t c = 0; c < cells; ++c) {
    std::size_t k;
    in >> k;
    count += 1 + k;
    triangles += k == 3;
    for (std::size_t j = 0; j < k; ++j) {
      std::size_t v;
      in >> v;
      if (c == 7) cell7.push_back(v);
      CHECK(v < points);
    }
  }
  CHECK(count == size);
  CHECK(triangles == 16);  // the two polar fans of 8
  CHECK(cell7[0] == static_cast<std::size_t>(m.panels[7][0]));
  in >> word >> count;
  CHECK(word == "CELL_DATA");
  CHECK(count == cells);
  // Read the fields by name.
  std::map<std::string, std::vector<double>> fields;
  while (in >> word) {
    std::string name, type;
    in >> name >> type;
    const int k = word == "VECTORS" ? 3 : 1;
    if (word == "SCALARS") {
      int one;
      in >> one >> word >> word;  // LOOKUP_TABLE default
    }
    std::vector<double>& v = fields[name];
    v.resize(cells * static_cast<std::size_t>(k));
    for (double& x : v) in >> x;
  }
  REQUIRE(fields.count("cp"));
  REQUIRE(fields.count("normal"));
  REQUIRE(fields.count("component"));
  REQUIRE(fields.count("wake"));
  CHECK(fields["cp"][10] == 2.5);
  CHECK(fields["cp"][np] == 0.0);  // wake cells of a per-panel field
  CHECK(fields["normal"][3 * 4 + 2] == n.values[3 * 4 + 2]);
  CHECK(fields["wake"][np + 1] == 1.0);
  CHECK(fields["component"][np + 1] == -1.0);
  CHECK(fields["component"][0] == 0.0);
}

TEST_CASE("VTK: the XML .vtp file holds the same counts; bad input is refused before writing", "[panel][mesh][vtk]") {
  const surface_mesh m = small_sphere();
  const auto file = scratch("sphere.vtp");
  write_vtk_surface(file, m, {{"mu", 1, std::vector<double>(m.panel_count(), 1.5)}});
  const std::string text = slurp(file);
  CHECK(text.find("NumberOfPoints=\"" + std::to_string(m.vertices.size()) + "\"") != std::string::npos);
  CHECK(text.find("NumberOfPolys=\"" + std::to_string(m.panel_count()) + "\"") != std::string::npos);
  CHECK(text.find("Name=\"mu\"") != std::string::npos);
  CHECK(text.rfind("</VTKFile>") != std::string::npos);

  const auto bad = scratch("bad.vtk");
  CHECK(field_of_error([&] { write_vtk_surface(scratch("x.txt"), m); }) == "file");
  CHECK(field_of_error([&] { write_vtk_surface(bad, m, {{"two words", 1, std::vector<double>(m.panel_count())}}); }) ==
        "fields[0].name");
  CHECK(field_of_error([&] { write_vtk_surface(bad, m, {{"cp", 1, std::vector<double>(3)}}); }) == "fields[0].values");
  std::vector<double> v(m.panel_count(), 0.0);
  v[2] = std::nan("");
  CHECK(field_of_error([&] { write_vtk_surface(bad, m, {{"cp", 1, v}}); }) == "fields[0].values[2]");
  CHECK_FALSE(std::filesystem::exists(bad));
  std::filesystem::remove_all(file.parent_path());
}

}  // namespace STORESEP_UNITY_ID
