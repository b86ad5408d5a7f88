// The aero models of case files as one list (io/case_file/aero_list.hpp, issue 9 item 1): each
// model's one listing writes a spec of non-default values and reads it back to the same spec
// (the CSV-or-inline tables through their codecs, the slender body's nested options and
// flowfield), the variant's index is the list entry's, a key the listing does not name is
// refused "for this aero model" by its path, and an unknown model is answered with every name.

#include <catch2/catch.hpp>

#include <set>
#include <string>
#include <vector>

#include "storesep/io/case_file/aero_list.hpp"
#include "storesep/io/case_file/detail/json.hpp"
#include "storesep/io/case_file/detail/schema_archives.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

namespace {
using namespace storesep;
using namespace storesep::io::case_file;
using Catch::Matchers::Contains;

/// One spec of each model, every field away from its default.
std::vector<aero_spec> non_default_specs() {
  const damping_spec damping{-5.0, -60.0, -61.0};
  constant_aero_spec constant;
  constant.coefficients.values = {0.3, 0.01, 0.2, -0.02, 0.05, 0.03};
  constant.damping = damping;
  stability_derivatives_spec stability;
  stability.derivatives = {0.3, 0.5, 0.1, 3.0, 0.02, -0.1, -3.0, 0.2, 0.01, -0.05};
  stability.damping = damping;
  coefficient_history_spec history;
  history.table.times = {0.0, 0.05, 0.1};
  history.table.rows = {{0.3, 0, 0.1, 0, 0.2, 0}, {0.31, 0.01, 0.2, 0, 0.1, 0}, {0.32, 0, 0.3, 0.01, 0, 0.02}};
  history.out_of_range = range_policy::clamp;
  grid_table_spec grid;
  grid.table.axes = {{"dz", {0.0, 0.3048}}, {"theta", {0.0, 0.0872664626}}};
  grid.table.rows = {{0.3, 0, 0.1, 0, 0.2, 0}, {0.3, 0, 0.3, 0, 0.1, 0}, {0.3, 0, 0.05, 0, 0.1, 0}, {0.3, 0, 0.25, 0, 0.05, 0.01}};
  grid.captive_trajectory = true;
  grid.out_of_range = range_policy::clamp;
  grid.damping = damping;
  slender_body_spec on_grid;
  on_grid.axial_force_coefficient = 0.35;
  on_grid.options = {false, 0.6, false, false, false, false, 4, afterbody_kind::slender_body_to_base};
  on_grid.flowfield = {flowfield_kind::grid, 0.05, 1.5, 0.4, 0.6, 0.2, 0.02, 2e5};
  on_grid.damping = damping;
  slender_body_spec in_freestream;
  in_freestream.axial_force_coefficient = 0.2;
  in_freestream.flowfield.model = flowfield_kind::uniform;
  panel_aero_spec panel;  // issue 10's panel method (tests/aero_panel/case_file_panel_test.cpp has the rest)
  panel.axial_force_coefficient = 0.25;
  panel.solver.paneling.body = {30, 16};
  panel.solver.far_field_factor = 6.0;
  panel.cp = panel_cp_rule::linear;
  full_potential_aero_spec fp;  // issue 11's full-potential store loads (tests/case_file/full_potential_aero_case_test.cpp)
  fp.axial_force_coefficient = 0.135;
  fp.solver.paneling.body = {20, 12};
  fp.cp = panel_cp_rule::linear;
  fp.drop_distance = 1.5;
  fp.full_potential = full_potential_spec{};
  fp.full_potential->spacing = 0.5;
  fp.full_potential->unconverged = full_potential_unconverged::warn;
  synthesis_spec synthesis;  // report 000's data synthesis: four sources (tests/case_file/synthesis_case_test.cpp)
  synthesis.blend_radius = 0.7;
  stability_derivatives_spec tunnel = stability;
  constant_aero_spec at_carriage = constant;
  grid_table_spec computed = grid;
  tunnel.damping.reset();  // a source takes none: rate damping goes around the synthesis
  at_carriage.damping.reset();
  computed.damping.reset();
  computed.captive_trajectory = false;
  synthesis.tunnel = {tunnel, synthesis_reference_spec{0.4, 0.7}};
  synthesis.carriage = {at_carriage, std::nullopt};
  synthesis.computed = {computed, std::nullopt};
  synthesis.computed_freestream = synthesis_source{in_freestream, std::nullopt};
  synthesis.damping = damping;
  return {no_aero_spec{}, constant, stability, history, grid, on_grid, in_freestream, panel, fp, synthesis};
}

json written(const aero_spec& s) {
  json j = std::visit([](const auto& m) { return storesep::io::case_file::detail::schema_writer::written(m); }, s);
  j["model"] = std::string(aero_model_name(s));
  return j;
}
}  // namespace

TEST_CASE("Every aero model of aero_list writes its spec and reads it back to the same spec",
          "[case_file][schema][aero_list]") {
  const parse_context ctx{".", unit_system::si};
  std::set<std::size_t> models;
  for (const aero_spec& s : non_default_specs()) {
    const json j = written(s);
    INFO(j.dump());
    const aero_spec again = parse_aero(object_reader(j, "aero", ctx));
    CHECK(again.index() == s.index());
    CHECK(again == s);
    CHECK(aero_list::index_of(aero_model_name(s)) == s.index());
    models.insert(s.index());
  }
  CHECK(models.size() == aero_list::size);  // every model was tried
  // The default is "none", and only the models that take damping report it.
  CHECK(without_aero(aero_spec{}));
  CHECK(aero_damping(aero_spec{}) == nullptr);
  CHECK(aero_damping(non_default_specs()[4])->Cnr == -61.0);
}

TEST_CASE("An aero model refuses a key its listing does not name, and an unknown model lists every name",
          "[case_file][schema][aero_list][bad_input]") {
  const parse_context ctx{".", unit_system::si};
  for (const aero_spec& s : non_default_specs()) {
    json j = written(s);
    j["bogus"] = 1;
    INFO(j.dump());
    try {
      (void)parse_aero(object_reader(j, "aero", ctx));
      FAIL("accepted an unknown key");
    } catch (const invalid_input& e) {
      CHECK(e.field() == "aero.bogus");
      CHECK_THAT(e.what(), Contains("for this aero model"));
    }
  }
  const json unknown{{"model", "panel_method"}};
  try {
    (void)parse_aero(object_reader(unknown, "aero", ctx));
    FAIL("accepted an unknown model");
  } catch (const invalid_input& e) {
    CHECK(e.field() == "aero.model");
    for (std::string_view name : aero_list::names) CHECK_THAT(e.what(), Contains("\"" + std::string(name) + "\""));
  }
}

}  // namespace STORESEP_UNITY_ID
