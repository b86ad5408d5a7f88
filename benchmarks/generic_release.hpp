#pragma once
// The whole-trajectory problem of issue 4 §6: the WL/AD generic store (report 003 Table 1 mass
// properties and two-piston ejector, as in examples/cases/generic_store_release.json) released
// from the WL/AD wing + pylon (`wlad_configuration.hpp`) at report 003 D.5's flight condition
// (M 0.95, V 961.3 ft/s, ρ 0.0010292 slug/ft³, wing at α = 0), integrated for 0.5 s with classic
// RK4 at a fixed Δt, with one of four aero models:
//   none            ejectors and gravity only;
//   freestream      slender-body store loads in a uniform flowfield (no aircraft);
//   lattice direct  slender-body loads in the vortex-lattice flowfield, evaluated directly;
//   lattice grid    the same through the precomputed grid (`flowfield_grid.hpp`).
// The axial-force coefficient CA = 0.3 is an assumed value (report 002's one input; the store's
// measured CA is not in the open literature). M 0.95 is above the configuration's critical Mach
// (critical_mach.hpp): the loads are outside the method's validity there, the cost is what is
// measured.
#include <memory>

#include "storesep/aero/aircraft/aircraft_flowfield.hpp"
#include "storesep/aero/aircraft/flowfield_grid.hpp"
#include "storesep/aero/aircraft/wlad_configuration.hpp"
#include "storesep/aero/flowfield/uniform_flowfield.hpp"
#include "storesep/aero/slender_body_aero.hpp"
#include "storesep/aero/store/generic_store.hpp"
#include "storesep/core/euler_angles.hpp"
#include "storesep/core/units.hpp"
#include "storesep/ejectors/generic_store_ejector.hpp"
#include "storesep/simulator.hpp"

namespace storesep::bench::release {

constexpr double mach = 0.95;
constexpr double axial_force_coefficient = 0.3;  // CA, assumed (see the file comment)
constexpr double end_time = 0.5;                 // [s] (issue 4 §6)
constexpr double step = 1e-3;                    // Δt [s]: BM_GenericRelease_StepConvergence compares Δt/4
constexpr double grid_spacing = 0.1;             // grid node spacing [m]

/// Report 003 D.5: M 0.95, V = 961.3 ft/s, ρ = 0.0010292 slug/ft³, α = β = 0.
inline flight_condition<double> flight() {
  flight_condition<double> f;
  f.density = 0.0010292 * units::slug_per_foot3;
  f.airspeed = units::feet(961.3);
  f.speed_of_sound = f.airspeed / mach;
  return f;
}

/// Report 003 Table 1: 2000 lbf, Ixx 20, Iyy = Izz 360 slug ft², CG 4.65 ft aft of the nose
/// (the nose tip is the reference point, as the pistons and the slender-body model need).
inline mass_properties<double> store() {
  using namespace units;
  return mass_properties<double>::from_products(lbf(2000.0) / standard_gravity, slug_ft2(20),
                                                slug_ft2(360), slug_ft2(360), 0, 0, 0,
                                                Eigen::Vector3d(-feet(4.65), 0, 0));
}

/// The WL/AD wing + pylon lattice (default panelling), factorised for M 0.95.
inline aero::aircraft::aircraft_model aircraft() {
  return aero::aircraft::aircraft_model(aero::aircraft::wlad_wing_pylon(), mach);
}
inline aero::aircraft::aircraft_flowfield aircraft_flowfield(const aero::aircraft::aircraft_model& m) {
  return m.flowfield(flight().airspeed, 0.0);
}

/// The box the store sweeps in 0.5 s: its length fore and aft plus 0.5 m of aft drift, 2.5 m of
/// drop and ± 0.5 m sideways (BM_GenericRelease_StepConvergence reports the excursions: in the
/// lattice flowfield the CG falls 2.0 m, drifts 0.2 m aft and 0.4 m sideways), with a 0.35 m
/// margin. The margin exceeds the store radius (against store_path_box's advice) so that the
/// upper fins' control points, 0.25–0.3 m above the axis at carriage, are inside the box: with
/// the 0.1 m default they fall back to direct evaluation for the first ~0.1 s, which cost 3× the
/// whole grid trajectory. The price is interpolation across the pylon's lower-edge vortex near
/// carriage; BM_GenericRelease_StepConvergence measures it (grid vs direct trajectory).
inline aero::aircraft::grid_box path_box() {
  const aero::aircraft::wlad_dimensions d;
  return aero::aircraft::store_path_box(d.store_cg_at_carriage_A(), d.store_length, 2.5, 0.5, 0.5, 0.35);
}
inline aero::aircraft::flowfield_grid<aero::aircraft::aircraft_flowfield> grid(
    const aero::aircraft::aircraft_flowfield& f, double spacing = grid_spacing) {
  return {f, path_box(), spacing};
}

inline aero::carriage_placement carriage() {
  aero::carriage_placement c;
  c.cg_A = aero::aircraft::wlad_dimensions{}.store_cg_at_carriage_A();
  return c;
}

template <class Flowfield>
aero::slender_body_aero<double, Flowfield> store_aero(std::shared_ptr<const Flowfield> f) {
  return {aero::generic_store_geometry(), axial_force_coefficient, carriage(), std::move(f)};
}

template <class Aero>
struct policies : default_policies<double> {
  using aero_model = Aero;
  using ejector = ejectors::piston_ejector<double>;
};
struct no_aero_policies : default_policies<double> {
  using ejector = ejectors::piston_ejector<double>;
};

template <class Aero>
simulator<policies<Aero>> make_simulator(Aero a, double dt = step) {
  return simulator<policies<Aero>>({.store = store(),
                                    .flight = flight(),
                                    .aero = std::move(a),
                                    .ejector = ejectors::generic_store_ejector<double>(0.33),
                                    .step_controller = stepping::fixed_step<double>(dt)});
}
inline simulator<no_aero_policies> make_no_aero_simulator(double dt = step) {
  return simulator<no_aero_policies>({.store = store(),
                                      .flight = flight(),
                                      .ejector = ejectors::generic_store_ejector<double>(0.33),
                                      .step_controller = stepping::fixed_step<double>(dt)});
}

inline run_options options() {
  run_options o;
  o.end_time = end_time;
  return o;
}

/// Final pitch attitude θ [rad] (3-2-1 Euler angles of q_WB) of a run.
inline double final_pitch(const run_result<double>& r) { return euler_angles(r.state.q_WB).theta; }

}  // namespace storesep::bench::release
