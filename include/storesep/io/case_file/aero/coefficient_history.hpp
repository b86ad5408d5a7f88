#pragma once
/// @file
/// Aero model "coefficient_history" of a case file: coefficients against time
/// (aero/coefficient_history.hpp), from `"csv": "file.csv"` (columns t, CA, ..., Cn) or inline
/// arrays `"t"`, `"CA"`, ... of equal length; `"out_of_range"`, optional damping.

#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "storesep/io/case_file/aero/shared.hpp"

namespace storesep::io::case_file {

struct coefficient_history_table {
  std::vector<double> times;          ///< [s], increasing
  std::vector<coefficient_row> rows;  ///< one per time
  bool operator==(const coefficient_history_table&) const = default;
};

/// The table's file format: read from CSV or inline arrays (impl/parse.ipp), written inline
/// as "t", "CA", ... (`Json` is the model's JSON object: this header includes no JSON library).
struct coefficient_history_codec {
  STORESEP_DECL static void read(object_reader& r, std::string_view key, coefficient_history_table& v);
  template <class Json>
  static void write(Json& j, std::string_view, const coefficient_history_table& v) {
    j["t"] = v.times;
    for (std::size_t i = 0; i < coefficient_names.size(); ++i) {
      Json column = Json::array();
      for (const coefficient_row& r : v.rows) column.push_back(r[i]);
      j[coefficient_names[i]] = column;
    }
  }
};

struct coefficient_history_spec {
  coefficient_history_table table{};
  range_policy out_of_range = range_policy::error;
  std::optional<damping_spec> damping;
  bool operator==(const coefficient_history_spec&) const = default;
  template <class Archive>
  void serialize(Archive& a) {
    a.custom("csv", table, coefficient_history_codec{});
    list_out_of_range(a, out_of_range);
    list_damping(a, damping);
  }
};

struct coefficient_history_model {
  using settings_type = coefficient_history_spec;
  STORESEP_DECL static aero_build build(const settings_type& s, const case_spec& c, const flight_condition<double>& fc);
};

}  // namespace storesep::io::case_file
