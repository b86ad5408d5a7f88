// Reading case files: unit conversion to SI, explicit units, CSV data next to the case, and the
// flagship case's numbers against the SI values report 001 Table 1 lists for the same store.

#include <catch2/catch.hpp>

#include "case_fixtures.hpp"
#include "storesep/core/units.hpp"
#include "storesep/io/case_file/build.hpp"
#include "storesep/io/case_file/detail/json.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

namespace {
using namespace storesep;
using namespace storesep::io::case_file;
using nlohmann::json;
using Catch::Matchers::WithinRel;
using Catch::Matchers::WithinAbs;

std::filesystem::path case_dir() { return STORESEP_TEST_DATA_DIR; }

/// load_case_file (parse + build), with a grid built as the direct lattice under the sanitizers
/// (test::coarse_for_sanitizers), a full-potential flowfield at a test's cost always
/// (test::cheap_full_potential); the spec returned is the one read.
loaded_case load_for_test(const std::filesystem::path& file) {
  case_spec spec = parse_case_file(file);
  const bool full_potential = (std::get_if<slender_body_spec>(&spec.aero) &&
                               std::get<slender_body_spec>(spec.aero).flowfield.uses_full_potential()) ||
                              std::holds_alternative<full_potential_aero_spec>(spec.aero);
  if (!test::coarse_under_sanitizers && !full_potential) return load_case_file(file);
  case_setup setup = build_case(test::coarse_for_sanitizers(test::cheap_full_potential(spec)));
  return loaded_case{file, std::move(spec), std::move(setup)};
}
}  // namespace

TEST_CASE("The flagship case reads report 003 Table 1 and D.5 as report 001 Table 1 lists them in SI",
          "[case_file][parse][coarse_under_sanitizers]") {
  const loaded_case c = load_for_test(case_dir() / "generic_store_release.json");
  // Report 001 Table 1 rounds to 4-5 digits: weight 8896.4 N, CG 1.41 m, Ixx 27.12, Iyy = Izz
  // 488.1 kg m^2, ejectors at 1.24 and 1.75 m, 10675.7 and 42702.9 N, stroke 0.1 m.
  CHECK_THAT(c.spec.store.mass * units::standard_gravity, WithinRel(8896.4, 1e-5));
  CHECK_THAT(c.spec.store.cg_from_nose, WithinAbs(1.41, 0.01));
  CHECK_THAT(c.spec.store.Ixx, WithinRel(27.12, 1e-3));
  CHECK_THAT(c.spec.store.Iyy, WithinRel(488.1, 1e-3));
  CHECK_THAT(c.spec.store.Izz, WithinRel(488.1, 1e-3));
  REQUIRE(std::get<pistons_spec>(c.spec.ejector).pistons.size() == 2);
  CHECK_THAT(std::get<pistons_spec>(c.spec.ejector).pistons[0].station, WithinAbs(1.24, 0.01));
  CHECK_THAT(std::get<pistons_spec>(c.spec.ejector).pistons[1].station, WithinAbs(1.75, 0.01));
  CHECK_THAT(std::get<pistons_spec>(c.spec.ejector).pistons[0].force, WithinRel(10675.7, 1e-5));
  CHECK_THAT(std::get<pistons_spec>(c.spec.ejector).pistons[1].force, WithinRel(42702.9, 1e-5));
  CHECK_THAT(std::get<pistons_spec>(c.spec.ejector).pistons[0].stroke, WithinAbs(0.1, 0.001));
  // Report 003 D.5 in SI: rho 0.0010292 slug/ft^3, V 961.3 ft/s, M 0.95, g 32.174 ft/s^2.
  CHECK_THAT(c.setup.flight.density, WithinRel(0.0010292 * units::slug_per_foot3, 1e-14));
  CHECK_THAT(c.setup.flight.airspeed, WithinRel(961.3 * units::foot, 1e-14));
  CHECK_THAT(c.setup.flight.mach(), WithinRel(0.95, 1e-14));
  CHECK_THAT(c.setup.flight.gravity, WithinRel(units::standard_gravity, 1e-5));
  // Report 002's engineering aero: slender body in the WL/AD wing/pylon flowfield (grid).
  REQUIRE(std::holds_alternative<slender_body_spec>(c.spec.aero));
  CHECK(std::get<slender_body_spec>(c.spec.aero).flowfield.model == flowfield_kind::grid);
  REQUIRE(c.spec.store.geometry);
  CHECK_THAT(c.spec.store.geometry->fins[0].root_chord, WithinAbs(0.38, 1e-12));
  REQUIRE(c.spec.aircraft);
  CHECK(c.spec.aircraft->surfaces.size() == 2);
  CHECK(c.spec.output.units == unit_system::ft_slug_lbf);
  // The pistons' points relative to the CG: report 003 D.5 XE1B = -0.59 ft, XE2B = 1.08 ft in CFD
  // body axes (x rearward), i.e. +0.59 ft and -1.08 ft in body axes; 0.8333 ft above the axis.
  CHECK(c.setup.ejector.event_count() == 2);
  CHECK(c.setup.ejector.event_name(0) == "forward piston cut-off");
}

TEST_CASE("Plain numbers follow the file's unit system, angles are degrees, explicit units override",
          "[case_file][parse]") {
  json c = test::valid_case();
  c["units"] = "SI";
  c["store"]["weight"] = {{"value", 8.8964}, {"unit", "kN"}};
  c["store"]["cg_from_nose"] = {{"value", 55.8}, {"unit", "in"}};
  c["store"]["inertia"]["Ixx"] = {{"value", 20}, {"unit", "slug ft^2"}};
  c["store"]["reference"] = {{"area", 0.2027}, {"length", 0.508}};
  c["flight"] = {{"altitude", 7925}, {"mach", 0.95}, {"angle_of_attack", 2.5},
                 {"sideslip", {{"value", 0.01}, {"unit", "rad"}}}};
  c["ejector"]["pistons"][0]["station"] = 1.2375;
  c["ejector"]["pistons"][0]["force"] = {{"value", 2400}, {"unit", "lbf"}};
  const case_spec s = parse_case(c, ".", "t");
  CHECK_THAT(s.store.mass, WithinRel(8896.4 / units::standard_gravity, 1e-12));
  CHECK_THAT(s.store.cg_from_nose, WithinRel(55.8 * 0.0254, 1e-14));
  CHECK_THAT(s.store.Ixx, WithinRel(20 * units::slug_foot2, 1e-14));
  CHECK_THAT(s.flight.angle_of_attack, WithinRel(2.5 * units::degree, 1e-14));
  CHECK_THAT(s.flight.sideslip, WithinRel(0.01, 1e-14));
  CHECK(s.flight.input == freestream_input::altitude_mach);
  CHECK_THAT(std::get<pistons_spec>(s.ejector).pistons[0].station, WithinRel(1.2375, 1e-14));
  CHECK_THAT(std::get<pistons_spec>(s.ejector).pistons[0].force, WithinRel(2400 * units::pound_force, 1e-14));
  // ft-slug-lbf piston 1 kept its imperial numbers? No: the file is SI now, so 5.73 means metres.
  CHECK_THAT(std::get<pistons_spec>(s.ejector).pistons[1].station, WithinRel(5.73, 1e-14));
}

TEST_CASE("CSV data next to the case is read with the units of its header and of its '# units:' line",
          "[case_file][parse][csv]") {
  test::temp_dir dir;
  dir.write("history.csv", "# units: SI\nt [ms],CA,CN,Cm\n0,0.3,0.1,0.2\n10,0.31,0.12,0.15\n20,0.32,0.14,0.1\n");
  dir.write("grid.csv",
            "dz [ft],theta,CA,CY,CN,Cl,Cm,Cn\n"
            "0,0,0.3,0,0.1,0,0.2,0\n0,5,0.3,0,0.3,0,0.1,0\n1,5,0.3,0,0.25,0,0.05,0\n1,0,0.3,0,0.05,0,0.1,0\n");
  dir.write("curve.csv", "# units: ft-slug-lbf\nstroke,force\n0,2400\n0.33,1800\n");
  dir.write("motion.csv",
            "t,x,y,z [m],psi,theta,phi\n0,0,0,0,0,0,0\n0.01,0,0,0.01,0,0.5,0\n0.02,0,0,0.04,0,1.0,0\n");

  json c = test::valid_case();
  c["aero"] = {{"model", "coefficient_history"}, {"csv", "history.csv"}, {"out_of_range", "clamp"}};
  case_spec s = parse_case(c, dir.path(), "t");
  REQUIRE(std::get<coefficient_history_spec>(s.aero).table.times.size() == 3);
  CHECK(std::get<coefficient_history_spec>(s.aero).table.times[1] == Approx(0.010).epsilon(1e-14));
  CHECK(std::get<coefficient_history_spec>(s.aero).table.rows[2][4] == 0.1);   // Cm
  CHECK(std::get<coefficient_history_spec>(s.aero).table.rows[2][1] == 0.0);   // CY: column absent, zero
  CHECK(std::get<coefficient_history_spec>(s.aero).out_of_range == range_policy::clamp);

  c["aero"] = {{"model", "grid_table"}, {"csv", "grid.csv"}, {"damping", {{"Cmq", -50}}}};
  s = parse_case(c, dir.path(), "t");
  REQUIRE(std::get<grid_table_spec>(s.aero).table.axes.size() == 2);
  CHECK(std::get<grid_table_spec>(s.aero).table.axes[0].name == "dz");
  CHECK(std::get<grid_table_spec>(s.aero).table.axes[0].nodes[1] == Approx(units::foot).epsilon(1e-14));
  CHECK(std::get<grid_table_spec>(s.aero).table.axes[1].nodes[1] == Approx(5 * units::degree).epsilon(1e-14));  // plain angles: degrees
  // Rows in the file are in any order; the spec holds them last axis fastest: (dz=1, theta=0) is node 2.
  CHECK(std::get<grid_table_spec>(s.aero).table.rows[2][2] == 0.05);
  CHECK(std::get<grid_table_spec>(s.aero).table.rows[3][2] == 0.25);
  CHECK_NOTHROW(build_case(s));

  c["aero"] = {{"model", "none"}};
  c["ejector"]["pistons"][0].erase("force");
  c["ejector"]["pistons"][0]["force_curve"] = {{"argument", "stroke"}, {"csv", "curve.csv"}};
  s = parse_case(c, dir.path(), "t");
  REQUIRE(std::get<pistons_spec>(s.ejector).pistons[0].curve.size() == 2);
  CHECK(std::get<pistons_spec>(s.ejector).pistons[0].curve[1][0] == Approx(0.33 * units::foot).epsilon(1e-14));
  CHECK(std::get<pistons_spec>(s.ejector).pistons[0].curve[1][1] == Approx(1800 * units::pound_force).epsilon(1e-14));
  CHECK_NOTHROW(build_case(s));

  c = test::valid_case();
  c["ejector"] = {{"model", "prescribed_motion"}, {"csv", "motion.csv"}};
  s = parse_case(c, dir.path(), "t");
  const std::vector<prescribed_row>& table = std::get<prescribed_motion_spec>(s.ejector).table;
  REQUIRE(table.size() == 3);
  CHECK(table[2].z == 0.04);                                            // [m] by its header
  CHECK(table[2].theta == Approx(1.0 * units::degree).epsilon(1e-14));  // degrees
  CHECK_NOTHROW(build_case(s));
}

TEST_CASE("Every example case in examples/cases loads", "[case_file][parse][coarse_under_sanitizers]") {
  std::size_t n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(case_dir())) {
    if (entry.path().extension() != ".json") continue;
    INFO(entry.path().string());
    CHECK_NOTHROW(load_for_test(entry.path()));
    ++n;
  }
  CHECK(n >= 4);
}

}  // namespace STORESEP_UNITY_ID
