#pragma once
// A load query with the storage it refers to, for calling aero models directly in tests:
// the generic store in the report 003 D.5 flight condition, at carriage unless changed.
#include "support/helpers.hpp"
#include "storesep/loads/aero_coefficients.hpp"
#include "storesep/loads/load_query.hpp"

namespace storesep::test {

/// The generic store's reference area 2.18166 ft² and length 1.6667 ft (report 003 Table 1).
template <class Scalar = double>
reference_geometry<Scalar> generic_reference() {
  return {Scalar(2.18166 * units::foot * units::foot), Scalar(units::feet(1.6667))};
}

template <class Scalar = double>
struct query_fixture {
  Scalar t = Scalar(0);
  rigid_body_state<Scalar> state{};
  flight_condition<Scalar> flight = cast_flight(generic_flight());
  mass_properties<Scalar> store = generic_store().template cast<Scalar>();
  store_airflow<Scalar> airflow{};

  /// The query for the current state (the airflow is recomputed from it).
  load_query<Scalar> query() {
    airflow = compute_airflow(state, flight);
    return load_query<Scalar>{t, state, airflow, flight, store, 0,
                              std::span<const rigid_body_state<Scalar>>(&state, 1)};
  }

  static flight_condition<Scalar> cast_flight(const flight_condition<double>& f) {
    flight_condition<Scalar> g;
    g.density = Scalar(f.density);
    g.speed_of_sound = Scalar(f.speed_of_sound);
    g.airspeed = Scalar(f.airspeed);
    g.angle_of_attack = Scalar(f.angle_of_attack);
    g.sideslip = Scalar(f.sideslip);
    g.flight_path_angle = Scalar(f.flight_path_angle);
    g.gravity = Scalar(f.gravity);
    return g;
  }
};

/// Runs `f` and returns the invalid_input it throws (fails the test when it throws nothing).
template <class F>
invalid_input invalid_input_from(F&& f) {
  try {
    f();
  } catch (const invalid_input& e) {
    return e;
  }
  FAIL("expected invalid_input");
  return invalid_input("", "", "");
}

}  // namespace storesep::test
