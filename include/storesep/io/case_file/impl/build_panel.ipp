#pragma once
// The definitions of case_file/build_panel.hpp (core/config.hpp): included by the header in the
// header-only form, compiled once in src/case_file_panel.cpp otherwise.

#include <chrono>
#include <memory>
#include <sstream>
#include <string>

#include "storesep/aero/panel/panel_aero.hpp"
#include "storesep/io/case_file/build.hpp"
#include "storesep/io/case_file/build_panel.hpp"
#include "storesep/io/case_file/build_slender_body.hpp"

namespace storesep::io::case_file {
namespace {
std::string fixed(double v, int digits) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(digits);
  os << v;
  return os.str();
}
}  // namespace

STORESEP_DECL aero::panel::paneling_options make_paneling_options(const panel_solver_spec& s) {
  aero::panel::paneling_options p;
  p.body.axial = s.paneling.body.axial;
  p.body.circumferential = s.paneling.body.circumferential;
  p.surface.chordwise = s.paneling.surface.chordwise;
  p.surface.spanwise = s.paneling.surface.spanwise;
  p.fins.thick = s.paneling.fins.thick;
  p.fins.thickness_ratio = s.paneling.fins.thickness_ratio;
  p.fins.chordwise = s.paneling.fins.chordwise;
  p.fins.spanwise = s.paneling.fins.spanwise;
  return p;
}

STORESEP_DECL aero::panel::panel_method_options make_panel_method_options(const panel_solver_spec& s) {
  aero::panel::panel_method_options o;
  o.far_field_factor = s.far_field_factor;
  o.pressure_kutta = s.pressure_kutta;
  o.threads = s.threads;
  o.max_panels = s.max_panels;
  return o;
}

STORESEP_DECL std::shared_ptr<const aero::panel::panel_aero> make_panel_aero(const case_spec& c,
                                                                             const flight_condition<double>& fc) {
  const panel_aero_spec& s = std::get<panel_aero_spec>(c.aero);
  const double mach = fc.mach();
  require(mach < 1.0, "flight.mach", mach, "a subsonic freestream (M < 1)",
          "the panel method is a subsonic (Prandtl-Glauert / Goethert) method");
  require(!s.solver.pressure_kutta, "aero.pressure_kutta", "true",
          "false with aero model \"panel\" (the moving-store solver has Morino's Kutta condition only)",
          "the slender-body flowfield \"panel\" (the aircraft alone) takes it");
  aero::panel::panel_aero_options o;
  o.paneling = make_paneling_options(s.solver);
  o.solver = make_panel_method_options(s.solver);
  o.cp = s.cp == panel_cp_rule::linear ? aero::panel::pressure_rule::linear : aero::panel::pressure_rule::isentropic;
  return std::make_shared<const aero::panel::panel_aero>(make_store_geometry(c.store), c.store.cg_from_nose,
                                                         s.axial_force_coefficient, make_carriage_placement(c.carriage),
                                                         make_aircraft(*c.aircraft), mach, o);
}

STORESEP_DECL aero_build panel_model::build(const settings_type& s, const case_spec& c,
                                            const flight_condition<double>& fc) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::shared_ptr<const aero::panel::panel_aero> m = make_panel_aero(c, fc);
  aero_build b;
  const aero::panel::aircraft_store_system& sys = m->system();
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  b.description = "3-D panel method: store (" + std::to_string(sys.store_panels()) + " panels) and aircraft (" +
                  std::to_string(sys.aircraft_panels()) + " panels) solved together at every pose, M " +
                  fixed(fc.mach(), 3) + ", " +
                  (s.cp == panel_cp_rule::linear ? "linear" : "isentropic") + " Cp, CA " +
                  fixed(s.axial_force_coefficient, 4) + "; blocks factorised in " +
                  fixed(dt, 3) + " s";
  // The supercritical warning now, for the runner's stderr and summary (the run repeats it).
  const rigid_body_state<double> carriage = make_carriage_placement(c.carriage).carriage_state(fc);
  const mass_properties<double> mp(1.0, Eigen::Matrix3d::Identity(), Eigen::Vector3d(-c.store.cg_from_nose, 0, 0));
  const run_context<double> ctx{fc, mp, carriage};
  for (std::string& w : m->validity_warnings(ctx)) b.warnings.push_back(std::move(w));
  b.aero = *m;
  return b;
}

}  // namespace storesep::io::case_file
