#pragma once
/// @file
/// The case-file layer's nlohmann-json interface, for its implementation files (and tests that
/// build case documents in memory): the JSON reader (`object_reader`), the section parsers,
/// `parse_case` of a JSON document and `to_json` of a case. The public headers (parse.hpp,
/// write.hpp, build.hpp) take text, paths and the spec structs and do not include nlohmann-json.

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>

#include <nlohmann/json.hpp>

#include "storesep/core/config.hpp"
#include "storesep/core/error.hpp"
#include "storesep/core/units.hpp"
#include "storesep/io/case_file/case_spec.hpp"
#include "storesep/io/case_file/units_spec.hpp"

namespace storesep::io::case_file {

namespace detail {
/// A JSON value for an error message, shortened (bounded work whatever the value).
STORESEP_DECL std::string shown(const nlohmann::json& v);
STORESEP_DECL std::string type_name(const nlohmann::json& v);
STORESEP_DECL std::string si_text(double v, dimension d);
STORESEP_DECL void append_quoted(std::string& list, std::string_view name);
STORESEP_DECL bool is_comment_key(const std::string& k);
}  // namespace detail


using json = nlohmann::json;

/// Where relative CSV paths start, and the unit system of plain numbers.
struct parse_context {
  std::filesystem::path base_dir;
  unit_system units = unit_system::si;
};

/// A number of dimension `d`: plain (in `sys`, angles in degrees) or {"value": v, "unit": u}.
/// @throws invalid_input naming `path` (or `path.unit`) for a wrong type or an unknown unit.
STORESEP_DECL double read_quantity(const json& v, const std::string& path, dimension d, unit_system sys);

namespace detail {
/// An array of exactly three finite quantities of dimension `d`.
STORESEP_DECL triple read_triple(const json& v, const std::string& path, dimension d, unit_system sys);
}  // namespace detail

/// Reads one JSON object: typed accessors that name the key path, and a check for unknown keys.
class object_reader {
 public:
  /// @throws invalid_input naming `path` unless `j` is an object.
  object_reader(const json& j, std::string path, const parse_context& ctx,
                std::string_view what = "an object")
      : j_(j), path_(std::move(path)), ctx_(ctx) {
    if (!j.is_object()) throw invalid_input(path_.empty() ? "(top level)" : path_, detail::type_name(j), std::string(what));
  }

  const std::string& path() const { return path_; }
  const parse_context& context() const { return ctx_; }
  std::string key_path(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  }
  bool has(std::string_view key) const { return j_.contains(key); }

  /// The value at `key`; missing: invalid_input "<path>.<key>: got nothing (missing), expected …".
  const json& required(std::string_view key, std::string_view expected) {
    used_.insert(std::string(key));
    if (!j_.contains(key)) throw invalid_input(key_path(key), "nothing (missing)", std::string(expected));
    return j_[std::string(key)];
  }
  const json* optional(std::string_view key) {
    used_.insert(std::string(key));
    return j_.contains(key) ? &j_[std::string(key)] : nullptr;
  }

  double quantity(std::string_view key, dimension d) {
    return read_quantity(required(key, describe(d) + " [" + default_unit_name(d, ctx_.units) + "]"),
                         key_path(key), d, ctx_.units);
  }
  std::optional<double> optional_quantity(std::string_view key, dimension d) {
    const json* v = optional(key);
    if (!v) return std::nullopt;
    return read_quantity(*v, key_path(key), d, ctx_.units);
  }
  double quantity_or(std::string_view key, dimension d, double si_default) {
    return optional_quantity(key, d).value_or(si_default);
  }

  /// A quantity that must satisfy `ok` (a range); the message states `expected`.
  template <class Predicate>
  double checked(std::string_view key, dimension d, Predicate ok, std::string_view expected,
                 std::optional<double> si_default = std::nullopt) {
    const bool given = has(key);
    const double v = si_default ? quantity_or(key, d, *si_default) : quantity(key, d);
    if (!given) return v;  // the default (possibly "unlimited") is not range-checked
    if (!ok(v)) throw invalid_input(key_path(key), as_written(j_[std::string(key)], v, d), std::string(expected));
    return v;
  }

  /// The value as the file gives it, and in SI when that differs: "-0.33 ft (-0.100584 m)".
  std::string as_written(const json& node, double si, dimension d) const {
    std::string w = node.is_number() ? node.dump() + " " + default_unit_name(d, ctx_.units) : detail::shown(node);
    if (w.size() > 2 && w.compare(w.size() - 2, 2, " 1") == 0) w.resize(w.size() - 2);
    const std::string s = detail::si_text(si, d);
    if (node.is_number() && default_factor(d, ctx_.units) == 1.0 && d != dimension::angle &&
        d != dimension::angular_velocity)
      return s;
    w += " (";
    w += s;
    w += ")";
    return w;
  }

  std::string text(std::string_view key, std::string_view expected = "a string") {
    const json& v = required(key, expected);
    if (!v.is_string()) throw invalid_input(key_path(key), detail::type_name(v), std::string(expected));
    return v.get<std::string>();
  }
  std::string text_or(std::string_view key, std::string def, std::string_view expected = "a string") {
    if (!has(key)) {
      used_.insert(std::string(key));
      return def;
    }
    return text(key, expected);
  }
  bool flag_or(std::string_view key, bool def) {
    const json* v = optional(key);
    if (!v) return def;
    if (!v->is_boolean()) throw invalid_input(key_path(key), detail::type_name(*v), "true or false");
    return v->get<bool>();
  }
  /// A whole number >= `minimum`.
  std::size_t count_or(std::string_view key, std::size_t def, std::size_t minimum) {
    const json* v = optional(key);
    if (!v) return def;
    const std::string expected = "a whole number >= " + std::to_string(minimum);
    if (!v->is_number()) throw invalid_input(key_path(key), detail::type_name(*v), expected);
    const double d = v->get<double>();
    if (!(d >= static_cast<double>(minimum)) || std::floor(d) != d || d > 1e15)
      throw invalid_input(key_path(key), v->dump(), expected);
    return static_cast<std::size_t>(d);
  }

  /// One of the named choices at `key` (or `def` when absent and a default is given).
  template <class Enum>
  Enum choice(std::string_view key, std::initializer_list<std::pair<std::string_view, Enum>> options,
              std::optional<Enum> def = std::nullopt, std::string_view hint = {}) {
    std::string names;
    for (const auto& [n, e] : options) detail::append_quoted(names, n);
    if (def && !has(key)) {
      used_.insert(std::string(key));
      return *def;
    }
    const json& v = required(key, "one of " + names);
    if (v.is_string())
      for (const auto& [n, e] : options)
        if (v.get<std::string>() == n) return e;
    throw invalid_input(key_path(key), detail::type_name(v), "one of " + names, std::string(hint));
  }

  object_reader child(std::string_view key, std::string_view what = "an object") {
    return object_reader(required(key, what), key_path(key), ctx_, what);
  }

  /// Rejects keys that were never asked for (misspellings), naming the accepted ones.
  void finish(std::string_view context_note = {}) const {
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      if (used_.count(it.key()) || detail::is_comment_key(it.key())) continue;
      std::string known;
      for (const std::string& k : used_) known += (known.empty() ? "" : ", ") + k;
      throw invalid_input(key_path(it.key()), detail::shown(it.value()),
                          "no such key" + (context_note.empty() ? std::string() : " " + std::string(context_note)) +
                              "; accepted here: " + known,
                          "free text goes under \"comment\", \"note\" or a key starting with '_'");
    }
  }

 private:
  const json& j_;
  std::string path_;
  const parse_context& ctx_;
  std::set<std::string> used_;
};

// ---------------------------------------------------------------------------------------------
// Sections
// ---------------------------------------------------------------------------------------------

STORESEP_DECL store_spec parse_store(object_reader r);

STORESEP_DECL carriage_spec parse_carriage(object_reader r);

STORESEP_DECL flight_spec parse_flight(object_reader r);

STORESEP_DECL ejector_spec parse_ejector(object_reader r);

STORESEP_DECL aero_spec parse_aero(object_reader r);

STORESEP_DECL integrator_spec parse_integrator(const json& v, const parse_context& ctx);

STORESEP_DECL controller_spec parse_step_controller(object_reader r);

STORESEP_DECL constraint_spec parse_constraint(object_reader r);

STORESEP_DECL termination_spec parse_termination(object_reader r);

STORESEP_DECL output_spec parse_output(object_reader r, unit_system case_units, const std::string& name);

// ---------------------------------------------------------------------------------------------
// The whole case
// ---------------------------------------------------------------------------------------------

/// A case from its JSON document. `base_dir` is where relative CSV paths start; `default_name`
/// names the case when it has no "name" (the file's stem).
/// @throws invalid_input naming the key path of the first bad or missing field.
STORESEP_DECL case_spec parse_case(const json& doc, const std::filesystem::path& base_dir,
                            const std::string& default_name = "case");
/// `store.geometry`: {"body": [segments], "fins": [fin sets]}.
STORESEP_DECL store_geometry_spec parse_store_geometry(object_reader r);

/// `aircraft`: {"surfaces": [...], "bodies": [...], "reference_area", "options"}.
STORESEP_DECL aircraft_spec parse_aircraft(object_reader r);

// ---------------------------------------------------------------------------------------------
// Writing (write.hpp)
// ---------------------------------------------------------------------------------------------

/// The JSON of a step controller (case_resolved.json, summary.json).
STORESEP_DECL nlohmann::json controller_json(const controller_spec& s);
/// The JSON of an aero model: "model" and its listing (case_resolved.json).
STORESEP_DECL nlohmann::json aero_json(const aero_spec& s);
/// The JSON of an ejector: its "model" and its spec's keys (inline data, SI).
STORESEP_DECL nlohmann::json ejector_json(const ejector_spec& s);
/// The JSON of an integrator: its name, or an object with the odeint tolerances.
STORESEP_DECL nlohmann::json integrator_json(const integrator_spec& s);
/// The case as a document `parse_case` reads back to the same `case_spec` (SI, data inline).
STORESEP_DECL nlohmann::json to_json(const case_spec& c);

}  // namespace storesep::io::case_file

// The definitions (header-only form): after the declarations above, which they use.
#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/io/case_file/parse.hpp"
#  include "storesep/io/case_file/write.hpp"
#endif
