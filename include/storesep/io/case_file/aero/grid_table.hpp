#pragma once
/// @file
/// Aero model "grid_table" of a case file: coefficients on a rectilinear grid of up to nine
/// variables (aero/grid_table_aero.hpp), from `"csv": "file.csv"` (one row per node) or inline
/// `"axes"` and `"values"`; `"captive_trajectory"` (CTS quasi-steady mode, needs damping),
/// `"out_of_range"`, optional damping.

#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "storesep/io/case_file/aero/shared.hpp"

namespace storesep::io::case_file {

struct grid_axis_spec {
  std::string name;  ///< dx, dy, dz, psi, theta, phi, alpha, beta, mach (aero/grid_table_aero.hpp)
  std::vector<double> nodes;  ///< SI (m, rad)
  bool operator==(const grid_axis_spec&) const = default;
};

struct grid_table_data {
  std::vector<grid_axis_spec> axes;
  std::vector<coefficient_row> rows;  ///< one per node, last axis fastest
  bool operator==(const grid_table_data&) const = default;
};

/// The grid's file format: read from CSV or inline axes and values (impl/parse.ipp), written
/// inline as "axes" (angles with "unit": "rad") and "values" (`Json`: the model's JSON object).
struct grid_table_codec {
  STORESEP_DECL static void read(object_reader& r, std::string_view key, grid_table_data& v);
  template <class Json>
  static void write(Json& j, std::string_view, const grid_table_data& v) {
    Json axes = Json::array();
    for (const grid_axis_spec& a : v.axes) {
      const bool angle = a.name != "dx" && a.name != "dy" && a.name != "dz" && a.name != "mach";
      Json axis{{"name", a.name}, {"nodes", a.nodes}};
      if (angle) axis["unit"] = "rad";
      axes.push_back(axis);
    }
    j["axes"] = axes;
    Json values = Json::array();
    for (const coefficient_row& r : v.rows) values.push_back(Json::array({r[0], r[1], r[2], r[3], r[4], r[5]}));
    j["values"] = values;
  }
};

struct grid_table_spec {
  grid_table_data table{};
  bool captive_trajectory = false;  ///< read in CTS quasi-steady mode
  range_policy out_of_range = range_policy::error;
  std::optional<damping_spec> damping;
  bool operator==(const grid_table_spec&) const = default;
  template <class Archive>
  void serialize(Archive& a) {
    a.custom("csv", table, grid_table_codec{});
    a.flag("captive_trajectory", captive_trajectory);
    list_out_of_range(a, out_of_range);
    list_damping(a, damping);
  }
};

struct grid_table_model {
  using settings_type = grid_table_spec;
  STORESEP_DECL static aero_build build(const settings_type& s, const case_spec& c, const flight_condition<double>& fc);
  /// The captive-trajectory mode needs the damping derivatives.
  STORESEP_DECL static void check(const settings_type& s, const case_spec& c);
  /// " (captive-trajectory mode)" on the summary line.
  STORESEP_DECL static void describe(std::ostream& out, const settings_type& s);
};

}  // namespace storesep::io::case_file
