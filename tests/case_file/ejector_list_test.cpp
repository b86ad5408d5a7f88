// The ejector models of a case file (io/case_file/ejector_list.hpp, io/case_file/ejectors/):
// every model's spec written back (ejector_json) and read again (parse_ejector) is the same
// spec bit for bit and a fixed point of the writer; "model" names the list's entries in order;
// a key the model's listing does not name is rejected with its key path.

#include <catch2/catch.hpp>

#include "storesep/io/case_file/detail/json.hpp"
#include "storesep/io/case_file/ejector_list.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

namespace {
using namespace storesep;
using namespace storesep::io::case_file;
using nlohmann::json;

ejector_spec read_ejector(const json& j) {
  const parse_context ctx{".", unit_system::si};
  return parse_ejector(object_reader(j, "ejector", ctx));
}

invalid_input error_of(const json& j) {
  try {
    (void)read_ejector(j);
  } catch (const invalid_input& e) {
    return e;
  }
  FAIL("no error for " << j.dump());
  return invalid_input("(no error)", "", "");
}
}  // namespace

TEST_CASE("Every ejector model's spec round-trips through its one listing", "[case_file][schema][ejector]") {
  initial_separation_spec separation{{0.1, -0.2, 0.3}, {1.5, 0.0, 3.048}, {0.01, -0.02, 0.03}};
  piston_spec constant;
  constant.name = "fwd";
  constant.station = 1.24;
  constant.height_above_axis = 0.2;
  constant.lateral = -0.05;
  constant.direction_B = {0.0, 0.5, 0.75};
  constant.force = 10675.7;
  constant.stroke = 0.1;
  piston_spec curve;
  curve.name = "piston 2";
  curve.station = 1.75;
  curve.height_above_axis = 0.2;
  curve.constant_force = false;
  curve.curve_argument = curve_argument_kind::time;
  curve.curve = {{0.0, 9600.0}, {0.05, 8000.0}};
  curve.stroke = 0.12;
  curve.measure = stroke_measure_kind::piston_axis;
  prescribed_motion_spec motion{{{0.0, 0, 0, 0, 0, 0, 0}, {0.1, 0.01, -0.02, 0.3, 0.001, -0.02, 0.003}},
                                velocity_estimate_kind::report_003_one_sided};
  const std::vector<ejector_spec> specs{no_ejector_spec{}, separation, pistons_spec{{constant, curve}},
                                        imposed_stroke_spec{0.257, 5.0}, motion};
  for (const ejector_spec& s : specs) {
    const json written = ejector_json(s);
    INFO(written.dump());
    CHECK(written["model"] == std::string(ejector_model_name(s)));
    const ejector_spec again = read_ejector(written);
    CHECK(again == s);
    CHECK(ejector_json(again).dump() == written.dump());
  }
  CHECK(specs.size() == ejector_list::size);  // one of each
}

TEST_CASE("An ejector's model is one of the list's names and its keys are the model's", "[case_file][schema][ejector]") {
  CHECK(ejector_list::names ==
        std::array<std::string_view, 5>{"none", "initial_separation", "pistons", "imposed_stroke", "prescribed_motion"});
  CHECK(read_ejector({{"model", "none"}}).index() == ejector_list::index_of("none"));

  const invalid_input bad_model = error_of({{"model", "springs"}});
  CHECK(bad_model.field() == "ejector.model");
  CHECK(bad_model.expected() ==
        "one of \"none\", \"initial_separation\", \"pistons\", \"imposed_stroke\", \"prescribed_motion\"");

  // A key of another model: rejected for this one, naming the accepted keys.
  const invalid_input other = error_of({{"model", "imposed_stroke"}, {"stroke", 0.2}, {"velocity", 5.0}, {"offset", {0, 0, 1}}});
  CHECK(other.field() == "ejector.offset");
  CHECK_THAT(other.expected(), Catch::Contains("for this ejector model") && Catch::Contains("stroke, velocity"));

  const json piston = {{"station", 1.0}, {"height_above_axis", 0.1}, {"force", 100.0}, {"stroke", 0.1}};
  json misspelt = piston;
  misspelt["strok_measure"] = "pylon_z";
  CHECK(error_of({{"model", "pistons"}, {"pistons", {piston, misspelt}}}).field() == "ejector.pistons[1].strok_measure");
  CHECK(std::get<pistons_spec>(read_ejector({{"model", "pistons"}, {"pistons", {piston, piston}}})).pistons[1].name ==
        "piston 2");
}

}  // namespace STORESEP_UNITY_ID
