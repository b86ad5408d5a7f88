#pragma once
/// @file
/// The vocabulary of a policy's settings schema: the one listing of its fields from which the
/// case-file layer reads, writes back and prints them (issue 9 item 1; the idea of
/// `restart_archive` and of Boost.Serialization / Drake's `Serialize(Archive*)`).
///
/// A settings struct lists its fields once, in a member template:
///
///   struct fixed_step_settings {
///     double dt = 1e-4;
///     template <class Archive> void serialize(Archive& a) {
///       a.required("dt", dt, schema::dimension::time, schema::positive, "a step > 0 s");
///     }
///   };
///
/// What an archive offers (`io/case_file/detail/schema_archives.hpp` has the reader, the writer
/// and the summary printer; any type with these members is an archive):
///
/// | call                                         | meaning |
/// |----------------------------------------------|---------|
/// | `a.required(key, v, dim, ok, expected)`       | a number of dimension `dim` that must be given and satisfy `ok` |
/// | `a.optional(key, v, dim, ok, expected)`       | the same, keeping `v`'s current value (the default) when absent |
/// | `a.flag(key, b)`                              | an optional true/false |
/// | `a.required_object(key, s, what)`             | a nested settings struct (its own `serialize`) that must be given |
/// | `a.optional_object(key, s, what)`             | the same, left at its defaults when absent |
/// | `a.maybe(key, opt, dim, ok, expected)`        | an optional number held as `std::optional<double>` (absent: none) |
/// | `a.maybe_object(key, opt, what)`              | a nested struct held as `std::optional<T>` |
/// | `a.triple(key, arr, dim)`                     | three numbers of one dimension (`std::array<double, 3>`), optional |
/// | `a.choice(key, e, {{"name", value}, ...}[, required])` | one of named enum values |
/// | `a.text(key, s)`, `a.integer(key, n, minimum)`, `a.flag(key, b)` | a string, a whole number, true/false (optional) |
/// | `a.list(key, vec, what)`                      | a non-empty array of nested structs (`serialize(a)` or `serialize(a, index)`) |
/// | `a.custom(key, v, Codec{})`                   | a field the file format reads its own way (CSV or inline tables) |
/// | `Archive::reading`, `a.has(key)`              | for alternative spellings a reader accepts (writers write one form) |
///
/// Every number is SI in the struct; the archive converts units at the boundary. A reader
/// rejects keys the listing does not name, so a misspelt key is an error, not a default.
/// This header includes nothing: policies include it to describe their settings without
/// depending on any file format.

#include <cmath>

namespace storesep::schema {

/// The physical dimension of a field: decides its units in a case file (`units_spec.hpp`).
enum class dimension {
  length,
  mass,
  force,
  moment_of_inertia,
  area,
  density,
  velocity,
  acceleration,
  angle,
  angular_velocity,
  time,
  per_angle,
  per_angle_squared,
  dimensionless,
};

/// The range checks fields use (the sentence of the message is the field's `expected`).
inline constexpr auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
inline constexpr auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
inline constexpr auto finite = [](double v) { return std::isfinite(v); };

}  // namespace storesep::schema
