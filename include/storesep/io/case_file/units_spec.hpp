#pragma once
/// @file
/// Units of a case file: the unit systems, the dimensions of the quantities a case holds, and
/// the unit names accepted for each (all converted to SI at the boundary, `core/units.hpp`).
///
/// A plain number is in the case's unit system (top-level `"units"`), except that angles are
/// always degrees and angular rates degrees per second unless a unit is given; times are
/// seconds in both systems. Any number may instead be written `{"value": 1.2, "unit": "m"}`.
///
/// | dimension          | SI        | ft-slug-lbf  | other accepted names |
/// |--------------------|-----------|--------------|----------------------|
/// | length             | m         | ft           | in, mm, cm |
/// | mass               | kg        | slug         | lbm |
/// | force              | N         | lbf          | kN |
/// | moment_of_inertia  | kg m^2    | slug ft^2    | |
/// | area               | m^2       | ft^2         | in^2 |
/// | density            | kg/m^3    | slug/ft^3    | |
/// | velocity           | m/s       | ft/s         | kt, km/h |
/// | acceleration       | m/s^2     | ft/s^2       | |
/// | angle              | deg       | deg          | rad |
/// | angular_velocity   | deg/s     | deg/s        | rad/s |
/// | time               | s         | s            | ms |
/// | per_angle          | 1/rad     | 1/rad        | 1/deg (stability derivatives) |
/// | per_angle_squared  | 1/rad^2   | 1/rad^2      | 1/deg^2 |
/// | dimensionless      | 1         | 1            | - |
///
/// Unit names are compared after removing blanks, `*`, `.` and `·`, so "kg m^2", "kg*m^2" and
/// "kg.m^2" are the same; "fps" is ft/s.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "storesep/core/config.hpp"
#include "storesep/core/error.hpp"
#include "storesep/core/schema.hpp"
#include "storesep/core/units.hpp"

namespace storesep::io::case_file {

/// The unit system plain numbers of a case file (or of a CSV file) are in.
enum class unit_system { si, ft_slug_lbf };

STORESEP_DECL const char* to_string(unit_system u);

/// @throws invalid_input naming `field` unless `name` is "SI" or "ft-slug-lbf".
STORESEP_DECL unit_system unit_system_from_name(std::string_view name, const std::string& field);

/// The dimension of a quantity (core/schema.hpp).
using dimension = storesep::schema::dimension;

namespace detail {

struct unit_entry {
  std::string_view name;  ///< normalised spelling
  double to_si;           ///< multiply by this to get SI (radians for angles)
};

struct dimension_units {
  dimension dim;
  std::string_view description;
  std::string_view si_default, imperial_default;  ///< defaults of the two systems
  std::array<unit_entry, 6> units;                ///< accepted names (empty names unused)
};

inline constexpr double lbm = 0.45359237;  // [kg], exact
inline constexpr double knot = 1852.0 / 3600.0;  // [m/s], exact

// clang-format off
inline constexpr std::array<dimension_units, 14> unit_table{{
  {dimension::length, "a length", "m", "ft",
   {{{"m", 1.0}, {"ft", units::foot}, {"in", units::inch}, {"mm", 1e-3}, {"cm", 1e-2}, {"", 0}}}},
  {dimension::mass, "a mass", "kg", "slug",
   {{{"kg", 1.0}, {"slug", units::slug}, {"lbm", lbm}, {"", 0}, {"", 0}, {"", 0}}}},
  {dimension::force, "a force", "N", "lbf",
   {{{"N", 1.0}, {"lbf", units::pound_force}, {"kN", 1e3}, {"", 0}, {"", 0}, {"", 0}}}},
  {dimension::moment_of_inertia, "a moment of inertia", "kgm^2", "slugft^2",
   {{{"kgm^2", 1.0}, {"slugft^2", units::slug_foot2}, {"", 0}, {"", 0}, {"", 0}, {"", 0}}}},
  {dimension::area, "an area", "m^2", "ft^2",
   {{{"m^2", 1.0}, {"ft^2", units::foot * units::foot}, {"in^2", units::inch * units::inch},
     {"", 0}, {"", 0}, {"", 0}}}},
  {dimension::density, "a density", "kg/m^3", "slug/ft^3",
   {{{"kg/m^3", 1.0}, {"slug/ft^3", units::slug_per_foot3}, {"", 0}, {"", 0}, {"", 0}, {"", 0}}}},
  {dimension::velocity, "a velocity", "m/s", "ft/s",
   {{{"m/s", 1.0}, {"ft/s", units::foot}, {"fps", units::foot}, {"kt", knot},
     {"km/h", 1.0 / 3.6}, {"", 0}}}},
  {dimension::acceleration, "an acceleration", "m/s^2", "ft/s^2",
   {{{"m/s^2", 1.0}, {"ft/s^2", units::foot}, {"", 0}, {"", 0}, {"", 0}, {"", 0}}}},
  {dimension::angle, "an angle", "deg", "deg",
   {{{"deg", units::degree}, {"rad", 1.0}, {"", 0}, {"", 0}, {"", 0}, {"", 0}}}},
  {dimension::angular_velocity, "an angular velocity", "deg/s", "deg/s",
   {{{"deg/s", units::degree}, {"rad/s", 1.0}, {"", 0}, {"", 0}, {"", 0}, {"", 0}}}},
  {dimension::time, "a time", "s", "s",
   {{{"s", 1.0}, {"ms", 1e-3}, {"", 0}, {"", 0}, {"", 0}, {"", 0}}}},
  {dimension::per_angle, "a derivative per angle", "1/rad", "1/rad",
   {{{"1/rad", 1.0}, {"1/deg", 1.0 / units::degree}, {"", 0}, {"", 0}, {"", 0}, {"", 0}}}},
  {dimension::per_angle_squared, "a derivative per angle squared", "1/rad^2", "1/rad^2",
   {{{"1/rad^2", 1.0}, {"1/deg^2", 1.0 / (units::degree * units::degree)}, {"", 0}, {"", 0}, {"", 0}, {"", 0}}}},
  {dimension::dimensionless, "a dimensionless number", "1", "1",
   {{{"1", 1.0}, {"-", 1.0}, {"", 0}, {"", 0}, {"", 0}, {"", 0}}}},
}};
// clang-format on

}  // namespace detail

/// Description of a dimension for messages ("a length").
STORESEP_DECL std::string describe(dimension d);

/// The accepted unit names of a dimension, for messages: "m, ft, in, mm, cm".
STORESEP_DECL std::string accepted_units(dimension d);

/// Factor to SI of a named unit of dimension `d`, or nothing when the name is not one of its units.
STORESEP_DECL std::optional<double> unit_factor(dimension d, std::string_view unit);

/// Factor to SI of a plain number of dimension `d` in unit system `sys`.
STORESEP_DECL double default_factor(dimension d, unit_system sys);

/// The unit a plain number of dimension `d` is in, in system `sys` (for headers and messages).
STORESEP_DECL std::string default_unit_name(dimension d, unit_system sys);

}  // namespace storesep::io::case_file

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/io/case_file/impl/units_spec.ipp"
#endif
