#pragma once
/// @file
/// Ejector model "prescribed_motion" of a case file (`ejectors/prescribed_motion.hpp`): the
/// store's pose from carriage as a table of time (report 003's measured stroke phase). Keys:
/// "table" ([[t, x, y, z, psi, theta, phi], ...], Flight axes) or "csv" (those columns), and
/// "velocity_estimate". The table's `read` is defined in impl/parse.ipp (CSV or inline), its
/// `write` here (inline; the JSON type is a template parameter).

#include <string_view>
#include <vector>

#include "storesep/core/schema.hpp"

namespace storesep::io {
template <class Scalar>
class any_ejector;
}  // namespace storesep::io

namespace storesep::io::case_file {

class object_reader;

enum class velocity_estimate_kind { second_order, report_003_one_sided };

struct prescribed_row {
  double t = 0;                        ///< [s]
  double x = 0, y = 0, z = 0;          ///< CG in Flight axes from carriage [m]
  double psi = 0, theta = 0, phi = 0;  ///< [rad]
  bool operator==(const prescribed_row&) const = default;
};

/// "table" (inline rows) or "csv" (a file with the columns t, x, y, z, psi, theta, phi).
struct prescribed_table_codec {
  static void read(object_reader& r, std::string_view key, std::vector<prescribed_row>& table);
  template <class Json>
  static void write(Json& j, std::string_view key, const std::vector<prescribed_row>& table) {
    auto radians = [](double v) { return Json{{"value", v}, {"unit", "rad"}}; };
    Json rows = Json::array();
    for (const prescribed_row& r : table)
      rows.push_back(Json::array({r.t, r.x, r.y, r.z, radians(r.psi), radians(r.theta), radians(r.phi)}));
    j[std::string(key)] = rows;
  }
};

struct prescribed_motion_spec {
  std::vector<prescribed_row> table;
  velocity_estimate_kind estimate = velocity_estimate_kind::second_order;
  bool operator==(const prescribed_motion_spec&) const = default;

  template <class Archive>
  void serialize(Archive& a) {
    a.custom("table", table, prescribed_table_codec{});
    a.choice("velocity_estimate", estimate,
             {{"second_order", velocity_estimate_kind::second_order},
              {"report_003_one_sided", velocity_estimate_kind::report_003_one_sided}});
  }
};

/// The case-file descriptor (ejector_list.hpp); `build` is defined in impl/build.ipp.
struct prescribed_motion_model {
  using settings_type = prescribed_motion_spec;
  static any_ejector<double> build(const prescribed_motion_spec& s);
};

}  // namespace storesep::io::case_file
