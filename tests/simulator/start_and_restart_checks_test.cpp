// A termination criterion already met at the start, and restart text that cannot be a run's
// state (issue 8, items 8 and 9): the first stops the run at t0 with its status, the second is
// invalid_input naming the restart item, never length_error / bad_alloc or a silent NaN run.
#include <string>
#include <vector>

#include "simulator/loop_support.hpp"
#include "storesep/ejectors/initial_separation.hpp"
#include "storesep/core/restart_archive.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::test;

namespace {
struct offset_policies : loop_policies<> {
  using ejector = ejectors::initial_separation<double>;
};

/// Released 1 m below carriage (Pylon z), at rest relative to the pylon.
simulator<offset_policies> offset_simulator() {
  return simulator<offset_policies>(
      {.store = generic_store(), .flight = still_air(),
       .ejector = ejectors::initial_separation<double>(Eigen::Vector3d(0, 0, 1.0), Eigen::Vector3d::Zero()),
       .step_controller = stepping::fixed_step<double>(0.01)});
}

/// Replaces the whitespace-separated tokens [first, first + n) of the line starting with `item`.
std::string with_tokens(std::string text, const std::string& item, std::size_t first, std::size_t n,
                        const std::string& token) {
  const std::size_t line = text.find("\n" + item + " ");
  REQUIRE(line != std::string::npos);
  std::size_t at = line + 1;
  for (std::size_t k = 0; k <= first; ++k) at = text.find(' ', at) + 1;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t end = text.find_first_of(" \n", at);
    text.replace(at, end - at, token);
    at += token.size() + 1;
  }
  return text;
}
}  // namespace

TEST_CASE("A distance limit already exceeded at the start stops the run at t0 (issue 8 item 8)",
          "[simulator][termination]") {
  run_options o;
  o.max_distance_from_carriage = 0.5;  // the store starts 1 m away
  std::vector<seen_sample> seen;
  const run_result<double> r = offset_simulator().run(rigid_body_state<double>{}, o, sample_log<>{&seen});
  CHECK(r.status == run_status::reached_distance);
  CHECK(r.t == 0.0);
  CHECK(r.accepted_steps == 0);
  CHECK(r.state.p_WB_W.z() == 1.0);
  REQUIRE(r.events.size() == 1);
  CHECK(r.events[0].name == "distance from carriage reached");
  CHECK(r.events[0].t == 0.0);
  REQUIRE(seen.size() == 1);  // the start is shown once, as the last sample, at the event
  CHECK(seen[0].is_last);
  CHECK(seen[0].at_event);

  // Exactly at the limit counts as reached (the event's g <= 0, as in the loop); below it runs.
  o.max_distance_from_carriage = 1.0;
  CHECK(offset_simulator().run(rigid_body_state<double>{}, o).accepted_steps == 0);
  o.max_distance_from_carriage = 1.5;
  const run_result<double> later = offset_simulator().run(rigid_body_state<double>{}, o);
  CHECK(later.status == run_status::reached_distance);
  CHECK(later.t > 0.0);
}

TEST_CASE("Restored states with a bad quaternion and impossible counts are invalid_input (issue 8 item 9)",
          "[simulator][restart][invalid_input]") {
  using rk4_sim = simulator<loop_policies<>>;
  auto make = [] {
    return rk4_sim({.store = generic_store(), .flight = still_air(), .step_controller = stepping::fixed_step<double>(1e-3)});
  };
  run_options stop;
  stop.end_time = 0.1;
  stop.max_steps = 5;
  rk4_sim first = make();
  (void)first.run(rigid_body_state<double>{}, stop);
  const std::string text = first.checkpoint();
  run_options rest;
  rest.end_time = 0.1;
  CHECK_NOTHROW(make().resume(text, rest));

  // flat state: p (3), v (3), q (4), w (3)
  CHECK(field_of_error([&] { make().resume(with_tokens(text, "state", 6, 4, "0x0p+0"), rest); }) == "restart.state.q_WB");
  CHECK(field_of_error([&] { make().resume(with_tokens(text, "state", 6, 4, "0x1p+0"), rest); }) == "restart.state.q_WB");
  CHECK(field_of_error([&] { make().resume(with_tokens(text, "carriage", 6, 1, "0x1p+1"), rest); }) ==
        "restart.carriage.q_WB");
  CHECK(field_of_error([&] { make().resume(with_tokens(text, "h", 0, 1, "-0x1p-10"), rest); }) == "restart.h");
  // A count of events the text cannot hold: refused before the vector is sized.
  CHECK(field_of_error([&] { make().resume(with_tokens(text, "events", 0, 1, "18446744073709551615"), rest); }) ==
        "restart.events");
  CHECK(field_of_error([&] { make().resume(with_tokens(text, "events", 0, 1, "1000000000"), rest); }) ==
        "restart.events");

  // A string length beyond the text (after the format line every restart text starts with).
  const std::string format_line = std::string(io::restart_archive::format_tag) + " " +
                                  std::to_string(io::restart_archive::format_version) + "\n";
  io::restart_archive ar(format_line + "name 99999999999999 abc");
  std::string s;
  CHECK(field_of_error([&] { ar.string("name", s); }) == "restart.name");
  io::restart_archive ok(format_line + "name 3 abc");
  ok.string("name", s);
  CHECK(s == "abc");
}

}  // namespace STORESEP_UNITY_ID
