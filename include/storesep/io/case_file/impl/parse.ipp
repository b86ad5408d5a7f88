#pragma once
// The definitions of case_file/parse.hpp (core/config.hpp): included by the header in the header-only
// form, compiled once in src/case_file_parse.cpp otherwise.

#include "storesep/io/case_file/parse.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "storesep/io/case_file/csv.hpp"
#include "storesep/io/case_file/detail/json.hpp"
#include "storesep/io/case_file/detail/schema_archives.hpp"
#include "storesep/io/case_file/policy_catalogue.hpp"

namespace storesep::io::case_file {

namespace detail {

inline auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
inline auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
inline auto finite = [](double v) { return std::isfinite(v); };
inline auto positive_or_unlimited = [](double v) { return v > 0.0; };

}  // namespace detail

namespace detail {
/// Appends at most about `budget` characters of `v` to `out`, descending at most `depth` levels:
/// never serialises a huge or deeply nested value whole.
STORESEP_DECL void shown_into(std::string& out, const json& v, std::size_t budget, int depth) {
  if (out.size() > budget) return;
  if (v.is_string()) {
    const std::string& t = v.get_ref<const std::string&>();
    out += json(t.substr(0, budget)).dump();
  } else if (v.is_array() || v.is_object()) {
    const bool array = v.is_array();
    out += array ? '[' : '{';
    if (depth <= 0 && !v.empty()) out += "...";
    else
      for (auto it = v.begin(); it != v.end(); ++it) {
        if (it != v.begin()) out += ',';  // dump()'s compact form
        if (out.size() > budget) {
          out += "...";
          break;
        }
        if (!array) {
          out += json(it.key().substr(0, budget)).dump();
          out += ':';
        }
        shown_into(out, *it, budget, depth - 1);
      }
    out += array ? ']' : '}';
  } else {
    out += v.dump();
  }
}

/// A JSON value for an error message, shortened (bounded work whatever the value).
STORESEP_DECL std::string shown(const json& v) {
  std::string s;
  shown_into(s, v, 80, 4);
  if (s.size() > 80) s = s.substr(0, 77) + "...";
  return s;
}

STORESEP_DECL std::string type_name(const json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean " + v.dump();
  if (v.is_number()) return "the number " + v.dump();
  if (v.is_string()) return "the string " + v.dump();
  if (v.is_array()) return "an array " + shown(v);
  return "an object " + shown(v);
}

STORESEP_DECL std::string si_text(double v, dimension d) {
  std::string u = default_unit_name(d, unit_system::si);
  if (d == dimension::angle) u = "rad";
  if (d == dimension::angular_velocity) u = "rad/s";
  return storesep::detail::to_text(v) + (u == "1" ? "" : " " + u);
}

/// Appends "name" to a comma-separated list (piecewise: GCC 12's -Wrestrict misfires on
/// `"\"" + std::string(...)`).
STORESEP_DECL void append_quoted(std::string& list, std::string_view name) {
  if (!list.empty()) list += ", ";
  list += '"';
  list += name;
  list += '"';
}

STORESEP_DECL bool is_comment_key(const std::string& k) {
  return k == "comment" || k == "note" || (!k.empty() && k[0] == '_');
}

}  // namespace detail
STORESEP_DECL double read_quantity(const json& v, const std::string& path, dimension d, unit_system sys) {
  const std::string expected = describe(d) + ": a number [" + default_unit_name(d, sys) +
                               "] or {\"value\": number, \"unit\": one of " + accepted_units(d) + "}";
  if (v.is_number()) return v.get<double>() * default_factor(d, sys);
  if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it)
      if (it.key() != "value" && it.key() != "unit")
        throw invalid_input(path + "." + it.key(), detail::shown(it.value()),
                            "only \"value\" and \"unit\" in a quantity");
    if (!v.contains("value") || !v["value"].is_number())
      throw invalid_input(path + ".value", v.contains("value") ? detail::type_name(v["value"]) : "nothing (missing)",
                          "a number");
    if (!v.contains("unit") || !v["unit"].is_string())
      throw invalid_input(path + ".unit", v.contains("unit") ? detail::type_name(v["unit"]) : "nothing (missing)",
                          "a unit name, one of " + accepted_units(d));
    const std::string unit = v["unit"].get<std::string>();
    const std::optional<double> f = unit_factor(d, unit);
    if (!f)
      throw invalid_input(path + ".unit", "\"" + unit + "\"",
                          "a unit of " + describe(d) + ": one of " + accepted_units(d));
    return v["value"].get<double>() * *f;
  }
  throw invalid_input(path, detail::type_name(v), expected);
}

namespace detail {
/// An array of exactly three quantities.
STORESEP_DECL triple read_triple(const json& v, const std::string& path, dimension d, unit_system sys) {
  const std::string expected = "an array of 3 numbers (" + describe(d) + " each, [" +
                               default_unit_name(d, sys) + "] unless given with a unit)";
  if (!v.is_array() || v.size() != 3) throw invalid_input(path, type_name(v), expected);
  triple t{};
  for (std::size_t i = 0; i < 3; ++i) {
    t[i] = read_quantity(v[i], path + "[" + std::to_string(i) + "]", d, sys);
    if (!std::isfinite(t[i])) throw invalid_input(path + "[" + std::to_string(i) + "]", v[i].dump(), "a finite number");
  }
  return t;
}

STORESEP_DECL const json& array_at(object_reader& r, std::string_view key, std::string_view expected) {
  const json& v = r.required(key, expected);
  if (!v.is_array() || v.empty()) throw invalid_input(r.key_path(key), type_name(v), std::string(expected));
  return v;
}

/// The unit system of a CSV file (its own `# units:` line, else the case's).
STORESEP_DECL unit_system csv_units(const csv_table& t, unit_system case_units) {
  return t.units.value_or(case_units);
}

/// Factor to SI of a CSV column of dimension `d`.
STORESEP_DECL double column_factor(const csv_table& t, std::size_t col, dimension d, unit_system case_units,
                            const std::string& field) {
  const csv_column& c = t.columns[col];
  if (c.unit.empty()) return default_factor(d, csv_units(t, case_units));
  const std::optional<double> f = unit_factor(d, c.unit);
  if (!f)
    throw invalid_input(field, "unit '" + c.unit + "' of column '" + c.name + "' in " + t.path,
                        "a unit of " + describe(d) + ": one of " + accepted_units(d));
  return *f;
}

STORESEP_DECL std::size_t require_column(const csv_table& t, std::string_view name, const std::string& field) {
  const std::optional<std::size_t> c = t.column(name);
  if (!c) {
    std::string have;
    for (const csv_column& col : t.columns) have += (have.empty() ? "" : ", ") + col.name;
    throw invalid_input(field, "columns " + have + " in " + t.path, "a column named '" + std::string(name) + "'");
  }
  return *c;
}

STORESEP_DECL void reject_other_columns(const csv_table& t, std::initializer_list<std::string_view> allowed,
                                 const std::string& field) {
  for (const csv_column& c : t.columns) {
    bool ok = false;
    for (std::string_view a : allowed) ok = ok || c.name == a;
    std::string names;
    for (std::string_view a : allowed) names += (names.empty() ? "" : ", ") + std::string(a);
    if (!ok) throw invalid_input(field, "column '" + c.name + "' in " + t.path, "only the columns " + names);
  }
}

STORESEP_DECL std::string row_where(const csv_table& t, std::size_t row) {
  return t.path + ":" + std::to_string(t.lines[row]);
}

}  // namespace detail
STORESEP_DECL store_spec parse_store(object_reader r) {
  using namespace detail;
  store_spec s;
  const bool has_weight = r.has("weight"), has_mass = r.has("mass");
  if (has_weight == has_mass)
    throw invalid_input(r.key_path(has_weight ? "mass" : "weight"),
                        has_weight ? "both \"weight\" and \"mass\"" : "nothing (missing)",
                        "either \"weight\" (a force) or \"mass\"");
  if (has_weight)
    s.mass = r.checked("weight", dimension::force, positive, "a weight > 0") / units::standard_gravity;
  else
    s.mass = r.checked("mass", dimension::mass, positive, "a mass > 0");
  s.cg_from_nose = r.checked("cg_from_nose", dimension::length, finite,
                             "the CG station aft of the nose (a finite length)");
  object_reader I = r.child("inertia", "an object with Ixx, Iyy, Izz (and optional products Ixy, Ixz, Iyz)");
  s.Ixx = I.checked("Ixx", dimension::moment_of_inertia, positive, "a moment of inertia > 0");
  s.Iyy = I.checked("Iyy", dimension::moment_of_inertia, positive, "a moment of inertia > 0");
  s.Izz = I.checked("Izz", dimension::moment_of_inertia, positive, "a moment of inertia > 0");
  s.Ixy = I.checked("Ixy", dimension::moment_of_inertia, finite, "a finite product of inertia", 0.0);
  s.Ixz = I.checked("Ixz", dimension::moment_of_inertia, finite, "a finite product of inertia", 0.0);
  s.Iyz = I.checked("Iyz", dimension::moment_of_inertia, finite, "a finite product of inertia", 0.0);
  I.finish();
  s.mathematical_body = r.flag_or("mathematical_body", false);
  object_reader ref = r.child("reference", "an object with the reference \"area\" and \"length\"");
  s.reference_area = ref.checked("area", dimension::area, positive, "a reference area > 0");
  s.reference_length = ref.checked("length", dimension::length, positive, "a reference length > 0");
  ref.finish();
  if (r.has("radius")) s.radius = r.checked("radius", dimension::length, positive, "a radius > 0");
  if (r.has("length")) s.length = r.checked("length", dimension::length, positive, "a body length > 0");
  if (r.has("geometry"))
    s.geometry = parse_store_geometry(r.child("geometry", "an object {\"body\": [segments], \"fins\": [fin sets]}"));
  r.finish();
  return s;
}

STORESEP_DECL carriage_spec parse_carriage(object_reader r) {
  carriage_spec c;
  if (r.has("attitude")) {
    object_reader a = r.child("attitude", "an object with psi, theta, phi");
    c.psi = a.checked("psi", dimension::angle, detail::finite, "a finite angle", 0.0);
    c.theta = a.checked("theta", dimension::angle, [](double v) { return std::abs(v) < 0.5 * 3.14159265358979; },
                        "|theta| < 90 deg", 0.0);
    c.phi = a.checked("phi", dimension::angle, detail::finite, "a finite angle", 0.0);
    a.finish();
  }
  if (const json* v = r.optional("cg_A"))
    c.cg_A = detail::read_triple(*v, r.key_path("cg_A"), dimension::length, r.context().units);
  r.finish();
  return c;
}

STORESEP_DECL flight_spec parse_flight(object_reader r) {
  using namespace detail;
  flight_spec f;
  const bool rho = r.has("density"), a = r.has("speed_of_sound"), V = r.has("airspeed"),
             M = r.has("mach"), Z = r.has("altitude");
  const std::string forms =
      "one of the sets {density, airspeed, mach}, {density, speed_of_sound, airspeed}, "
      "{altitude, mach}, {altitude, airspeed}";
  auto present = [&] {
    std::string s;
    for (auto [k, on] : {std::pair{"density", rho}, {"speed_of_sound", a}, {"airspeed", V}, {"mach", M},
                         {"altitude", Z}})
      if (on) s += (s.empty() ? "" : ", ") + std::string(k);
    return "{" + s + "}";
  };
  if (rho && V && M && !a && !Z) f.input = freestream_input::density_airspeed_mach;
  else if (rho && a && V && !M && !Z) f.input = freestream_input::density_speed_of_sound_airspeed;
  else if (Z && M && !rho && !a && !V) f.input = freestream_input::altitude_mach;
  else if (Z && V && !rho && !a && !M) f.input = freestream_input::altitude_airspeed;
  else throw invalid_input(r.path(), present(), forms);
  if (rho) f.density = r.checked("density", dimension::density, positive, "a density > 0");
  if (a) f.speed_of_sound = r.checked("speed_of_sound", dimension::velocity, positive, "a speed of sound > 0");
  if (V) f.airspeed = r.checked("airspeed", dimension::velocity, non_negative, "a true airspeed >= 0");
  if (M) f.mach = r.checked("mach", dimension::dimensionless,
                            f.input == freestream_input::density_airspeed_mach ? positive : non_negative,
                            f.input == freestream_input::density_airspeed_mach ? "a Mach number > 0" : "a Mach number >= 0");
  if (Z) f.altitude = r.checked("altitude", dimension::length, [](double z) { return z >= -5000.0 && z <= 80000.0; },
                                "a geometric altitude in [-5000, 80000] m (1976 standard atmosphere)");
  auto below_90 = [](double v) { return std::abs(v) < 0.5 * 3.14159265358979; };
  f.angle_of_attack = r.checked("angle_of_attack", dimension::angle, below_90, "|alpha| < 90 deg", 0.0);
  f.sideslip = r.checked("sideslip", dimension::angle, below_90, "|beta| < 90 deg", 0.0);
  f.flight_path_angle = r.checked("flight_path_angle", dimension::angle, below_90, "|gamma| < 90 deg", 0.0);
  if (r.has("gravity")) f.gravity = r.checked("gravity", dimension::acceleration, non_negative, "g >= 0");
  // The speed of sound, given or implied (a = V/M), must be one of air: 150-400 m/s covers
  // 56-400 K (the 1976 atmosphere spans 187-1000 K only above 86 km, outside the altitude range).
  constexpr double a_low = 150.0, a_high = 400.0;
  if (f.input == freestream_input::density_speed_of_sound_airspeed && !(f.speed_of_sound >= a_low && f.speed_of_sound <= a_high))
    throw invalid_input(r.key_path("speed_of_sound"), si_text(f.speed_of_sound, dimension::velocity),
                        "a speed of sound of air, 150-400 m/s");
  if (f.input == freestream_input::density_airspeed_mach) {
    const double a_implied = f.airspeed / f.mach;
    if (!(a_implied >= a_low && a_implied <= a_high))
      throw invalid_input(r.key_path("mach"),
                          "airspeed / mach = " + si_text(f.airspeed, dimension::velocity) + " / " +
                              storesep::detail::to_text(f.mach) + " = " + si_text(a_implied, dimension::velocity),
                          "an implied speed of sound a = V/M of air, 150-400 m/s",
                          "check the units of flight.airspeed and the Mach number");
  }
  r.finish();
  return f;
}

namespace detail {
STORESEP_DECL std::vector<std::array<double, 2>> parse_force_curve(object_reader c, curve_argument_kind& arg) {
  arg = c.choice<curve_argument_kind>("argument", {{"stroke", curve_argument_kind::stroke},
                                                   {"time", curve_argument_kind::time}});
  const dimension d = arg == curve_argument_kind::stroke ? dimension::length : dimension::time;
  std::vector<std::array<double, 2>> pts;
  const bool inline_pts = c.has("points"), file = c.has("csv");
  if (inline_pts == file)
    throw invalid_input(c.key_path("points"), inline_pts ? "both \"points\" and \"csv\"" : "nothing (missing)",
                        "either \"points\": [[argument, force], ...] or \"csv\": \"file.csv\"");
  if (inline_pts) {
    const json& p = array_at(c, "points", "an array of [argument, force] pairs");
    for (std::size_t i = 0; i < p.size(); ++i) {
      const std::string at = c.key_path("points") + "[" + std::to_string(i) + "]";
      if (!p[i].is_array() || p[i].size() != 2)
        throw invalid_input(at, type_name(p[i]), "a pair [argument, force]");
      pts.push_back({read_quantity(p[i][0], at + "[0]", d, c.context().units),
                     read_quantity(p[i][1], at + "[1]", dimension::force, c.context().units)});
    }
  } else {
    const std::string field = c.key_path("csv");
    const std::string file_name = c.text("csv", "a CSV file name (relative to the case file)");
    const csv_table t = read_csv(c.context().base_dir / file_name, field);
    const char* arg_name = arg == curve_argument_kind::stroke ? "stroke" : "time";
    const std::size_t ca = require_column(t, arg_name, field), cf = require_column(t, "force", field);
    reject_other_columns(t, {arg_name, "force"}, field);
    const double ka = column_factor(t, ca, d, c.context().units, field);
    const double kf = column_factor(t, cf, dimension::force, c.context().units, field);
    for (const auto& row : t.rows) pts.push_back({row[ca] * ka, row[cf] * kf});
  }
  c.finish();
  return pts;
}

}  // namespace detail

STORESEP_DECL void piston_name_codec::read(object_reader& p, std::string_view key, std::string& name) {
  name = p.text_or(key, name, "a name (used in event names)");
  if (name.empty()) throw invalid_input(p.key_path(key), "\"\"", "a non-empty name");
}

STORESEP_DECL void line_of_action_codec::read(object_reader& p, std::string_view key, triple& direction_B) {
  using namespace detail;
  if (p.has(key) && p.has("cant_angle"))
    throw invalid_input(p.key_path(key), "both \"direction\" and \"cant_angle\"",
                        "one of them: the line of action in body axes, or a cant from body z towards +y");
  if (p.has(key)) {
    direction_B = read_triple(*p.optional(key), p.key_path(key), dimension::dimensionless, p.context().units);
    if (direction_B[0] == 0 && direction_B[1] == 0 && direction_B[2] == 0)
      throw invalid_input(p.key_path(key), "[0, 0, 0]", "a non-zero vector (the line of action, body axes)");
    // The cant_angle form's rule (|cant| < 90 deg): a piston pushes the store down, away from
    // the pylon, so its line of action has a positive body-z component.
    if (!(direction_B[2] > 0.0))
      throw invalid_input(p.key_path(key), "[" + storesep::detail::to_text(direction_B[0]) + ", " +
                                               storesep::detail::to_text(direction_B[1]) + ", " +
                                               storesep::detail::to_text(direction_B[2]) + "]",
                          "a line of action with a positive body-z component (a piston pushes the store down, "
                          "away from the pylon; body z is down at carriage)");
  } else {
    const double k = p.checked("cant_angle", dimension::angle, [](double v) { return std::abs(v) < 0.5 * 3.14159265358979; },
                               "|cant angle| < 90 deg (a piston pushes the store down)", 0.0);
    direction_B = {0.0, std::sin(k), std::cos(k)};
  }
}

STORESEP_DECL void piston_force_codec::read(object_reader& p, std::string_view key, piston_spec& s) {
  using namespace detail;
  const bool has_force = p.has(key), has_curve = p.has("force_curve");
  if (has_force == has_curve)
    throw invalid_input(p.key_path(key), has_force ? "both \"force\" and \"force_curve\"" : "nothing (missing)",
                        "either \"force\" (constant, > 0) or \"force_curve\"");
  if (has_force) {
    s.force = p.checked(key, dimension::force, positive, "a force > 0 (magnitude along the line of action)");
  } else {
    s.constant_force = false;
    s.curve = parse_force_curve(p.child("force_curve", "an object {argument, points | csv}"), s.curve_argument);
  }
}

STORESEP_DECL void prescribed_table_codec::read(object_reader& e, std::string_view, std::vector<prescribed_row>& rows) {
  using namespace detail;
  rows.clear();
  const bool inline_rows = e.has("table"), file = e.has("csv");
  if (inline_rows == file)
    throw invalid_input(e.key_path("table"), inline_rows ? "both \"table\" and \"csv\"" : "nothing (missing)",
                        "either \"table\": [[t, x, y, z, psi, theta, phi], ...] or \"csv\": \"file.csv\"");
  const unit_system sys = e.context().units;
  const dimension dims[7] = {dimension::time,  dimension::length, dimension::length, dimension::length,
                             dimension::angle, dimension::angle,  dimension::angle};
  auto assign = [](prescribed_row& r, const double v[7]) {
    r = prescribed_row{v[0], v[1], v[2], v[3], v[4], v[5], v[6]};
  };
  if (inline_rows) {
    const json& a = array_at(e, "table", "an array of rows [t, x, y, z, psi, theta, phi]");
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string at = e.key_path("table") + "[" + std::to_string(i) + "]";
      if (!a[i].is_array() || a[i].size() != 7)
        throw invalid_input(at, type_name(a[i]), "a row of 7 numbers [t, x, y, z, psi, theta, phi]");
      double v[7];
      for (std::size_t c = 0; c < 7; ++c) v[c] = read_quantity(a[i][c], at + "[" + std::to_string(c) + "]", dims[c], sys);
      prescribed_row r;
      assign(r, v);
      rows.push_back(r);
    }
  } else {
    const std::string field = e.key_path("csv");
    const csv_table t = read_csv(e.context().base_dir / e.text("csv", "a CSV file name"), field);
    const char* names[7] = {"t", "x", "y", "z", "psi", "theta", "phi"};
    reject_other_columns(t, {"t", "x", "y", "z", "psi", "theta", "phi"}, field);
    std::size_t col[7];
    double k[7];
    for (int c = 0; c < 7; ++c) {
      col[c] = require_column(t, names[c], field);
      k[c] = column_factor(t, col[c], dims[c], sys, field);
    }
    for (const auto& row : t.rows) {
      double v[7];
      for (int c = 0; c < 7; ++c) v[c] = row[col[c]] * k[c];
      prescribed_row r;
      assign(r, v);
      rows.push_back(r);
    }
  }
}

namespace detail {
/// Default-constructed spec of entry `index` of ejector_list.
template <std::size_t... I>
ejector_spec ejector_settings_at(std::size_t index, std::index_sequence<I...>) {
  ejector_spec s;
  ((index == I ? (void)s.template emplace<I>() : (void)0), ...);
  return s;
}
}  // namespace detail

STORESEP_DECL ejector_spec parse_ejector(object_reader r) {
  using namespace detail;
  std::string names;
  for (const std::string_view n : ejector_list::names) append_quoted(names, n);
  const json& m = r.required("model", "one of " + names);
  const std::size_t index = m.is_string() ? ejector_list::index_of(m.get<std::string>()) : ejector_list::size;
  if (index == ejector_list::size) throw invalid_input(r.key_path("model"), type_name(m), "one of " + names);
  ejector_spec e = ejector_settings_at(index, std::make_index_sequence<ejector_list::size>{});
  std::visit([&](auto& spec) { read_settings(r, spec, "for this ejector model"); }, e);
  return e;
}

namespace detail {
STORESEP_DECL dimension grid_axis_dimension(std::string_view name, const std::string& field) {
  if (name == "dx" || name == "dy" || name == "dz") return dimension::length;
  if (name == "psi" || name == "theta" || name == "phi" || name == "alpha" || name == "beta") return dimension::angle;
  if (name == "mach") return dimension::dimensionless;
  throw invalid_input(field, "\"" + std::string(name) + "\"",
                      "a grid variable: one of dx, dy, dz, psi, theta, phi, alpha, beta, mach");
}

STORESEP_DECL bool is_coefficient_name(std::string_view n) {
  for (const char* c : coefficient_names)
    if (n == c) return true;
  return false;
}

}  // namespace detail

STORESEP_DECL void coefficient_history_codec::read(object_reader& a, std::string_view, coefficient_history_table& s) {
  using namespace detail;
  const bool file = a.has("csv"), inline_t = a.has("t");
  if (file == inline_t)
    throw invalid_input(a.key_path("csv"), file ? "both \"csv\" and inline \"t\"" : "nothing (missing)",
                        "either \"csv\": \"file.csv\" (columns t, CA, CY, CN, Cl, Cm, Cn) or inline arrays "
                        "\"t\", \"CA\", ... of equal length");
  if (file) {
    const std::string field = a.key_path("csv");
    const csv_table t = read_csv(a.context().base_dir / a.text("csv", "a CSV file name"), field);
    reject_other_columns(t, {"t", "CA", "CY", "CN", "Cl", "Cm", "Cn"}, field);
    const std::size_t ct = require_column(t, "t", field);
    const double kt = column_factor(t, ct, dimension::time, a.context().units, field);
    std::array<std::optional<std::size_t>, 6> cc;
    for (int c = 0; c < 6; ++c) cc[c] = t.column(coefficient_names[c]);
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      s.times.push_back(t.rows[i][ct] * kt);
      coefficient_row row{};
      for (int c = 0; c < 6; ++c) row[c] = cc[c] ? t.rows[i][*cc[c]] : 0.0;
      s.rows.push_back(row);
      if (i > 0 && !(s.times[i] > s.times[i - 1]))
        throw invalid_input(field, "t = " + t.columns[ct].name + " " + storesep::detail::to_text(t.rows[i][ct]) +
                                       " at " + row_where(t, i),
                            "times increasing strictly from row to row");
    }
    if (s.times.size() < 2) throw invalid_input(field, "1 row in " + t.path, "at least 2 rows (times)");
  } else {
    const json& tt = array_at(a, "t", "an array of times (at least 2)");
    for (std::size_t i = 0; i < tt.size(); ++i)
      s.times.push_back(read_quantity(tt[i], a.key_path("t") + "[" + std::to_string(i) + "]", dimension::time,
                                      a.context().units));
    s.rows.assign(s.times.size(), coefficient_row{});
    for (int c = 0; c < 6; ++c) {
      const json* v = a.optional(coefficient_names[c]);
      if (!v) continue;
      const std::string at = a.key_path(coefficient_names[c]);
      if (!v->is_array() || v->size() != s.times.size())
        throw invalid_input(at, type_name(*v), "an array of " + std::to_string(s.times.size()) + " numbers (one per time)");
      for (std::size_t i = 0; i < v->size(); ++i)
        s.rows[i][c] = read_quantity((*v)[i], at + "[" + std::to_string(i) + "]", dimension::dimensionless, a.context().units);
    }
  }
}

STORESEP_DECL void grid_table_codec::read(object_reader& a, std::string_view, grid_table_data& s) {
  using namespace detail;
  const bool file = a.has("csv"), inline_axes = a.has("axes");
  if (file == inline_axes)
    throw invalid_input(a.key_path("csv"), file ? "both \"csv\" and inline \"axes\"" : "nothing (missing)",
                        "either \"csv\": \"file.csv\" (one row per node: axis columns, then CA..Cn) or "
                        "inline \"axes\" and \"values\"");
  if (file) {
    const std::string field = a.key_path("csv");
    const csv_table t = read_csv(a.context().base_dir / a.text("csv", "a CSV file name"), field);
    std::vector<std::size_t> axis_cols;
    std::vector<double> k;
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
      if (is_coefficient_name(t.columns[c].name)) continue;
      const dimension d = grid_axis_dimension(t.columns[c].name, field + " column '" + t.columns[c].name + "'");
      axis_cols.push_back(c);
      k.push_back(column_factor(t, c, d, a.context().units, field));
    }
    if (axis_cols.empty()) throw invalid_input(field, "no axis column in " + t.path, "at least one grid-variable column");
    std::array<std::optional<std::size_t>, 6> cc;
    for (int c = 0; c < 6; ++c) cc[c] = t.column(coefficient_names[c]);
    // Nodes: the sorted distinct values of each axis column.
    for (std::size_t d = 0; d < axis_cols.size(); ++d) {
      grid_axis_spec ax;
      ax.name = t.columns[axis_cols[d]].name;
      for (const auto& row : t.rows) ax.nodes.push_back(row[axis_cols[d]] * k[d]);
      std::sort(ax.nodes.begin(), ax.nodes.end());
      ax.nodes.erase(std::unique(ax.nodes.begin(), ax.nodes.end()), ax.nodes.end());
      if (ax.nodes.size() < 2)
        throw invalid_input(field, "a single value of '" + ax.name + "' in " + t.path,
                            "at least 2 distinct nodes per axis column", "leave a constant variable out of the table");
      s.axes.push_back(std::move(ax));
    }
    std::size_t nodes = 1;
    for (const grid_axis_spec& ax : s.axes) nodes *= ax.nodes.size();
    if (t.rows.size() != nodes)
      throw invalid_input(field, std::to_string(t.rows.size()) + " rows in " + t.path,
                          std::to_string(nodes) + " rows: one per node of the full grid of the axis values");
    s.rows.assign(nodes, coefficient_row{});
    std::vector<bool> filled(nodes, false);
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      std::size_t offset = 0;
      for (std::size_t d = 0; d < s.axes.size(); ++d) {
        const std::vector<double>& n = s.axes[d].nodes;
        const double v = t.rows[i][axis_cols[d]] * k[d];
        const std::size_t idx = static_cast<std::size_t>(std::lower_bound(n.begin(), n.end(), v) - n.begin());
        offset = offset * n.size() + idx;
      }
      if (filled[offset])
        throw invalid_input(field, "a repeated grid node at " + row_where(t, i), "each node of the grid exactly once");
      filled[offset] = true;
      for (int c = 0; c < 6; ++c) s.rows[offset][c] = cc[c] ? t.rows[i][*cc[c]] : 0.0;
    }
  } else {
    const json& axes = array_at(a, "axes", "an array of axes {\"name\", \"nodes\"}");
    std::size_t nodes = 1;
    for (std::size_t d = 0; d < axes.size(); ++d) {
      object_reader ar(axes[d], a.key_path("axes") + "[" + std::to_string(d) + "]", a.context(),
                       "an axis {\"name\", \"nodes\"}");
      grid_axis_spec ax;
      ax.name = ar.text("name", "a grid variable name");
      const dimension dim = grid_axis_dimension(ax.name, ar.key_path("name"));
      const json& n = array_at(ar, "nodes", "an array of at least 2 increasing nodes");
      // An axis-level "unit" applies to all its plain nodes.
      double k = default_factor(dim, a.context().units);
      if (ar.has("unit")) {
        const std::string u = ar.text("unit", "a unit name");
        const std::optional<double> f = unit_factor(dim, u);
        if (!f) throw invalid_input(ar.key_path("unit"), "\"" + u + "\"", "a unit of " + describe(dim) + ": one of " + accepted_units(dim));
        k = *f;
      }
      for (std::size_t i = 0; i < n.size(); ++i) {
        const std::string at = ar.key_path("nodes") + "[" + std::to_string(i) + "]";
        if (n[i].is_number()) ax.nodes.push_back(n[i].get<double>() * k);
        else ax.nodes.push_back(read_quantity(n[i], at, dim, a.context().units));
      }
      ar.finish();
      nodes *= ax.nodes.size();
      s.axes.push_back(std::move(ax));
    }
    const json& v = array_at(a, "values", "an array of [CA, CY, CN, Cl, Cm, Cn], one per node, last axis fastest");
    if (v.size() != nodes)
      throw invalid_input(a.key_path("values"), std::to_string(v.size()) + " rows",
                          std::to_string(nodes) + " rows: one per grid node, last axis fastest");
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string at = a.key_path("values") + "[" + std::to_string(i) + "]";
      if (!v[i].is_array() || v[i].size() != 6) throw invalid_input(at, type_name(v[i]), "[CA, CY, CN, Cl, Cm, Cn]");
      coefficient_row row{};
      for (std::size_t c = 0; c < 6; ++c)
        row[c] = read_quantity(v[i][c], at + "[" + std::to_string(c) + "]", dimension::dimensionless, a.context().units);
      s.rows.push_back(row);
    }
  }
}

namespace detail {
/// Default-constructed settings of entry `index` of a list whose variant is `Spec`.
template <class Spec, std::size_t... I>
Spec aero_settings_at(std::size_t index, std::index_sequence<I...>) {
  Spec s;
  ((index == I ? (void)s.template emplace<I>() : (void)0), ...);
  return s;
}
}  // namespace detail

STORESEP_DECL aero_spec parse_aero(object_reader r) {
  using namespace detail;
  std::string names;
  for (std::string_view n : aero_list::names) append_quoted(names, n);
  const json& m = r.required("model", "one of " + names);
  const std::size_t index = m.is_string() ? aero_list::index_of(m.get<std::string>()) : aero_list::size;
  if (index == aero_list::size) throw invalid_input(r.key_path("model"), type_name(m), "one of " + names);
  aero_spec s = aero_settings_at<aero_spec>(index, std::make_index_sequence<aero_list::size>{});
  std::visit([&](auto& settings) { read_settings(r, settings, "for this aero model"); }, s);
  return s;
}

namespace detail {
/// "aero.step" and "aero.step_rule", keys of the aero object beside any model's own (read
/// before the model's listing, which then accepts them): the held aero step.
STORESEP_DECL std::optional<aero_step_spec> parse_aero_step(object_reader& r) {
  const bool rule_given = r.has("step_rule");
  const aero_step_rule rule = r.choice("step_rule", {{"linear", aero_step_rule::linear}, {"hold", aero_step_rule::hold}},
                                       std::optional<aero_step_rule>(aero_step_rule::linear));
  if (!r.has("step")) {
    r.optional("step");
    if (rule_given)
      throw invalid_input(r.key_path("step_rule"), "a rule without aero.step",
                          "aero.step_rule only with aero.step (the held aero step it applies to)");
    return std::nullopt;
  }
  const double step = r.checked("step", dimension::time, [](double v) { return std::isfinite(v) && v > 0.0; },
                                "a finite aero step > 0 s (the aero model is evaluated every step seconds, "
                                "aero/held_aero_step.hpp)");
  return aero_step_spec{step, rule};
}
}  // namespace detail

STORESEP_DECL integrator_spec parse_integrator(const json& v, const parse_context& ctx) {
  std::string names;
  for (const integrator_info& i : integrator_catalogue()) names += (names.empty() ? "" : ", ") + std::string(i.name);
  integrator_spec s;
  const std::string expected = "an integrator name, one of " + names +
                               " (or {\"name\": ..., \"tolerance\": ..., \"initial_dt\": ...} for the self-controlled ones)";
  if (v.is_string()) {
    s.name = v.get<std::string>();
  } else if (v.is_object()) {
    object_reader r(v, "integrator", ctx);
    s.name = r.text("name", expected);
    const integrator_info* known = find_integrator(s.name);
    if (known && known->self_controlled) {
      s.self_control.emplace();
      detail::read_settings(r, *s.self_control);
    } else if (known) {
      r.finish("(a tolerance and initial_dt are only for the self-controlled odeint_controlled_* and odeint_dense_*)");
    }
  } else {
    throw invalid_input("integrator", detail::type_name(v), expected);
  }
  const integrator_info* known = find_integrator(s.name);
  if (!known)
    throw invalid_input(v.is_string() ? "integrator" : "integrator.name", "\"" + s.name + "\"",
                        "one of " + names);
  if (known->self_controlled && !s.self_control) s.self_control.emplace();
  return s;
}

namespace detail {
/// Default-constructed settings of entry `index` of controller_list.
template <std::size_t... I>
controller_spec controller_settings_at(std::size_t index, std::index_sequence<I...>) {
  controller_spec s;
  ((index == I ? (void)s.template emplace<I>() : (void)0), ...);
  return s;
}
}  // namespace detail

STORESEP_DECL controller_spec parse_step_controller(object_reader r) {
  using namespace detail;
  std::string names;
  for (const controller_info& c : controller_catalogue()) append_quoted(names, c.name);
  const json& m = r.required("model", "one of " + names);
  const std::size_t index = m.is_string() ? controller_list::index_of(m.get<std::string>()) : controller_list::size;
  if (index == controller_list::size)
    throw invalid_input(r.key_path("model"), type_name(m), "one of " + names,
                        m.is_string() && m.get<std::string>() == "odeint_step_control"
                            ? "odeint's controlled and dense-output integrators control their own step: remove "
                              "\"step_controller\" and give \"integrator\": {\"name\", \"tolerance\", \"initial_dt\"}"
                            : "");
  controller_spec s = controller_settings_at(index, std::make_index_sequence<controller_list::size>{});
  std::visit([&](auto& settings) { read_settings(r, settings, "for this controller model"); }, s);
  return s;
}

STORESEP_DECL constraint_spec parse_constraint(object_reader r) {
  constraint_spec c;
  auto axes = [&](std::string_view key, std::array<bool, 3>& out) {
    const json* v = r.optional(key);
    if (!v) return;
    const std::string expected = "an array of axis names among \"x\", \"y\", \"z\"";
    if (!v->is_array()) throw invalid_input(r.key_path(key), detail::type_name(*v), expected);
    for (std::size_t i = 0; i < v->size(); ++i) {
      const json& a = (*v)[i];
      const std::string at = r.key_path(key) + "[" + std::to_string(i) + "]";
      if (!a.is_string() || (a != "x" && a != "y" && a != "z")) throw invalid_input(at, detail::type_name(a), expected);
      out[static_cast<std::size_t>(a.get<std::string>()[0] - 'x')] = true;
    }
  };
  axes("hold_translation", c.hold_translation);
  axes("hold_rotation", c.hold_rotation);
  c.release_time = r.checked("release_time", dimension::time, [](double v) { return v >= 0.0; },
                             "a time >= 0 s", unlimited);
  c.release_displacement = r.checked("release_displacement", dimension::length, detail::positive_or_unlimited,
                                     "a displacement > 0", unlimited);
  r.finish();
  return c;
}

STORESEP_DECL termination_spec parse_termination(object_reader r) {
  using namespace detail;
  termination_spec t;
  t.end_time = r.checked("end_time", dimension::time, positive, "a finite end time > 0 s");
  t.max_distance_from_carriage = r.checked("max_distance_from_carriage", dimension::length, positive_or_unlimited,
                                           "a distance > 0", unlimited);
  t.max_step = r.checked("max_step", dimension::time, positive_or_unlimited, "a step > 0 s", unlimited);
  t.min_step = r.checked("min_step", dimension::time, positive, "a step > 0 s", t.min_step);
  if (t.max_step < t.min_step)
    throw invalid_input(r.key_path("max_step"), detail::si_text(t.max_step, dimension::time),
                        "a step >= termination.min_step = " + detail::si_text(t.min_step, dimension::time));
  t.event_tolerance = r.checked("event_tolerance", dimension::time, positive, "a time tolerance > 0 s", t.event_tolerance);
  t.max_steps = r.count_or("max_steps", default_max_steps, 1);
  r.finish();
  return t;
}

STORESEP_DECL output_spec parse_output(object_reader r, unit_system case_units, const std::string& name) {
  output_spec o;
  o.directory = r.text_or("directory", "out/" + name, "a directory name");
  if (o.directory.empty()) throw invalid_input(r.key_path("directory"), "\"\"", "a non-empty directory name");
  o.every_n_steps = r.count_or("every_n_steps", 1, 1);
  o.min_interval = r.checked("min_interval", dimension::time, detail::non_negative, "a time >= 0 s", 0.0);
  o.units = case_units;
  if (r.has("units")) o.units = unit_system_from_name(r.text("units", "\"SI\" or \"ft-slug-lbf\""), r.key_path("units"));
  o.plots = r.flag_or("plots", false);
  o.max_bytes = r.count_or("max_bytes", default_max_output_bytes, min_output_bytes);
  r.finish();
  return o;
}

namespace detail {
STORESEP_DECL std::string seconds(double v) { return si_text(v, dimension::time); }

/// The step sizes of the controller against the run's bounds and budget (all at load time: a
/// step the simulator would refuse is an input error, not a numerical failure of the run).
/// The fixed controller's `dt` must lie in [termination.min_step, termination.max_step] (the
/// simulator would otherwise clip it to max_step silently, or stop with a step underflow), and
/// end_time / dt must fit termination.max_steps. The adaptive controllers' smallest step
/// (dt_min, or initial_dt) must not be below min_step; dt_max above max_step is allowed (max_step
/// caps every step). event_tolerance must be shorter than the run.
STORESEP_DECL void check_step_sizes(const case_spec& c) {
  const termination_spec& t = c.termination;
  const std::string min_step = "termination.min_step = " + seconds(t.min_step);
  auto not_below_min = [&](double v, const std::string& field) {
    if (!(v >= t.min_step))
      throw invalid_input(field, seconds(v), "a step >= " + min_step,
                          "the simulator refuses steps below termination.min_step; lower min_step or raise " + field);
  };
  if (c.integrator.self_control) not_below_min(c.integrator.self_control->initial_dt, "integrator.initial_dt");
  if (c.step_controller) {
    std::visit([&](const auto& k) {
      using K = std::decay_t<decltype(k)>;
      if constexpr (std::is_same_v<K, stepping::fixed_step_settings>) {
        not_below_min(k.dt, "step_controller.dt");
        if (k.dt > t.max_step)
          throw invalid_input("step_controller.dt", seconds(k.dt),
                              "a step <= termination.max_step = " + seconds(t.max_step),
                              "the fixed controller takes exactly dt; remove termination.max_step or lower dt");
        const double steps = std::ceil(t.end_time / k.dt * (1.0 - 1e-6));
        if (steps > static_cast<double>(t.max_steps))
          throw invalid_input("termination.max_steps", std::to_string(t.max_steps),
                              "at least end_time / dt = " + seconds(t.end_time) + " / " + seconds(k.dt) + " = " +
                                  storesep::detail::to_text(steps) + " steps (step_controller.dt is fixed)",
                              "raise termination.max_steps, raise step_controller.dt or shorten termination.end_time");
      } else if constexpr (std::is_same_v<K, stepping::fuzzy_controller_settings> ||
                           std::is_same_v<K, stepping::inverse_rate_settings>) {
        not_below_min(k.dt_min, "step_controller.dt_min");
        if (!(k.dt_min < k.dt_max))
          throw invalid_input("step_controller.dt_max", seconds(k.dt_max), "a step > step_controller.dt_min = " + seconds(k.dt_min));
        if (!(k.initial_dt >= k.dt_min && k.initial_dt <= k.dt_max))
          throw invalid_input("step_controller.initial_dt", seconds(k.initial_dt),
                              "a step in [dt_min, dt_max] = [" + seconds(k.dt_min) + ", " + seconds(k.dt_max) + "]");
      } else if constexpr (std::is_same_v<K, stepping::angular_rate_limit_settings>) {
        not_below_min(k.dt_max, "step_controller.dt_max");
      } else if constexpr (std::is_same_v<K, stepping::error_controlled_settings>) {
        not_below_min(k.initial_dt, "step_controller.initial_dt");
      }
      // Other controllers: the simulator checks every proposed step against min_step.
    }, *c.step_controller);
  }
  if (!(t.event_tolerance < t.end_time))
    throw invalid_input("termination.event_tolerance", seconds(t.event_tolerance),
                        "a time tolerance shorter than termination.end_time = " + seconds(t.end_time));
}

/// The held aero step against the run: no longer than the run, no shorter than the dynamics
/// step (the fixed dt; an adaptive controller's smallest step), and a model to hold.
STORESEP_DECL void check_aero_step(const case_spec& c) {
  if (!c.aero_step) return;
  const double s = c.aero_step->step;
  if (without_aero(c.aero))
    throw invalid_input("aero.step", seconds(s), "no aero step with aero model \"none\" (nothing to evaluate)");
  if (!(s <= c.termination.end_time))
    throw invalid_input("aero.step", seconds(s),
                        "an aero step <= termination.end_time = " + seconds(c.termination.end_time),
                        "a longer step holds the first loads for the whole run");
  if (!c.step_controller) return;
  std::visit([&](const auto& k) {
    using K = std::decay_t<decltype(k)>;
    double shortest = 0;
    std::string key;
    if constexpr (std::is_same_v<K, stepping::fixed_step_settings>) {
      shortest = k.dt;
      key = "step_controller.dt";
    } else if constexpr (requires { k.dt_min; }) {
      shortest = k.dt_min;
      key = "step_controller.dt_min";
    }
    if (!key.empty() && s < shortest * (1.0 - 1e-9))
      throw invalid_input("aero.step", seconds(s), "an aero step >= the dynamics step " + key + " = " + seconds(shortest),
                          "the aero model is sampled at accepted steps; remove aero.step to evaluate it at every stage");
  }, *c.step_controller);
}

/// The body-fixed points of the case against the store's shape: the CG and every piston's
/// station within the body's length (store.geometry's, else store.length when given), and each
/// piston's point within 1.25 maximum radii of the axis (a lug stands a little proud of the
/// skin); the initial-separation offset must not move the store up into the pylon (Pylon z is
/// down; the store touches the pylon at carriage). The offset against the aircraft's surfaces is
/// checked at build time (build.hpp), where the aircraft is made.
STORESEP_DECL void check_body_points(const case_spec& c) {
  std::optional<double> L = c.store.length;
  std::optional<double> r_max = c.store.radius;
  std::string length_key = "store.length";
  if (c.store.geometry) {
    double l = 0, r = 0;
    for (const profile_segment_spec& seg : c.store.geometry->body) {
      l += seg.length;
      if (seg.shape != profile_shape::cylinder) r = std::max(r, seg.radius);
    }
    if (c.store.length && std::abs(*c.store.length - l) > 1e-3 * l)
      throw invalid_input("store.length", si_text(*c.store.length, dimension::length),
                          "the length of store.geometry.body, " + si_text(l, dimension::length));
    L = l;
    length_key = "store.geometry.body";
    if (r > 0) r_max = std::max(r_max.value_or(0.0), r);
  }
  auto station_ok = [&](double x, const std::string& key, bool strictly) {
    const bool inside = strictly ? x > 0.0 : x >= 0.0;
    if (!inside || (L && (strictly ? !(x < *L) : !(x <= *L))))
      throw invalid_input(key, si_text(x, dimension::length),
                          L ? "a station on the store, in [0, " + si_text(*L, dimension::length) + "] aft of the nose (" +
                                  length_key + ")"
                            : std::string("a station aft of the nose (>= 0)"));
  };
  station_ok(c.store.cg_from_nose, "store.cg_from_nose", true);
  const std::vector<piston_spec> no_pistons;
  const auto* pistons = std::get_if<pistons_spec>(&c.ejector);
  const std::vector<piston_spec>& ps = pistons ? pistons->pistons : no_pistons;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const piston_spec& p = ps[i];
    const std::string at = "ejector.pistons[" + std::to_string(i) + "]";
    station_ok(p.station, at + ".station", false);
    const double d = std::hypot(p.height_above_axis, p.lateral);
    if (r_max && d > 1.25 * *r_max)
      throw invalid_input(at + ".height_above_axis",
                          si_text(d, dimension::length) + " from the store axis (height " +
                              si_text(p.height_above_axis, dimension::length) + ", lateral " +
                              si_text(p.lateral, dimension::length) + ")",
                          "a point on the store's skin: within 1.25 x its radius " + si_text(*r_max, dimension::length) +
                              " of the axis");
  }
  const auto* separation = std::get_if<initial_separation_spec>(&c.ejector);
  if (separation && separation->offset[2] < 0.0)
    throw invalid_input("ejector.offset[2]", si_text(separation->offset[2], dimension::length),
                        "an offset >= 0 along Pylon z (down): a negative one starts the store inside the pylon");
}

}  // namespace detail
STORESEP_DECL case_spec parse_case(const json& doc, const std::filesystem::path& base_dir,
                            const std::string& default_name) {
  parse_context pre{base_dir, unit_system::si};
  object_reader top(doc, "", pre, "a JSON object (the case)");
  const std::string schema = top.text("schema", std::string("\"") + schema_name + "\"");
  if (schema != schema_name)
    throw invalid_input("schema", "\"" + schema + "\"", std::string("\"") + schema_name + "\"",
                        "this reader understands version 1 of the case format");
  const unit_system units = unit_system_from_name(top.text("units", "\"SI\" or \"ft-slug-lbf\""), "units");
  const parse_context ctx{base_dir, units};
  object_reader r(doc, "", ctx, "a JSON object (the case)");
  r.optional("schema");
  r.optional("units");

  case_spec c;
  c.name = r.text_or("name", default_name, "a case name");
  c.description = r.text_or("description", "", "a description");
  c.store = parse_store(r.child("store", "an object describing the store"));
  if (r.has("carriage")) c.carriage = parse_carriage(r.child("carriage"));
  else r.optional("carriage");
  c.flight = parse_flight(r.child("flight", "an object describing the flight condition"));
  c.ejector = parse_ejector(r.child("ejector", "an object {\"model\": ...}"));
  {
    object_reader a = r.child("aero", "an object {\"model\": ...}");
    c.aero_step = detail::parse_aero_step(a);
    c.aero = parse_aero(a);
  }
  if (r.has("aircraft")) c.aircraft = parse_aircraft(r.child("aircraft", "an object {\"surfaces\", \"bodies\", ...}"));
  else r.optional("aircraft");
  c.integrator = parse_integrator(r.required("integrator", "an integrator name"), ctx);
  // A self-controlled integrator takes no step controller (checked with the pair below).
  if (r.has("step_controller") || !find_integrator(c.integrator.name)->self_controlled)
    c.step_controller = parse_step_controller(r.child("step_controller", "an object {\"model\": ...}"));
  if (r.has("constraint")) c.constraint = parse_constraint(r.child("constraint"));
  else r.optional("constraint");
  c.termination = parse_termination(r.child("termination", "an object with \"end_time\""));
  if (r.has("output")) c.output = parse_output(r.child("output"), units, c.name);
  else {
    r.optional("output");
    c.output.directory = "out/" + c.name;
    c.output.units = units;
  }
  r.finish();
  detail::check_step_sizes(c);
  detail::check_aero_step(c);
  detail::check_body_points(c);

  // The integrator and the controller must go together (simulator/policies.hpp mandates).
  const integrator_info& i = *find_integrator(c.integrator.name);
  const controller_info* k = c.step_controller ? find_controller(controller_name(*c.step_controller)) : nullptr;
  const std::string why = incompatibility(i, k);
  if (!why.empty())
    throw invalid_input(k ? "step_controller.model" : "step_controller",
                        k ? "\"" + std::string(k->name) + "\" with integrator \"" + std::string(i.name) + "\""
                          : std::string("nothing (missing)"),
                        "a step controller that goes with the integrator: " + why,
                        compatible_alternatives(i, k));
  // What the aero model needs of the rest of the case (its descriptor's `check`).
  aero_list::for_each([&](auto entry) {
    using M = typename decltype(entry)::type;
    if constexpr (requires { M::check(std::declval<const typename M::settings_type&>(), c); })
      if (const auto* m = std::get_if<typename M::settings_type>(&c.aero)) M::check(*m, c);
  });
  return c;
}

STORESEP_DECL void grid_table_model::check(const settings_type& s, const case_spec&) {
  if (s.captive_trajectory && !s.damping)
    throw invalid_input("aero.damping", "nothing (missing)",
                        "the damping derivatives Clp, Cmq, Cnr of the captive-trajectory mode",
                        "give zeros for a CTS run without damping");
}

STORESEP_DECL void slender_body_model::check(const settings_type& sb, const case_spec& c) {
  if (!c.store.geometry)
    throw invalid_input("store.geometry", "nothing (missing)",
                        "the store's body and fins {\"body\", \"fins\"} (aero model \"slender_body\" needs them)");
  if (sb.damping && sb.options.rotation_terms)
    throw invalid_input("aero.damping", "rate damping derivatives with aero model \"slender_body\"",
                        "no \"damping\": the slender-body model's rotation terms already give the damping "
                        "(report 002), it would be counted twice",
                        "set aero.options.rotation_terms to false to use handbook derivatives instead");
  if (sb.flowfield.model != flowfield_kind::uniform) {
    const std::string why = std::string("aero.flowfield.model \"") +
                            (sb.flowfield.model == flowfield_kind::grid             ? "grid"
                             : sb.flowfield.model == flowfield_kind::panel          ? "panel"
                             : sb.flowfield.model == flowfield_kind::full_potential ? "full_potential"
                                                                                    : "vortex_lattice") +
                            "\" needs it";
    if (!c.aircraft)
      throw invalid_input("aircraft", "nothing (missing)", "the aircraft configuration {\"surfaces\", ...} (" + why + ")",
                          "or use aero.flowfield.model \"uniform\" for the freestream alone");
    if (!c.carriage.cg_A)
      throw invalid_input("carriage.cg_A", "nothing (missing)",
                          "the store CG at carriage [x, y, z] in aircraft axes (" + why + ")");
  }
  // The full-potential field's explicit box: both corners, the upper above the lower.
  if (sb.flowfield.uses_full_potential() && sb.flowfield.full_potential && sb.flowfield.full_potential->box) {
    const full_potential_box_spec& b = *sb.flowfield.full_potential->box;
    const std::string path = "aero.flowfield.full_potential.box.";
    for (int i = 0; i < 3; ++i) {
      if (std::isnan(b.lower_A[i]))
        throw invalid_input(path + "lower_A", "nothing (missing)", "the box's lower corner [x, y, z] in aircraft axes");
      if (std::isnan(b.upper_A[i]))
        throw invalid_input(path + "upper_A", "nothing (missing)", "the box's upper corner [x, y, z] in aircraft axes");
    }
    for (int i = 0; i < 3; ++i)
      if (!(b.upper_A[i] > b.lower_A[i]))
        throw invalid_input(path + "upper_A", storesep::detail::to_text(b.upper_A[i]),
                            std::string("above lower_A's ") + "xyz"[i] + " = " + storesep::detail::to_text(b.lower_A[i]) +
                                " m in every component");
  }
}

namespace detail {

/// Where the reader is in the document, as a key path ("store.inertia.Ixx", "aero.t[3]").
class json_position {
 public:
  /// The path of the element being read now (the current key, or the next array element).
  std::string here() const {
    if (frames_.empty()) return "(top level)";
    const frame& f = frames_.back();
    if (f.array) return f.path + "[" + std::to_string(f.next_index) + "]";
    if (f.key.empty()) return f.path.empty() ? "(top level)" : f.path;
    return f.path.empty() ? f.key : f.path + "." + f.key;
  }

  /// nlohmann's parser callback: duplicate keys, depth and string lengths.
  bool on_event(int depth, json::parse_event_t event, const json& parsed) {
    using E = json::parse_event_t;
    switch (event) {
      case E::object_start:
      case E::array_start: {
        if (depth >= max_json_depth)
          throw invalid_input(here(), "more than " + std::to_string(max_json_depth) + " nested arrays/objects",
                              "a case nested at most " + std::to_string(max_json_depth) + " levels deep");
        std::string path = frames_.empty() ? std::string() : child_path();
        frames_.push_back(frame{std::move(path), event == E::array_start, 0, {}, {}});
        break;
      }
      case E::object_end:
      case E::array_end:
        frames_.pop_back();
        if (!frames_.empty() && frames_.back().array) ++frames_.back().next_index;
        break;
      case E::key: {
        const std::string& k = parsed.get_ref<const std::string&>();
        frame& f = frames_.back();
        f.key = k;
        check_length(k.size(), "key");
        if (!f.keys.insert(k).second)
          throw invalid_input(here(), "the key \"" + k + "\" a second time in this object",
                              "each key at most once in an object",
                              "JSON readers differ on repeated keys (this one would keep the last); remove one");
        break;
      }
      case E::value:
        if (parsed.is_string()) check_length(parsed.get_ref<const std::string&>().size(), "string");
        if (!frames_.empty() && frames_.back().array) ++frames_.back().next_index;
        break;
    }
    return true;
  }

 private:
  struct frame {
    std::string path;
    bool array = false;
    std::size_t next_index = 0;
    std::string key;
    std::set<std::string> keys;
  };
  std::string child_path() const { return here() == "(top level)" ? std::string() : here(); }
  void check_length(std::size_t n, const char* what) const {
    if (n > max_json_string)
      throw invalid_input(here(), "a " + std::string(what) + " of " + std::to_string(n) + " characters",
                          "at most " + std::to_string(max_json_string) + " characters");
  }
  std::vector<frame> frames_;
};

}  // namespace detail

namespace detail {
/// Parses JSON text into a tree under the limits above. `source` names the file or "case text".
/// @throws invalid_input naming the key path (repeated key, nesting, string length, a number out
///         of range) or `source` with the line and column (malformed JSON).
STORESEP_DECL json parse_json(const std::string& text, const std::string& source, const std::string& name = {}) {
  const std::string in = name.empty() ? source : name;
  if (text.size() > max_case_file_bytes)
    throw invalid_input(source, std::to_string(text.size()) + " bytes",
                        "a case of at most " + std::to_string(max_case_file_bytes) + " bytes (64 MiB)");
  json_position pos;
  try {
    return json::parse(text, [&pos](int d, json::parse_event_t e, json& v) { return pos.on_event(d, e, v); });
  } catch (const json::parse_error& e) {
    throw invalid_input(source, (name.empty() ? "" : name + ": ") + "malformed JSON at byte " + std::to_string(e.byte) +
                                    " (in " + pos.here() + ")",
                        "valid JSON", e.what());
  } catch (const json::out_of_range& e) {  // 406: a number beyond double's range (1e400)
    throw invalid_input(pos.here(), "a number out of range in " + in, "a number within double range (|x| < 1.8e308)",
                        e.what());
  } catch (const json::exception& e) {
    throw invalid_input(pos.here(), "unreadable JSON in " + in, "valid JSON", e.what());
  }
}

}  // namespace detail
STORESEP_DECL case_spec parse_case_file(const std::filesystem::path& file) {
  std::error_code ec;
  const std::string name = "\"" + file.string() + "\"";
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(status))
    throw invalid_input("case file", name + " (no such file)", "an existing, readable JSON file");
  if (!std::filesystem::is_regular_file(status))
    throw invalid_input("case file", name + (std::filesystem::is_directory(status) ? " (a directory)" : " (not a regular file)"),
                        "an existing, readable JSON file");
  const auto size = std::filesystem::file_size(file, ec);
  if (!ec && size > max_case_file_bytes)
    throw invalid_input("case file", name + " (" + std::to_string(size) + " bytes)",
                        "a case file of at most " + std::to_string(max_case_file_bytes) + " bytes (64 MiB)");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw invalid_input("case file", name, "an existing, readable JSON file");
  std::string text(static_cast<std::size_t>(ec ? 0 : size), '\0');
  if (!ec && !in.read(text.data(), static_cast<std::streamsize>(text.size())))
    throw invalid_input("case file", name + " (read error)", "an existing, readable JSON file");
  const json doc = detail::parse_json(text, "case file", name);
  try {
    return parse_case(doc, file.parent_path(), file.stem().string());
  } catch (const json::exception& e) {  // a reader path that met an unexpected JSON type
    throw invalid_input("case file", name, "a case readable by this reader", e.what());
  }
}

STORESEP_DECL case_spec parse_case_text(const std::string& text, const std::filesystem::path& base_dir,
                                 const std::string& default_name) {
  const json doc = detail::parse_json(text, "case text");
  try {
    return parse_case(doc, base_dir, default_name);
  } catch (const json::exception& e) {
    throw invalid_input("case text", "unreadable JSON", "a case readable by this reader", e.what());
  }
}

}  // namespace storesep::io::case_file
