// The three archives a settings listing runs through (core/schema.hpp,
// io/case_file/detail/schema_archives.hpp): every kind of field read, written back and read
// again to the same struct; defaults kept when absent; the bad value and the unknown key named
// by their key path; and the policies' own listings (every controller of controller_list, the
// self-controlled integrators' settings) round-tripped from non-default values.

#include <catch2/catch.hpp>

#include "storesep/io/case_file/controller_list.hpp"
#include "storesep/io/case_file/detail/schema_archives.hpp"
#include "storesep/io/case_file/policy_catalogue.hpp"
#include "storesep/io/case_file/registry.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

namespace {
using namespace storesep;
using namespace storesep::io::case_file;
using nlohmann::json;
using schema::dimension;

enum class shade { light, dark };

struct leg {
  double length = 1.0;
  std::string name;
  bool operator==(const leg&) const = default;
  template <class A>
  void serialize(A& a, std::size_t index) {
    a.text("name", name);
    if constexpr (A::reading)
      if (name.empty()) name = "leg " + std::to_string(index + 1);
    a.required("length", length, dimension::length, schema::positive, "a length > 0");
  }
};

struct inner {
  double angle = 0.1;
  bool operator==(const inner&) const = default;
  template <class A>
  void serialize(A& a) {
    a.optional("angle", angle, dimension::angle, schema::finite, "a finite angle");
  }
};

struct everything {
  double mass = 0;
  double speed = 3.0;
  std::optional<double> radius;
  bool on = false;
  std::array<double, 3> rates{0, 0, 0};
  shade colour = shade::light;
  std::string label = "x";
  int count = 4;
  inner nested{};
  std::optional<inner> extra;
  std::vector<leg> legs;
  bool operator==(const everything&) const = default;
  template <class A>
  void serialize(A& a) {
    a.required("mass", mass, dimension::mass, schema::positive, "a mass > 0");
    a.optional("speed", speed, dimension::velocity, schema::non_negative, "a speed >= 0");
    a.maybe("radius", radius, dimension::length, schema::positive, "a radius > 0");
    a.flag("on", on);
    a.triple("rates", rates, dimension::angular_velocity);
    a.choice("colour", colour, {{"light", shade::light}, {"dark", shade::dark}});
    a.text("label", label);
    a.integer("count", count, 1);
    a.optional_object("nested", nested, "an object {\"angle\"}");
    a.maybe_object("extra", extra, "an object {\"angle\"}");
    a.list("legs", legs, "a leg object");
  }
};

everything read(const json& j, unit_system units = unit_system::si) {
  const parse_context ctx{".", units};
  object_reader r(j, "thing", ctx);
  everything e;
  storesep::io::case_file::detail::read_settings(r, e);
  return e;
}

std::string field_of(const json& j) {
  try {
    (void)read(j);
  } catch (const invalid_input& e) {
    return e.field();
  }
  return "(no error)";
}
}  // namespace

TEST_CASE("A settings listing reads every kind of field, converting units, and writes it back to the same struct",
          "[case_file][schema]") {
  const json j = {{"mass", {{"value", 2.0}, {"unit", "slug"}}},
                  {"radius", 0.25},
                  {"on", true},
                  {"rates", {10.0, 0.0, -20.0}},  // plain angular rates are deg/s
                  {"colour", "dark"},
                  {"label", "tank"},
                  {"count", 7},
                  {"extra", {{"angle", 90.0}}},
                  {"legs", {{{"length", 2.0}}, {{"name", "aft"}, {"length", {{"value", 12}, {"unit", "in"}}}}}}};
  const everything e = read(j);
  CHECK(e.mass == Approx(2.0 * units::slug).epsilon(1e-15));
  CHECK(e.speed == 3.0);  // absent: the default
  REQUIRE(e.radius);
  CHECK(*e.radius == 0.25);
  CHECK(e.on);
  CHECK(e.rates[0] == Approx(units::degrees(10.0)).epsilon(1e-15));
  CHECK(e.rates[2] == Approx(units::degrees(-20.0)).epsilon(1e-15));
  CHECK(e.colour == shade::dark);
  CHECK(e.label == "tank");
  CHECK(e.count == 7);
  CHECK(e.nested.angle == 0.1);  // absent object: its defaults
  REQUIRE(e.extra);
  CHECK(e.extra->angle == Approx(units::degrees(90.0)).epsilon(1e-15));
  REQUIRE(e.legs.size() == 2);
  CHECK(e.legs[0].name == "leg 1");
  CHECK(e.legs[1].length == Approx(12 * units::inch).epsilon(1e-15));

  // Written in SI (angles with their unit), read again: the same struct bit for bit, and a
  // fixed point of the writer.
  const json written = storesep::io::case_file::detail::schema_writer::written(e);
  CHECK(read(written) == e);
  CHECK(storesep::io::case_file::detail::schema_writer::written(read(written)).dump() == written.dump());
  // The summary printer names every field, SI.
  const std::string line = storesep::io::case_file::detail::schema_printer::printed(e);
  CHECK_THAT(line, Catch::Contains("mass 29.18") && Catch::Contains("colour dark") && Catch::Contains("legs 2 item(s)") &&
                       Catch::Contains("extra.angle 1.5707"));
}

TEST_CASE("A settings listing names the bad value and the unknown key by their path", "[case_file][schema]") {
  const json good = {{"mass", 1.0}, {"legs", {{{"length", 1.0}}}}};
  REQUIRE(field_of(good) == "(no error)");
  auto with = [&](const char* key, json v) {
    json j = good;
    j[key] = std::move(v);
    return field_of(j);
  };
  CHECK(with("mass", -1.0) == "thing.mass");
  CHECK(with("radius", 0.0) == "thing.radius");
  CHECK(with("colour", "blue") == "thing.colour");
  CHECK(with("count", 0) == "thing.count");
  CHECK(with("rates", {1.0, 2.0}) == "thing.rates");
  CHECK(with("legs", json::array()) == "thing.legs");
  CHECK(with("legs", {{{"length", -1.0}}}) == "thing.legs[0].length");
  CHECK(with("legs", {{{"length", 1.0}, {"lenght", 2.0}}}) == "thing.legs[0].lenght");
  CHECK(with("nested", {{"angel", 1.0}}) == "thing.nested.angel");
  CHECK(with("wieght", 1.0) == "thing.wieght");
  json j = good;
  j.erase("mass");
  CHECK(field_of(j) == "thing.mass");
}

TEST_CASE("Every controller of controller_list and the self-controlled integrators' settings round-trip through their listing",
          "[case_file][schema]") {
  const parse_context ctx{".", unit_system::si};
  auto round_trip = [&](const auto& settings) {
    using T = std::decay_t<decltype(settings)>;
    const json written = storesep::io::case_file::detail::schema_writer::written(settings);
    object_reader r(written, "step_controller", ctx);
    T again{};
    storesep::io::case_file::detail::read_settings(r, again);
    INFO(written.dump());
    CHECK(again == settings);
  };
  stepping::fixed_step_settings fixed{2.5e-4};
  stepping::error_controlled_settings error;
  error.tolerance = {1e-7, 2e-7, 3e-7, 4e-7, 5e-7};
  error.safety = 0.8;
  stepping::angular_rate_limit_settings rate{0.02, 5e-3};
  stepping::fuzzy_controller_settings fuzzy;
  fuzzy.dt_min = 2e-4;
  fuzzy.initial_dt = 3e-4;
  fuzzy.cm_alpha = -1.5;
  fuzzy.weights.pitching = 3.0;
  stepping::inverse_rate_settings inverse;
  inverse.gain = 0.03;
  inverse.weights.axial = 0.5;
  self_control_settings self{{1e-9, 1e-8}, 2e-5};
  round_trip(fixed);
  round_trip(error);
  round_trip(rate);
  round_trip(fuzzy);
  round_trip(inverse);
  round_trip(self);
  // Each list entry's settings type is its controller's, and every name is distinct.
  controller_list::for_each([&](auto entry) {
    using C = typename decltype(entry)::type;
    STATIC_REQUIRE(std::is_constructible_v<C, const typename C::settings_type&>);
    CHECK(controller_list::index_of(entry.name) < controller_list::size);
  });
}

// The registry is made from the two lists and the types' traits (issue 9 items 1 and 6): every
// legal pair has a runner, no illegal one does. The count is independent of the registry: the
// catalogue counts the pairs its rules allow (self-controlled integrators once, without a
// controller), here checked against a count written out by hand for today's lists.
TEST_CASE("The case registry holds exactly the legal integrator x controller pairs of the two lists",
          "[case_file][schema][registry]") {
  using namespace storesep::io::case_file;
  const policy_registry& reg = case_registry();
  // 13 integrators: 3 self-controlled (one runner each), 10 steppers x 4 controllers that need
  // no error estimate, + error_controlled with the 4 steppers that have one.
  CHECK(legal_pair_count() == 3 + 10 * 4 + 4);
  CHECK(reg.entries().size() == legal_pair_count());
  for (const integrator_info& i : integrator_catalogue()) {
    INFO(i.name);
    CHECK((reg.find(i.name, "") != nullptr) == i.self_controlled);
    for (const controller_info& c : controller_catalogue())
      CHECK((reg.find(i.name, c.name) != nullptr) == incompatibility(i, &c).empty());
  }
  CHECK(reg.find("odeint_dense_dopri5", "") != nullptr);
  CHECK(reg.find("odeint_dense_dopri5", "fixed") == nullptr);
  CHECK(reg.find("classic_rk4", "error_controlled") == nullptr);
  CHECK(reg.find("odeint_dopri5", "error_controlled") != nullptr);
  CHECK(find_integrator("odeint_controlled_cash_karp54")->self_controlled);
  CHECK(find_integrator("dormand_prince54")->has_error_estimate);
  CHECK(find_controller("error_controlled")->requires_error_estimate);
  CHECK(find_controller("odeint_step_control") == nullptr);
}

}  // namespace STORESEP_UNITY_ID
