#pragma once
// The definitions of case_file/write.hpp (core/config.hpp): included by the header in the header-only
// form, compiled once in src/case_file_write.cpp otherwise.

#include "storesep/io/case_file/write.hpp"

#include <cmath>
#include <fstream>
#include <ostream>
#include <utility>
#include <variant>

#include "storesep/io/case_file/detail/json.hpp"
#include "storesep/io/case_file/detail/schema_archives.hpp"

namespace storesep::io::case_file {
namespace detail {

using json_t = nlohmann::json;

STORESEP_DECL json_t radians(double v) { return json_t{{"value", v}, {"unit", "rad"}}; }

STORESEP_DECL json_t radians_per_second(double v) { return json_t{{"value", v}, {"unit", "rad/s"}}; }

STORESEP_DECL json_t array3(const triple& t) { return json_t::array({t[0], t[1], t[2]}); }

STORESEP_DECL const char* profile_shape_name(profile_shape k) {
  switch (k) {
    case profile_shape::tangent_ogive_nose: return "tangent_ogive_nose";
    case profile_shape::conical_nose: return "conical_nose";
    case profile_shape::cylinder: return "cylinder";
    case profile_shape::frustum: return "frustum";
    case profile_shape::tangent_ogive_boattail: return "tangent_ogive_boattail";
  }
  return "cylinder";
}

STORESEP_DECL json_t profile_json(const std::vector<profile_segment_spec>& p) {
  json_t a = json_t::array();
  for (const profile_segment_spec& s : p) {
    json_t j{{"shape", profile_shape_name(s.shape)}, {"length", s.length}};
    if (s.shape != profile_shape::cylinder) j["radius"] = s.radius;
    a.push_back(j);
  }
  return a;
}

STORESEP_DECL json_t store_geometry_json(const store_geometry_spec& g) {
  json_t fins = json_t::array();
  for (const fin_set_spec& f : g.fins)
    fins.push_back(json_t{{"count", f.count},
                          {"orientation", f.orientation == fin_orientation::plus ? "+" : "x"},
                          {"root_chord", f.root_chord},
                          {"tip_chord", f.tip_chord},
                          {"semispan", f.semispan},
                          {"leading_edge_sweep", radians(f.leading_edge_sweep)},
                          {"root_leading_edge_station", f.root_leading_edge_station}});
  return json_t{{"body", profile_json(g.body)}, {"fins", fins}};
}

STORESEP_DECL const char* spacing_name(spacing_kind k) {
  switch (k) {
    case spacing_kind::uniform: return "uniform";
    case spacing_kind::cosine: return "cosine";
    case spacing_kind::half_cosine_tip: return "half_cosine_tip";
  }
  return "uniform";
}

STORESEP_DECL json_t airfoil_json(const airfoil_spec& a) {
  json_t j;
  j["thickness"] = a.thickness == thickness_form::naca_64a          ? "naca_64a"
                   : a.thickness == thickness_form::naca_four_digit ? "naca_four_digit"
                                                                    : "ogive_flat_ogive";
  j["thickness_ratio"] = a.thickness_ratio;
  if (a.thickness == thickness_form::naca_four_digit) j["closed_trailing_edge"] = a.closed_trailing_edge;
  if (a.thickness == thickness_form::ogive_flat_ogive) {
    j["nose_fraction"] = a.nose_fraction;
    j["tail_fraction"] = a.tail_fraction;
  }
  j["camber"] = a.camber == camber_form::none ? "none" : "naca_four_digit";
  if (a.camber == camber_form::naca_four_digit) {
    j["max_camber"] = a.max_camber;
    j["max_camber_position"] = a.max_camber_position;
  }
  return j;
}

STORESEP_DECL json_t aircraft_json(const aircraft_spec& a) {
  json_t surfaces = json_t::array();
  for (const surface_spec& s : a.surfaces) {
    json_t sections = json_t::array();
    for (const section_spec& c : s.sections)
      sections.push_back(json_t{{"leading_edge_A", array3(c.leading_edge_A)},
                                {"chord", c.chord},
                                {"incidence", radians(c.incidence)},
                                {"airfoil", airfoil_json(c.airfoil)}});
    surfaces.push_back(json_t{{"name", s.name},
                              {"kind", s.kind == surface_kind_spec::wing ? "wing" : "pylon"},
                              {"mirrored", s.mirrored},
                              {"sections", sections},
                              {"chordwise_panels", s.chordwise_panels},
                              {"spanwise_panels", s.spanwise_panels},
                              {"chordwise_spacing", spacing_name(s.chordwise_spacing)},
                              {"spanwise_spacing", spacing_name(s.spanwise_spacing)}});
  }
  json_t bodies = json_t::array();
  for (const aircraft_body_spec& b : a.bodies)
    bodies.push_back(json_t{{"name", b.name},
                            {"kind", b.kind == body_kind_spec::fuselage ? "fuselage"
                                     : b.kind == body_kind_spec::rack   ? "rack"
                                                                        : "store"},
                            {"profile", profile_json(b.profile)},
                            {"nose_A", array3(b.nose_A)},
                            {"nose_direction_A", array3(b.nose_direction_A)},
                            {"incidence_doublets", b.incidence_doublets}});
  const aircraft_options_spec& o = a.options;
  return json_t{{"surfaces", surfaces},
                {"bodies", bodies},
                {"reference_area", a.reference_area},
                {"options",
                 {{"vortex_core_fraction", o.vortex_core_fraction},
                  {"thickness_sources", o.thickness_sources},
                  {"fuselage_images", o.fuselage_images},
                  {"body_sources", o.body_sources == body_source_kind::surface_tangency ? "surface_tangency" : "slender_body"},
                  {"body_segments", o.body_segments}}}};
}

STORESEP_DECL const char* flowfield_name(flowfield_kind k) {
  switch (k) {
    case flowfield_kind::uniform: return "uniform";
    case flowfield_kind::vortex_lattice: return "vortex_lattice";
    case flowfield_kind::grid: return "grid";
    case flowfield_kind::panel: return "panel";
    case flowfield_kind::full_potential: return "full_potential";
  }
  return "grid";
}

}  // namespace detail
STORESEP_DECL const char* flowfield_model_name(flowfield_kind k) { return detail::flowfield_name(k); }

STORESEP_DECL nlohmann::json aero_json(const aero_spec& s) {
  nlohmann::json a = std::visit([](const auto& m) { return detail::schema_writer::written(m); }, s);
  a["model"] = std::string(aero_model_name(s));
  return a;
}

STORESEP_DECL void grid_table_model::describe(std::ostream& out, const settings_type& s) {
  out << (s.captive_trajectory ? " (captive-trajectory mode)" : "");
}

STORESEP_DECL void slender_body_model::describe(std::ostream& out, const settings_type& s) {
  out << ", CA " << s.axial_force_coefficient << " (the one aerodynamic input, report 002)";
}

STORESEP_DECL void describe_aero(std::ostream& out, const aero_spec& s) {
  out << aero_model_name(s) << (aero_damping(s) ? " + rate damping" : "");
  aero_list::for_each([&](auto entry) {
    using M = typename decltype(entry)::type;
    if constexpr (requires { M::describe(out, std::declval<const typename M::settings_type&>()); })
      if (const auto* m = std::get_if<typename M::settings_type>(&s)) M::describe(out, *m);
  });
}

STORESEP_DECL nlohmann::json controller_json(const controller_spec& s) {
  nlohmann::json c = std::visit([](const auto& k) { return detail::schema_writer::written(k); }, s);
  c["model"] = std::string(controller_name(s));
  return c;
}

STORESEP_DECL nlohmann::json ejector_json(const ejector_spec& s) {
  nlohmann::json e = std::visit([](const auto& k) { return detail::schema_writer::written(k); }, s);
  e["model"] = std::string(ejector_model_name(s));
  return e;
}

STORESEP_DECL nlohmann::json integrator_json(const integrator_spec& s) {
  if (!s.self_control) return s.name;
  nlohmann::json j = detail::schema_writer::written(*s.self_control);
  j["name"] = s.name;
  return j;
}

STORESEP_DECL std::string controller_summary(const controller_spec& s) {
  return std::string(controller_name(s)) + " (" +
         std::visit([](const auto& k) { return detail::schema_printer::printed(k); }, s) + ")";
}

STORESEP_DECL std::string integrator_summary(const integrator_spec& s) {
  if (!s.self_control) return s.name;
  return s.name + " (" + detail::schema_printer::printed(*s.self_control) + ", its own step control)";
}

STORESEP_DECL nlohmann::json to_json(const case_spec& c) {
  using detail::json_t;
  json_t j;
  j["schema"] = schema_name;
  j["name"] = c.name;
  j["description"] = c.description;
  j["units"] = "SI";

  json_t store;
  store["mass"] = c.store.mass;
  store["cg_from_nose"] = c.store.cg_from_nose;
  store["inertia"] = json_t{{"Ixx", c.store.Ixx}, {"Iyy", c.store.Iyy}, {"Izz", c.store.Izz},
                            {"Ixy", c.store.Ixy}, {"Ixz", c.store.Ixz}, {"Iyz", c.store.Iyz}};
  if (c.store.mathematical_body) store["mathematical_body"] = true;
  store["reference"] = json_t{{"area", c.store.reference_area}, {"length", c.store.reference_length}};
  if (c.store.radius) store["radius"] = *c.store.radius;
  if (c.store.length) store["length"] = *c.store.length;
  if (c.store.geometry) store["geometry"] = detail::store_geometry_json(*c.store.geometry);
  j["store"] = store;

  j["carriage"] = json_t{{"attitude", {{"psi", detail::radians(c.carriage.psi)},
                                       {"theta", detail::radians(c.carriage.theta)},
                                       {"phi", detail::radians(c.carriage.phi)}}}};
  if (c.carriage.cg_A) j["carriage"]["cg_A"] = detail::array3(*c.carriage.cg_A);

  json_t flight;
  switch (c.flight.input) {
    case freestream_input::density_airspeed_mach:
      flight["density"] = c.flight.density;
      flight["airspeed"] = c.flight.airspeed;
      flight["mach"] = c.flight.mach;
      break;
    case freestream_input::density_speed_of_sound_airspeed:
      flight["density"] = c.flight.density;
      flight["speed_of_sound"] = c.flight.speed_of_sound;
      flight["airspeed"] = c.flight.airspeed;
      break;
    case freestream_input::altitude_mach:
      flight["altitude"] = c.flight.altitude;
      flight["mach"] = c.flight.mach;
      break;
    case freestream_input::altitude_airspeed:
      flight["altitude"] = c.flight.altitude;
      flight["airspeed"] = c.flight.airspeed;
      break;
  }
  flight["angle_of_attack"] = detail::radians(c.flight.angle_of_attack);
  flight["sideslip"] = detail::radians(c.flight.sideslip);
  flight["flight_path_angle"] = detail::radians(c.flight.flight_path_angle);
  if (c.flight.gravity) flight["gravity"] = *c.flight.gravity;
  j["flight"] = flight;

  j["ejector"] = ejector_json(c.ejector);

  j["aero"] = aero_json(c.aero);
  if (c.aero_step) {
    j["aero"]["step"] = c.aero_step->step;
    j["aero"]["step_rule"] = c.aero_step->rule == aero_step_rule::hold ? "hold" : "linear";
  }
  if (c.aircraft) j["aircraft"] = detail::aircraft_json(*c.aircraft);

  j["integrator"] = integrator_json(c.integrator);
  if (c.step_controller) j["step_controller"] = controller_json(*c.step_controller);

  if (c.constraint) {
    json_t k;
    auto axes = [](const std::array<bool, 3>& h) {
      json_t a = json_t::array();
      for (int i = 0; i < 3; ++i)
        if (h[static_cast<std::size_t>(i)]) a.push_back(std::string(1, static_cast<char>('x' + i)));
      return a;
    };
    k["hold_translation"] = axes(c.constraint->hold_translation);
    k["hold_rotation"] = axes(c.constraint->hold_rotation);
    if (std::isfinite(c.constraint->release_time)) k["release_time"] = c.constraint->release_time;
    if (std::isfinite(c.constraint->release_displacement)) k["release_displacement"] = c.constraint->release_displacement;
    j["constraint"] = k;
  }

  json_t term;
  term["end_time"] = c.termination.end_time;
  if (std::isfinite(c.termination.max_distance_from_carriage))
    term["max_distance_from_carriage"] = c.termination.max_distance_from_carriage;
  if (std::isfinite(c.termination.max_step)) term["max_step"] = c.termination.max_step;
  term["min_step"] = c.termination.min_step;
  term["event_tolerance"] = c.termination.event_tolerance;
  term["max_steps"] = c.termination.max_steps;
  j["termination"] = term;

  j["output"] = json_t{{"directory", c.output.directory},
                       {"every_n_steps", c.output.every_n_steps},
                       {"min_interval", c.output.min_interval},
                       {"units", to_string(c.output.units)},
                       {"plots", c.output.plots},
                       {"max_bytes", c.output.max_bytes}};
  return j;
}

STORESEP_DECL void write_case_file(const case_spec& c, const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  out << to_json(c).dump(2) << "\n";
  if (!out) throw std::runtime_error("error writing " + file.string());
}

}  // namespace storesep::io::case_file
