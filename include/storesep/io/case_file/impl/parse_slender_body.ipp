#pragma once
// The definitions of the slender-body sections of the case-file reader (core/config.hpp):
// included by parse.hpp in the header-only form, compiled once in src/case_file_parse.cpp otherwise.
//
// Reading the sections of report 002's engineering method from a case file: the store's
// geometry (`store.geometry`), the parent aircraft (`aircraft`), and the codecs of the
// `slender_body` aero model's listing (io/case_file/aero/slender_body.hpp: its flowfield
// `aero.flowfield` and quadrature order). Same rules as `parse.hpp`: every field is
// checked where it is read, the first bad one throws `invalid_input` with its key path
// ("store.geometry.fins[0].count", "aircraft.surfaces[0].sections[1].chord"), unknown keys are
// errors. Geometric consistency that needs the whole configuration (fins on the body, pylon
// roots on wing panel edges, the store clear of the pylon at carriage) is checked by
// `build_slender_body.hpp` before anything runs.
//
// (Declared in detail/json.hpp and aero/slender_body.hpp: they take the JSON reader `object_reader`.)

#include <cctype>
#include <cmath>
#include <numbers>
#include <ostream>
#include <string>

#include "storesep/io/case_file/detail/json.hpp"
#include "storesep/io/case_file/detail/schema_archives.hpp"
#include "storesep/io/case_file/parse.hpp"

namespace storesep::io::case_file {
namespace detail {
/// A required whole number in [lo, hi].
STORESEP_DECL int whole_number(object_reader& r, std::string_view key, int lo, int hi, std::string_view what,
                        std::optional<int> def = std::nullopt) {
  const std::string expected = std::string(what) + ": a whole number from " + std::to_string(lo) + " to " +
                               std::to_string(hi);
  const json* v = r.optional(key);
  if (!v) {
    if (def) return *def;
    throw invalid_input(r.key_path(key), "nothing (missing)", expected);
  }
  if (!v->is_number()) throw invalid_input(r.key_path(key), type_name(*v), expected);
  const double d = v->get<double>();
  if (!(d >= lo && d <= hi) || std::floor(d) != d) throw invalid_input(r.key_path(key), v->dump(), expected);
  return static_cast<int>(d);
}

/// A body-of-revolution profile: an array of segments laid end to end from the nose tip.
/// Checks what `body_of_revolution` would reject, with the case file's key paths.
STORESEP_DECL std::vector<profile_segment_spec> parse_profile(object_reader& r, std::string_view key) {
  const json& a = array_at(r, key, "an array of profile segments {\"shape\", \"length\", \"radius\"}, nose first");
  std::vector<profile_segment_spec> out;
  double current = 0.0;  // radius at the end of the profile so far
  for (std::size_t i = 0; i < a.size(); ++i) {
    object_reader s(a[i], r.key_path(key) + "[" + std::to_string(i) + "]", r.context(), "a profile segment object");
    profile_segment_spec p;
    p.shape = s.choice<profile_shape>("shape", {{"tangent_ogive_nose", profile_shape::tangent_ogive_nose},
                                                {"conical_nose", profile_shape::conical_nose},
                                                {"cylinder", profile_shape::cylinder},
                                                {"frustum", profile_shape::frustum},
                                                {"tangent_ogive_boattail", profile_shape::tangent_ogive_boattail}});
    const bool nose = p.shape == profile_shape::tangent_ogive_nose || p.shape == profile_shape::conical_nose;
    if (nose != (i == 0))
      throw invalid_input(s.key_path("shape"), type_name(a[i]["shape"]),
                          i == 0 ? "a nose (\"tangent_ogive_nose\" or \"conical_nose\") as the first segment"
                                 : "a segment after the nose (cylinder, frustum or tangent_ogive_boattail): only the first is a nose");
    p.length = s.checked("length", dimension::length, positive, "a segment length > 0");
    switch (p.shape) {
      case profile_shape::tangent_ogive_nose:
      case profile_shape::conical_nose:
        p.radius = s.checked("radius", dimension::length, positive, "the nose's base radius > 0");
        break;
      case profile_shape::cylinder:
        if (!(current > 0.0))
          throw invalid_input(s.key_path("shape"), "\"cylinder\" after a closed (zero-radius) end",
                              "a cylinder after a segment with a non-zero end radius");
        p.radius = current;
        break;
      case profile_shape::frustum:
        p.radius = s.checked("radius", dimension::length, non_negative, "an end radius >= 0 (0: a closed tail)");
        break;
      case profile_shape::tangent_ogive_boattail:
        p.radius = s.checked("radius", dimension::length,
                             [current](double v) { return std::isfinite(v) && v >= 0.0 && v < current; },
                             "an end radius >= 0 and below the current radius " +
                                 storesep::detail::to_text(current) + " m");
        break;
    }
    current = p.radius;
    s.finish(p.shape == profile_shape::cylinder ? "(a cylinder keeps the current radius)" : "");
    out.push_back(p);
  }
  return out;
}

STORESEP_DECL fin_set_spec parse_fin_set(object_reader f) {
  fin_set_spec s;
  s.count = whole_number(f, "count", 1, 8, "the number of fins in the set");
  const json& o = f.required("orientation", "the roll orientation \"+\" or \"x\"");
  const std::string on = o.is_string() ? o.get<std::string>() : std::string();
  if (on == "+" || on == "plus") s.orientation = fin_orientation::plus;
  else if (on == "x" || on == "cross" || on == "\xC3\x97") s.orientation = fin_orientation::cross;
  else
    throw invalid_input(f.key_path("orientation"), type_name(o),
                        "\"+\" (fins at 0, 90, ... deg from body z) or \"x\" (45 deg off)");
  s.root_chord = f.checked("root_chord", dimension::length, positive, "a root chord > 0");
  s.tip_chord = f.checked("tip_chord", dimension::length,
                          [&](double v) { return std::isfinite(v) && v >= 0.0 && v <= s.root_chord * (1 + 1e-12); },
                          "a tip chord >= 0 and no longer than the root chord");
  s.semispan = f.checked("semispan", dimension::length, positive,
                         "the exposed span of one panel (body surface to tip) > 0");
  s.leading_edge_sweep = f.checked("leading_edge_sweep", dimension::angle,
                                   [](double v) { return std::abs(v) < 1.5; }, "|sweep| < 86 deg", 0.0);
  s.root_leading_edge_station = f.checked("root_leading_edge_station", dimension::length, non_negative,
                                          "the root leading edge's station aft of the nose tip (>= 0)");
  f.finish();
  return s;
}

/// "NACA 64A010" or "NACA 2412" (also without the prefix) into an airfoil spec.
STORESEP_DECL bool airfoil_from_name(std::string name, airfoil_spec& a) {
  std::string n;
  for (char c : name)
    if (c != ' ' && c != '-') n += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (n.rfind("NACA", 0) == 0) n = n.substr(4);
  auto digits = [](const std::string& s) {
    return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
  };
  if (n.size() == 6 && n.compare(0, 3, "64A") == 0 && digits(n.substr(3))) {
    if (n[3] != '0') return false;  // only the uncambered 64A0xx sections
    a = airfoil_spec{};
    a.thickness = thickness_form::naca_64a;
    a.thickness_ratio = std::stoi(n.substr(4)) / 100.0;
    return true;
  }
  if (n.size() == 4 && digits(n)) {
    a = airfoil_spec{};
    a.thickness = thickness_form::naca_four_digit;
    a.thickness_ratio = std::stoi(n.substr(2)) / 100.0;
    a.max_camber = (n[0] - '0') / 100.0;
    a.max_camber_position = (n[1] - '0') / 10.0;
    a.camber = a.max_camber > 0 ? camber_form::naca_four_digit : camber_form::none;
    if (a.camber == camber_form::none) a.max_camber_position = 0.4;
    return a.camber == camber_form::none || a.max_camber_position > 0;
  }
  return false;
}

STORESEP_DECL airfoil_spec parse_airfoil(object_reader a) {
  airfoil_spec s;
  if (a.has("name")) {
    const std::string name = a.text("name", "an airfoil name such as \"NACA 64A010\" or \"NACA 2412\"");
    if (!airfoil_from_name(name, s))
      throw invalid_input(a.key_path("name"), "\"" + name + "\"",
                          "an uncambered NACA 64A0xx (e.g. \"NACA 64A010\") or a NACA 4-digit section (\"NACA 2412\")",
                          "or give \"thickness\", \"thickness_ratio\" and \"camber\" explicitly");
    a.finish("(with \"name\" the section is fully given)");
    return s;
  }
  s.thickness = a.choice<thickness_form>("thickness", {{"naca_64a", thickness_form::naca_64a},
                                                       {"naca_four_digit", thickness_form::naca_four_digit},
                                                       {"ogive_flat_ogive", thickness_form::ogive_flat_ogive}});
  s.thickness_ratio = a.checked("thickness_ratio", dimension::dimensionless,
                                [](double v) { return std::isfinite(v) && v >= 0.0 && v <= 0.3; },
                                "a thickness ratio t/c in [0, 0.3] (thin-airfoil theory)");
  if (s.thickness == thickness_form::naca_four_digit)
    s.closed_trailing_edge = a.flag_or("closed_trailing_edge", true);
  if (s.thickness == thickness_form::ogive_flat_ogive) {
    auto frac = [](double v) { return std::isfinite(v) && v > 0.0 && v <= 0.5; };
    s.nose_fraction = a.checked("nose_fraction", dimension::dimensionless, frac, "a chord fraction in (0, 0.5]", 0.25);
    s.tail_fraction = a.checked("tail_fraction", dimension::dimensionless, frac, "a chord fraction in (0, 0.5]", 0.25);
  }
  s.camber = a.choice<camber_form>("camber", {{"none", camber_form::none}, {"naca_four_digit", camber_form::naca_four_digit}},
                                   camber_form::none);
  if (s.camber == camber_form::naca_four_digit) {
    s.max_camber = a.checked("max_camber", dimension::dimensionless,
                             [](double v) { return std::isfinite(v) && v >= 0.0 && v <= 0.1; },
                             "a maximum camber in [0, 0.1] of the chord");
    s.max_camber_position = a.checked("max_camber_position", dimension::dimensionless,
                                      [](double v) { return std::isfinite(v) && v > 0.0 && v < 1.0; },
                                      "a chord fraction in (0, 1)");
  }
  a.finish("for this airfoil");
  return s;
}

STORESEP_DECL spacing_kind parse_spacing(object_reader& r, std::string_view key) {
  return r.choice<spacing_kind>(key, {{"uniform", spacing_kind::uniform},
                                      {"cosine", spacing_kind::cosine},
                                      {"half_cosine_tip", spacing_kind::half_cosine_tip}},
                                spacing_kind::uniform);
}

STORESEP_DECL surface_spec parse_surface(object_reader s, std::size_t index) {
  surface_spec o;
  o.name = s.text_or("name", "surface " + std::to_string(index + 1), "a surface name");
  if (o.name.empty()) throw invalid_input(s.key_path("name"), "\"\"", "a non-empty surface name");
  o.kind = s.choice<surface_kind_spec>("kind", {{"wing", surface_kind_spec::wing}, {"pylon", surface_kind_spec::pylon}});
  o.mirrored = s.flag_or("mirrored", false);
  const json& a = array_at(s, "sections",
                           "an array of at least 2 sections {\"leading_edge_A\", \"chord\", \"incidence\", \"airfoil\"}, "
                           "root to tip (top to bottom for a pylon)");
  if (a.size() < 2) throw invalid_input(s.key_path("sections"), type_name(a), "at least 2 sections");
  for (std::size_t j = 0; j < a.size(); ++j) {
    object_reader c(a[j], s.key_path("sections") + "[" + std::to_string(j) + "]", s.context(), "a section object");
    section_spec sec;
    sec.leading_edge_A = read_triple(c.required("leading_edge_A", "the leading-edge point [x, y, z] in aircraft axes"),
                                     c.key_path("leading_edge_A"), dimension::length, c.context().units);
    sec.chord = c.checked("chord", dimension::length, positive, "a chord > 0");
    sec.incidence = c.checked("incidence", dimension::angle, [](double v) { return std::abs(v) <= std::numbers::pi / 6; },
                              "an incidence with |i| <= 30 deg", 0.0);
    sec.airfoil = parse_airfoil(c.child("airfoil", "an airfoil {\"name\"} or {\"thickness\", \"thickness_ratio\", \"camber\"}"));
    c.finish();
    o.sections.push_back(sec);
  }
  o.chordwise_panels = whole_number(s, "chordwise_panels", 1, 100, "the chordwise panel count", 8);
  o.spanwise_panels = whole_number(s, "spanwise_panels", 1, 1000, "the spanwise panel count (one side)", 16);
  o.chordwise_spacing = parse_spacing(s, "chordwise_spacing");
  o.spanwise_spacing = parse_spacing(s, "spanwise_spacing");
  s.finish();
  return o;
}

STORESEP_DECL aircraft_body_spec parse_aircraft_body(object_reader b, std::size_t index) {
  aircraft_body_spec o;
  o.name = b.text_or("name", "body " + std::to_string(index + 1), "a body name");
  o.kind = b.choice<body_kind_spec>("kind", {{"fuselage", body_kind_spec::fuselage},
                                             {"rack", body_kind_spec::rack},
                                             {"store", body_kind_spec::store}});
  o.profile = parse_profile(b, "profile");
  o.nose_A = read_triple(b.required("nose_A", "the nose tip [x, y, z] in aircraft axes"), b.key_path("nose_A"),
                         dimension::length, b.context().units);
  if (const json* v = b.optional("nose_direction_A")) {
    o.nose_direction_A = read_triple(*v, b.key_path("nose_direction_A"), dimension::dimensionless, b.context().units);
    if (std::hypot(o.nose_direction_A[0], o.nose_direction_A[1], o.nose_direction_A[2]) < 1e-12)
      throw invalid_input(b.key_path("nose_direction_A"), "[0, 0, 0]", "a non-zero direction (base towards nose)");
  }
  o.incidence_doublets = b.flag_or("incidence_doublets", true);
  b.finish();
  return o;
}

}  // namespace detail
STORESEP_DECL store_geometry_spec parse_store_geometry(object_reader r) {
  store_geometry_spec g;
  g.body = detail::parse_profile(r, "body");
  if (const json* f = r.optional("fins")) {
    if (!f->is_array()) throw invalid_input(r.key_path("fins"), detail::type_name(*f), "an array of fin sets (may be empty)");
    for (std::size_t i = 0; i < f->size(); ++i)
      g.fins.push_back(detail::parse_fin_set(object_reader((*f)[i], r.key_path("fins") + "[" + std::to_string(i) + "]",
                                                           r.context(), "a fin set object")));
  }
  r.finish();
  return g;
}

STORESEP_DECL aircraft_spec parse_aircraft(object_reader r) {
  using namespace detail;
  aircraft_spec a;
  if (const json* s = r.optional("surfaces")) {
    if (!s->is_array()) throw invalid_input(r.key_path("surfaces"), type_name(*s), "an array of lifting surfaces");
    for (std::size_t i = 0; i < s->size(); ++i)
      a.surfaces.push_back(parse_surface(object_reader((*s)[i], r.key_path("surfaces") + "[" + std::to_string(i) + "]",
                                                       r.context(), "a lifting-surface object"), i));
  }
  if (const json* b = r.optional("bodies")) {
    if (!b->is_array()) throw invalid_input(r.key_path("bodies"), type_name(*b), "an array of bodies");
    for (std::size_t i = 0; i < b->size(); ++i)
      a.bodies.push_back(parse_aircraft_body(object_reader((*b)[i], r.key_path("bodies") + "[" + std::to_string(i) + "]",
                                                           r.context(), "a body object"), i));
  }
  if (a.surfaces.empty() && a.bodies.empty())
    throw invalid_input(r.key_path("surfaces"), "no surfaces and no bodies", "at least one lifting surface or body");
  a.reference_area = r.checked("reference_area", dimension::area, non_negative, "an area >= 0 (0: the wings' area)", 0.0);
  if (r.has("options")) {
    object_reader o = r.child("options", "an object of flowfield-model options");
    aircraft_options_spec& p = a.options;
    p.vortex_core_fraction = o.checked("vortex_core_fraction", dimension::dimensionless,
                                       [](double v) { return std::isfinite(v) && v > 0.0 && v <= 0.25; },
                                       "a core fraction in (0, 0.25] of the panel size", p.vortex_core_fraction);
    p.thickness_sources = o.flag_or("thickness_sources", p.thickness_sources);
    p.fuselage_images = o.flag_or("fuselage_images", p.fuselage_images);
    p.body_sources = o.choice<body_source_kind>("body_sources", {{"surface_tangency", body_source_kind::surface_tangency},
                                                                 {"slender_body", body_source_kind::slender_body}},
                                                body_source_kind::surface_tangency);
    p.body_segments = whole_number(o, "body_segments", 4, 400, "the axial segments per body", p.body_segments);
    o.finish();
  }
  r.finish();
  return a;
}

STORESEP_DECL void gauss_points_codec::read(object_reader& r, std::string_view key, int& v) {
  v = detail::whole_number(r, key, 1, 16, "quadrature nodes per profile segment", v);
}

STORESEP_DECL void read_bounded_count(object_reader& r, std::string_view key, int lo, int hi, int& v) {
  v = detail::whole_number(r, key, lo, hi, "a count", v);
}

STORESEP_DECL void panel_model::check(const settings_type&, const case_spec& c) {
  const char* why = "(aero model \"panel\" panels the store and the aircraft and solves them together)";
  if (!c.store.geometry)
    throw invalid_input("store.geometry", "nothing (missing)",
                        std::string("the store's body and fins {\"body\", \"fins\"} ") + why);
  if (!c.aircraft)
    throw invalid_input("aircraft", "nothing (missing)", std::string("the aircraft configuration {\"surfaces\", ...} ") + why,
                        "or use aero model \"slender_body\" with flowfield \"uniform\" for the freestream alone");
  if (!c.carriage.cg_A)
    throw invalid_input("carriage.cg_A", "nothing (missing)",
                        std::string("the store CG at carriage [x, y, z] in aircraft axes ") + why);
}

STORESEP_DECL void panel_model::describe(std::ostream& out, const settings_type& s) {
  out << ", CA " << s.axial_force_coefficient << " (the one axial-force input), "
      << (s.cp == panel_cp_rule::isentropic ? "isentropic" : "linear") << " Cp";
}

STORESEP_DECL void full_potential_model::check(const settings_type&, const case_spec& c) {
  const char* why = "(aero model \"full_potential\" panels the store and the aircraft and solves them together with the field)";
  if (!c.store.geometry)
    throw invalid_input("store.geometry", "nothing (missing)",
                        std::string("the store's body and fins {\"body\", \"fins\"} ") + why);
  if (!c.aircraft)
    throw invalid_input("aircraft", "nothing (missing)", std::string("the aircraft configuration {\"surfaces\", ...} ") + why);
  if (!c.carriage.cg_A)
    throw invalid_input("carriage.cg_A", "nothing (missing)",
                        std::string("the store CG at carriage [x, y, z] in aircraft axes ") + why);
}

STORESEP_DECL void full_potential_model::describe(std::ostream& out, const settings_type& s) {
  out << ", CA " << s.axial_force_coefficient << " (the one axial-force input), "
      << (s.cp == panel_cp_rule::isentropic ? "isentropic" : "linear") << " Cp, coupled full-potential field";
}

STORESEP_DECL void flowfield_codec::read(object_reader& r, std::string_view key, flowfield_spec& v) {
  if (!r.has(key)) {
    r.optional(key);
    return;
  }
  object_reader f =
      r.child(key, "an object {\"model\": \"uniform\" | \"vortex_lattice\" | \"grid\" | \"panel\" | \"full_potential\", ...}");
  // The model first, for the message that says what each one means; the listing reads it again.
  v.model = f.choice<flowfield_kind>("model", {{"uniform", flowfield_kind::uniform},
                                               {"vortex_lattice", flowfield_kind::vortex_lattice},
                                               {"grid", flowfield_kind::grid},
                                               {"panel", flowfield_kind::panel},
                                               {"full_potential", flowfield_kind::full_potential}},
                                     v.model,
                                     "uniform: freestream only; vortex_lattice: the aircraft's flowfield evaluated "
                                     "directly; grid: the same precomputed around the store's path (\"source\": "
                                     "\"panel\" for the panel solution's, \"full_potential\" for the coupled field's); "
                                     "panel: the aircraft's 3-D panel solution evaluated directly; full_potential: the "
                                     "aircraft's coupled full-potential field (report 000: panels plus the field's "
                                     "nonlinear volume sources) evaluated directly");
  detail::read_settings(f, v, "for this flowfield model");
}

}  // namespace storesep::io::case_file
