// What slender_body_aero checks before a run in an aircraft flowfield, and what it reports in
// run_result::warnings (issue 9, item 10): a flowfield computed at another α or β than the
// flight is an error before any work; a run that does not start at the carriage pose, and a
// flight above the configuration's critical Mach number, are warnings of the run's result,
// through the erased holder of the case files too.
#include <algorithm>
#include <numbers>
#include <string>

#include "storesep/aero/aircraft/aircraft_flowfield.hpp"
#include "storesep/aero/aircraft/critical_mach.hpp"
#include "storesep/aero/aircraft/flowfield_grid.hpp"
#include "storesep/aero/aircraft/wlad_configuration.hpp"
#include "storesep/aero/slender_body_aero.hpp"
#include "storesep/aero/store/generic_store.hpp"
#include "storesep/io/erased_policy.hpp"
#include "storesep/simulator.hpp"
#include "support/helpers.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;

namespace {
using field_t = aero::aircraft::aircraft_flowfield;
using model_t = aero::slender_body_aero<double, field_t>;
struct lattice_policies : default_policies<double> {
  using aero_model = model_t;
};
struct erased_policies : default_policies<double> {
  using aero_model = io::any_aero_model<double>;
};

flight_condition<double> flight_at(double mach, double alpha_deg) {
  flight_condition<double> f;
  f.speed_of_sound = 340.0;
  f.airspeed = mach * f.speed_of_sound;
  f.density = 1.0;
  f.angle_of_attack = alpha_deg * std::numbers::pi / 180.0;
  return f;
}

/// The coarse WL/AD lattice at Mach `mach`, its flowfield at (V, α, β).
field_t wlad_field(double mach, double V, double alpha, double beta = 0.0) {
  aero::aircraft::wlad_options o;
  o.wing_chordwise_panels = 6;
  o.wing_spanwise_panels = 12;
  o.pylon_chordwise_panels = 4;
  o.pylon_spanwise_panels = 3;
  return aero::aircraft::aircraft_model(aero::aircraft::wlad_wing_pylon(o), mach).flowfield(V, alpha, beta);
}

aero::carriage_placement wlad_carriage() {
  aero::carriage_placement c;
  c.cg_A = aero::aircraft::wlad_dimensions{}.store_cg_at_carriage_A();
  return c;
}

template <class Policies, class Aero>
simulator<Policies> make_sim(const flight_condition<double>& f, Aero aero) {
  return simulator<Policies>({.store = test::generic_store(),
                              .flight = f,
                              .aero = std::move(aero),
                              .step_controller = stepping::fixed_step<double>(1e-3)});
}

run_options short_run() {
  run_options o;
  o.end_time = 2e-3;
  return o;
}

/// The message of the invalid_input that `f` throws (empty when it throws none).
template <class F>
std::string invalid_input_message(F&& f) {
  try {
    f();
  } catch (const invalid_input& e) {
    return e.what();
  }
  return {};
}

bool has_warning(const run_result<double>& r, const std::string& part) {
  return std::any_of(r.warnings.begin(), r.warnings.end(),
                     [&](const std::string& w) { return w.find(part) != std::string::npos; });
}
}  // namespace

TEST_CASE("A flowfield computed at another incidence or sideslip than the flight is refused before the run, naming the key",
          "[aero_store][policy][checks]") {
  const auto f = flight_at(0.5, 4.0);
  const model_t at_zero(aero::generic_store_geometry(), 0.3, wlad_carriage(), wlad_field(0.5, f.airspeed, 0.0));
  auto sim = make_sim<lattice_policies>(f, at_zero);
  const auto x0 = wlad_carriage().carriage_state(f);
  const auto msg = invalid_input_message([&] { sim.run(x0, short_run()); });
  CHECK(msg.find("aero.flowfield.alpha") != std::string::npos);
  CHECK(msg.find("0.0698") != std::string::npos);  // the flight's 4° in rad, as the expected value

  const model_t yawed(aero::generic_store_geometry(), 0.3, wlad_carriage(),
                      wlad_field(0.5, f.airspeed, f.angle_of_attack, 0.02));
  auto sim_b = make_sim<lattice_policies>(f, yawed);
  CHECK(invalid_input_message([&] { sim_b.run(x0, short_run()); }).find("aero.flowfield.sideslip") !=
        std::string::npos);

  // The flowfield at the flight's own α, β (also through a grid, whose direct field states them) runs.
  const model_t right(aero::generic_store_geometry(), 0.3, wlad_carriage(), wlad_field(0.5, f.airspeed, f.angle_of_attack));
  auto ok = make_sim<lattice_policies>(f, right);
  CHECK(ok.run(x0, short_run()).status == run_status::reached_end_time);
  using grid_t = aero::aircraft::flowfield_grid<field_t>;
  const aero::aircraft::grid_box box{wlad_carriage().cg_A - Eigen::Vector3d(3.5, 0.5, 0.5),
                                     wlad_carriage().cg_A + Eigen::Vector3d(1.0, 0.5, 0.5)};
  const grid_t wrong_grid(wlad_field(0.5, f.airspeed, 0.0), box, Eigen::Array3i(2, 2, 2));
  struct grid_policies : default_policies<double> {
    using aero_model = aero::slender_body_aero<double, grid_t>;
  };
  auto sim_g = make_sim<grid_policies>(
      f, aero::slender_body_aero<double, grid_t>(aero::generic_store_geometry(), 0.3, wlad_carriage(), wrong_grid));
  CHECK(invalid_input_message([&] { sim_g.run(x0, short_run()); }).find("aero.flowfield.alpha") !=
        std::string::npos);
}

TEST_CASE("A lattice run that does not start at the carriage pose says so in run_result::warnings; one from carriage does not",
          "[aero_store][policy][checks]") {
  const auto f = flight_at(0.5, 4.0);
  const model_t m(aero::generic_store_geometry(), 0.3, wlad_carriage(), wlad_field(0.5, f.airspeed, f.angle_of_attack));
  const std::string away = "away from the carriage pose";
  auto from_carriage = make_sim<lattice_policies>(f, m);
  const auto r0 = from_carriage.run(wlad_carriage().carriage_state(f), short_run());
  CHECK(r0.warnings.empty());
  // rigid_body_state{} is level in W, 4° from the carriage attitude (the aircraft's α).
  auto from_default = make_sim<lattice_policies>(f, m);
  const auto r1 = from_default.run(rigid_body_state<double>{}, short_run());
  INFO(r1.warnings.size() << (r1.warnings.empty() ? "" : ": " + r1.warnings.front()));
  CHECK(has_warning(r1, away));
  CHECK(has_warning(r1, "0.0698"));  // the angle, rad
  // 1 cm below carriage, at the carriage attitude: a different problem too.
  rigid_body_state<double> low = wlad_carriage().carriage_state(f);
  low.p_WB_W.z() = 0.01;
  auto from_low = make_sim<lattice_policies>(f, m);
  CHECK(has_warning(from_low.run(low, short_run()), away));
  // In the freestream alone the start pose is any initial condition: no warning.
  struct free_policies : default_policies<double> {
    using aero_model = aero::slender_body_aero<double, aero::uniform_flowfield>;
  };
  auto free = make_sim<free_policies>(f, aero::slender_body_aero<double, aero::uniform_flowfield>(
                                             aero::generic_store_geometry(), 0.3, wlad_carriage(),
                                             aero::uniform_flowfield(f.airspeed)));
  CHECK(free.run(rigid_body_state<double>{}, short_run()).warnings.empty());
}

TEST_CASE("Above the configuration's critical Mach number the lattice run's result carries the compressibility warning, also through any_aero_model",
          "[aero_store][policy][checks][critical_mach]") {
  // The WL/AD wing's estimated critical Mach number is 0.82, lower with the pylon
  // (tests/aero_aircraft/critical_mach_test.cpp): M 0.95 is above it, M 0.5 below.
  const auto f = flight_at(0.95, 0.0);
  const field_t field = wlad_field(0.95, f.airspeed, 0.0);
  const double m_crit = aero::aircraft::estimate_critical_mach(field).mach_critical;
  REQUIRE(m_crit < 0.95);
  const model_t m(aero::generic_store_geometry(), 0.3, wlad_carriage(), field);
  auto sim = make_sim<lattice_policies>(f, m);
  const auto r = sim.run(wlad_carriage().carriage_state(f), short_run());
  INFO(r.warnings.size() << (r.warnings.empty() ? "" : ": " + r.warnings.front()));
  REQUIRE(r.warnings.size() == 1);
  CHECK(has_warning(r, "exceeds the configuration's estimated critical Mach"));
  auto erased = make_sim<erased_policies>(f, io::any_aero_model<double>(m));
  CHECK(erased.run(wlad_carriage().carriage_state(f), short_run()).warnings == r.warnings);

  const auto below = flight_at(0.5, 0.0);
  auto sim_low = make_sim<lattice_policies>(
      below, model_t(aero::generic_store_geometry(), 0.3, wlad_carriage(), wlad_field(0.5, below.airspeed, 0.0)));
  CHECK(sim_low.run(wlad_carriage().carriage_state(below), short_run()).warnings.empty());
}

}  // namespace STORESEP_UNITY_ID
