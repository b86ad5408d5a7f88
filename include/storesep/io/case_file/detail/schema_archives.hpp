#pragma once
/// @file
/// The three archives that a settings struct's one `serialize` listing (core/schema.hpp) is
/// run through: `schema_reader` (case-file JSON → settings, units converted, ranges and unknown
/// keys checked), `schema_writer` (settings → JSON that the reader reads back to the same
/// settings: SI, angles as {"value", "unit": "rad"}) and `schema_printer` (one summary line).
/// For the case-file layer's implementation files (it includes nlohmann-json).

#include <array>
#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "storesep/core/error.hpp"
#include "storesep/core/schema.hpp"
#include "storesep/io/case_file/detail/json.hpp"

namespace storesep::io::case_file::detail {

/// Reads a settings struct from one JSON object (`object_reader`); the caller's `finish()`
/// then rejects the keys the listing did not ask for. Absent optional fields keep the
/// struct's defaults, which are not range-checked.
class schema_reader {
 public:
  static constexpr bool reading = true;
  explicit schema_reader(object_reader& r) : r_(r) {}

  bool has(std::string_view key) const { return r_.has(key); }

  template <class Ok>
  void required(std::string_view key, double& v, schema::dimension d, Ok ok, std::string_view expected) {
    v = r_.checked(key, d, ok, expected);
  }
  template <class Ok>
  void optional(std::string_view key, double& v, schema::dimension d, Ok ok, std::string_view expected) {
    v = r_.checked(key, d, ok, expected, v);
  }
  void flag(std::string_view key, bool& b) { b = r_.flag_or(key, b); }

  template <class T>
  void required_object(std::string_view key, T& s, std::string_view what) {
    object_reader c = r_.child(key, what);
    schema_reader a(c);
    s.serialize(a);
    c.finish();
  }
  template <class T>
  void optional_object(std::string_view key, T& s, std::string_view what) {
    if (r_.has(key)) required_object(key, s, what);
    else r_.optional(key);
  }
  /// Absent: nullopt; present: read into a default-constructed T.
  template <class T>
  void maybe_object(std::string_view key, std::optional<T>& s, std::string_view what) {
    if (!r_.has(key)) {
      r_.optional(key);
      s.reset();
      return;
    }
    s.emplace();
    required_object(key, *s, what);
  }
  /// Absent: nullopt; present: checked as `required`.
  template <class Ok>
  void maybe(std::string_view key, std::optional<double>& v, schema::dimension d, Ok ok, std::string_view expected) {
    if (!r_.has(key)) {
      r_.optional(key);
      v.reset();
      return;
    }
    v = r_.checked(key, d, ok, expected);
  }
  /// Three quantities of dimension `d` (each finite); absent: unchanged.
  void triple(std::string_view key, std::array<double, 3>& v, schema::dimension d) {
    if (const nlohmann::json* j = r_.optional(key)) v = read_triple(*j, r_.key_path(key), d, r_.context().units);
  }
  /// One of the named choices; absent: unchanged, unless `required`.
  template <class Enum>
  void choice(std::string_view key, Enum& v, std::initializer_list<std::pair<std::string_view, Enum>> options,
              bool required = false) {
    v = required ? r_.choice<Enum>(key, options) : r_.choice<Enum>(key, options, v);
  }
  /// A string; absent: unchanged.
  void text(std::string_view key, std::string& v, std::string_view expected = "a string") {
    v = r_.text_or(key, v, expected);
  }
  /// A whole number >= minimum; absent: unchanged.
  template <class Int>
  void integer(std::string_view key, Int& v, std::size_t minimum) {
    v = static_cast<Int>(r_.count_or(key, static_cast<std::size_t>(v), minimum));
  }
  /// A non-empty array of objects, each a T with its own `serialize` (required).
  template <class T>
  void list(std::string_view key, std::vector<T>& v, std::string_view what) {
    const nlohmann::json& a = r_.required(key, "a non-empty array of " + std::string(what));
    if (!a.is_array() || a.empty())
      throw invalid_input(r_.key_path(key), type_name(a), "a non-empty array of " + std::string(what));
    v.clear();
    for (std::size_t i = 0; i < a.size(); ++i) {
      object_reader c(a[i], r_.key_path(key) + "[" + std::to_string(i) + "]", r_.context(), what);
      schema_reader sub(c);
      T item{};
      if constexpr (requires { item.serialize(sub, i); })
        item.serialize(sub, i);  // the index, for defaults such as "piston 2"
      else
        item.serialize(sub);
      c.finish();
      v.push_back(std::move(item));
    }
  }
  /// A field the case-file layer reads its own way (CSV or inline data): `Codec::read(r, key, v)`.
  template <class T, class Codec>
  void custom(std::string_view key, T& v, Codec) {
    Codec::read(r_, key, v);
  }

  object_reader& reader() { return r_; }

 private:
  object_reader& r_;
};

/// Reads `s` from all of `r` and rejects other keys (`note` says for what, in the message).
template <class T>
void read_settings(object_reader& r, T& s, std::string_view note = {}) {
  schema_reader a(r);
  s.serialize(a);
  r.finish(note);
}

/// What the writer and the printer share: an output archive has every field, so an optional
/// field is a required one and an absent `std::optional` is skipped (CRTP over `required` and
/// `required_object`).
template <class Derived>
class schema_output {
 public:
  static constexpr bool reading = false;
  bool has(std::string_view) const { return false; }

  template <class Ok>
  void optional(std::string_view key, const double& v, schema::dimension d, Ok ok, std::string_view e) {
    self().required(key, v, d, ok, e);
  }
  template <class Ok>
  void maybe(std::string_view key, const std::optional<double>& v, schema::dimension d, Ok ok, std::string_view e) {
    if (v) self().required(key, *v, d, ok, e);
  }
  template <class T>
  void optional_object(std::string_view key, const T& s, std::string_view what) {
    self().required_object(key, s, what);
  }
  template <class T>
  void maybe_object(std::string_view key, const std::optional<T>& s, std::string_view what) {
    if (s) self().required_object(key, *s, what);
  }

 protected:
  /// Runs `s`'s listing through `a` (`serialize(a)`, or `serialize(a, 0)` for list items).
  template <class T, class A>
  static void run_listing(const T& s, A& a) {
    if constexpr (requires { const_cast<T&>(s).serialize(a, std::size_t{0}); })
      const_cast<T&>(s).serialize(a, std::size_t{0});
    else
      const_cast<T&>(s).serialize(a);
  }

 private:
  Derived& self() { return static_cast<Derived&>(*this); }
};

/// Writes a settings struct into a JSON object. `serialize` is a non-const member (one listing
/// for reading and writing, as in Boost.Serialization); the writer only reads the fields.
class schema_writer : public schema_output<schema_writer> {
 public:
  explicit schema_writer(nlohmann::json& j) : j_(j) {}

  template <class Ok>
  void required(std::string_view key, const double& v, schema::dimension d, Ok, std::string_view) {
    j_[std::string(key)] = quantity(v, d);
  }
  void flag(std::string_view key, const bool& b) { j_[std::string(key)] = b; }

  template <class T>
  void required_object(std::string_view key, const T& s, std::string_view) {
    j_[std::string(key)] = written(s);
  }
  void triple(std::string_view key, const std::array<double, 3>& v, schema::dimension d) {
    j_[std::string(key)] = nlohmann::json::array({quantity(v[0], d), quantity(v[1], d), quantity(v[2], d)});
  }
  template <class Enum>
  void choice(std::string_view key, const Enum& v, std::initializer_list<std::pair<std::string_view, Enum>> options,
              bool = false) {
    for (const auto& [name, e] : options)
      if (e == v) j_[std::string(key)] = std::string(name);
  }
  void text(std::string_view key, const std::string& v, std::string_view = {}) { j_[std::string(key)] = v; }
  template <class Int>
  void integer(std::string_view key, const Int& v, std::size_t) {
    j_[std::string(key)] = v;
  }
  template <class T>
  void list(std::string_view key, const std::vector<T>& v, std::string_view) {
    nlohmann::json a = nlohmann::json::array();
    for (const T& item : v) a.push_back(written(item));
    j_[std::string(key)] = a;
  }
  template <class T, class Codec>
  void custom(std::string_view key, const T& v, Codec) {
    Codec::write(j_, key, v);
  }

  /// The JSON object of `s`.
  template <class T>
  static nlohmann::json written(const T& s) {
    nlohmann::json j = nlohmann::json::object();
    schema_writer a(j);
    run_listing(s, a);
    return j;
  }

  /// SI as a plain number in a case with "units": "SI", except angles and angular rates, whose
  /// plain numbers mean degrees: those carry their unit.
  static nlohmann::json quantity(double v, schema::dimension d) {
    if (d == schema::dimension::angle) return nlohmann::json{{"value", v}, {"unit", "rad"}};
    if (d == schema::dimension::angular_velocity) return nlohmann::json{{"value", v}, {"unit", "rad/s"}};
    return v;
  }

 private:
  nlohmann::json& j_;
};

/// Prints a settings struct as "key value unit, ..." (SI; nested keys as "tolerance.relative").
class schema_printer : public schema_output<schema_printer> {
 public:
  explicit schema_printer(std::string& out, std::string prefix = {}) : out_(out), prefix_(std::move(prefix)) {}

  template <class Ok>
  void required(std::string_view key, const double& v, schema::dimension d, Ok, std::string_view) {
    item(key, si_text(v, d));
  }
  void flag(std::string_view key, const bool& b) { item(key, b ? "true" : "false"); }

  template <class T>
  void required_object(std::string_view key, const T& s, std::string_view) {
    schema_printer p(out_, prefix_ + std::string(key) + ".");
    run_listing(s, p);
  }
  void triple(std::string_view key, const std::array<double, 3>& v, schema::dimension d) {
    item(key, "(" + si_text(v[0], d) + ", " + si_text(v[1], d) + ", " + si_text(v[2], d) + ")");
  }
  template <class Enum>
  void choice(std::string_view key, const Enum& v, std::initializer_list<std::pair<std::string_view, Enum>> options,
              bool = false) {
    for (const auto& [name, e] : options)
      if (e == v) item(key, std::string(name));
  }
  void text(std::string_view key, const std::string& v, std::string_view = {}) { item(key, "\"" + v + "\""); }
  template <class Int>
  void integer(std::string_view key, const Int& v, std::size_t) {
    item(key, std::to_string(v));
  }
  template <class T>
  void list(std::string_view key, const std::vector<T>& v, std::string_view) {
    item(key, std::to_string(v.size()) + " item(s)");
  }
  template <class T, class Codec>
  void custom(std::string_view key, const T& v, Codec) {
    if constexpr (requires { Codec::text(v); }) item(key, Codec::text(v));
  }

  /// "key value unit, ..." of `s`.
  template <class T>
  static std::string printed(const T& s) {
    std::string out;
    schema_printer p(out);
    run_listing(s, p);
    return out;
  }

 private:
  void item(std::string_view key, const std::string& value) {
    if (!out_.empty()) out_ += ", ";
    out_ += prefix_;
    out_ += key;
    out_ += ' ';
    out_ += value;
  }
  std::string& out_;
  std::string prefix_;
};

}  // namespace storesep::io::case_file::detail
