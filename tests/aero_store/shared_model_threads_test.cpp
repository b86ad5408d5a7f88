// One slender-body model in an aircraft flowfield serves two trajectories on two threads at
// once (STYLE section 4: the model is immutable, the scratch is the system's, one per
// trajectory). The two threaded runs must reproduce the same two runs done one after the other
// bit for bit, every recorded state: any scratch shared between the threads would mix the
// stations of one store into the other's loads and change the trajectories.
// Checked once under ThreadSanitizer as well (a data race there is a failure even when the
// numbers happen to agree); with -DSTORESEP_TEST_SHARED_SCRATCH both trajectories share one
// scratch, and ThreadSanitizer reports the race (the control that the test can fail).
#include <cstring>
#include <numbers>
#include <thread>
#include <vector>

#include "storesep/aero/aircraft/aircraft_flowfield.hpp"
#include "storesep/aero/aircraft/wlad_configuration.hpp"
#include "storesep/aero/slender_body_aero.hpp"
#include "storesep/aero/store/generic_store.hpp"
#include "storesep/loads/forward_hooks.hpp"
#include "storesep/simulator.hpp"
#include "support/helpers.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;

namespace {
using field_t = aero::aircraft::aircraft_flowfield;
using model_t = aero::slender_body_aero<double, field_t>;

/// An aero policy that refers to one shared model (what many trajectories against one model
/// look like); its hooks and workspace are the model's (loads/forward_hooks.hpp).
class shared_model : public forward_hooks<shared_model, double> {
 public:
  using policy_kind = aero_model_tag;
  using workspace = model_t::workspace;
  shared_model() = default;
  explicit shared_model(const model_t& m) : model_(&m) {}
  aero_coefficients<double> coefficients(const load_query<double>& q, workspace& ws) const {
#ifdef STORESEP_TEST_SHARED_SCRATCH
    // Control: one scratch for every trajectory, as the model's mutable members were before;
    // the threaded runs then race (ThreadSanitizer) and mix their stations.
    static workspace shared = model_->make_workspace();
    (void)ws;
    return model_->coefficients(q, shared);
#else
    return model_->coefficients(q, ws);
#endif
  }
  aero_coefficients<double> coefficients(const load_query<double>& q) const { return model_->coefficients(q); }
  workspace make_workspace() const { return model_->make_workspace(); }
  reference_geometry<double> reference() const { return model_->reference(); }
  const model_t& inner() const { return *model_; }

 private:
  const model_t* model_ = nullptr;
};

struct shared_policies : default_policies<double> {
  using aero_model = shared_model;
};

flight_condition<double> flight() {
  flight_condition<double> f;
  f.airspeed = 170.0;
  f.speed_of_sound = 340.0;  // M 0.5
  f.density = 1.0;
  f.angle_of_attack = 4.0 * std::numbers::pi / 180.0;
  return f;
}

/// The generic store under the WL/AD pylon, in the coarse WL/AD lattice at M 0.5, α 4°.
model_t flagship_model() {
  const aero::aircraft::wlad_dimensions d;
  aero::aircraft::wlad_options o;
  o.wing_chordwise_panels = 6;
  o.wing_spanwise_panels = 12;
  o.pylon_chordwise_panels = 4;
  o.pylon_spanwise_panels = 3;
  const aero::aircraft::aircraft_model aircraft(aero::aircraft::wlad_wing_pylon(o), 0.5);
  const flight_condition<double> f = flight();
  aero::carriage_placement carriage;
  carriage.cg_A = d.store_cg_at_carriage_A();
  return model_t(aero::generic_store_geometry(), 0.3, carriage, aircraft.flowfield(f.airspeed, f.angle_of_attack));
}

/// Every accepted state of one trajectory, as flat arrays, and how the run ended.
struct trajectory {
  std::vector<flat_state<double>> states;
  run_status status = run_status::stopped_by_monitor;
};

/// Two different trajectories: released from carriage, and with an initial pitch rate. (No
/// Catch2 assertion in here: it runs on the test's threads.)
trajectory run_one(const model_t& model, double initial_pitch_rate) {
  simulator<shared_policies> sim({.store = test::generic_store(),
                                  .flight = flight(),
                                  .aero = shared_model(model),
                                  .step_controller = stepping::fixed_step<double>(1e-3)});
  rigid_body_state<double> x0 = model.carriage().carriage_state(flight());
  x0.w_WB_B.y() = initial_pitch_rate;
  run_options o;
  o.end_time = 0.15;
  trajectory out;
  out.status = sim.run(x0, o, [&](const step_sample<double>& s) { out.states.push_back(to_flat(s.state)); }).status;
  return out;
}

bool bit_identical(const trajectory& a, const trajectory& b) {
  if (a.states.size() != b.states.size()) return false;
  for (std::size_t i = 0; i < a.states.size(); ++i)
    if (std::memcmp(a.states[i].data(), b.states[i].data(), sizeof(double) * 13) != 0) return false;
  return true;
}
}  // namespace

TEST_CASE("One slender-body model in an aircraft flowfield serves two trajectories on two threads, bit-identical to the serial runs",
          "[aero_store][policy][threads]") {
  const model_t model = flagship_model();
  const trajectory serial_a = run_one(model, 0.0);
  const trajectory serial_b = run_one(model, 0.4);
  REQUIRE(serial_a.status == run_status::reached_end_time);
  REQUIRE(serial_b.status == run_status::reached_end_time);
  // The trajectories differ (else a mix-up between them could not show) and move through the
  // flowfield (the store drops several centimetres in 0.15 s).
  REQUIRE(serial_a.states.size() == 151);  // t = 0 and 150 steps of 1 ms
  REQUIRE(!bit_identical(serial_a, serial_b));
  CHECK(serial_a.states.back()(2) > 0.05);

  trajectory threaded_a, threaded_b;
  std::thread ta([&] { threaded_a = run_one(model, 0.0); });
  std::thread tb([&] { threaded_b = run_one(model, 0.4); });
  ta.join();
  tb.join();
  CHECK(bit_identical(threaded_a, serial_a));
  CHECK(bit_identical(threaded_b, serial_b));
}

}  // namespace STORESEP_UNITY_ID
