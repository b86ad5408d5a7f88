#pragma once
/// @file
/// Ejector model "pistons" of a case file (`ejectors/piston_ejector.hpp`): one or more pistons,
/// each a point on the store, a line of action, a constant force or a force curve (inline
/// points or a CSV file) and a stroke (report 003 Table 1 / D.5).
///
/// The fields a piston reads its own way (the name's default and non-empty check, "direction"
/// or "cant_angle", "force" or "force_curve") are codecs (`a.custom`, core/schema.hpp): their
/// `read` is defined in impl/parse.ipp (it needs the JSON reader), their `write` here (inline
/// data; the JSON type is a template parameter, so this header includes no JSON library).

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "storesep/core/schema.hpp"

namespace storesep::io {
template <class Scalar>
class any_ejector;
}  // namespace storesep::io

namespace storesep::io::case_file {

class object_reader;

enum class curve_argument_kind { stroke, time };
enum class stroke_measure_kind { pylon_z, piston_axis };

struct piston_spec;

/// "name": a non-empty string (used in event names); default "piston <n>".
struct piston_name_codec {
  static void read(object_reader& r, std::string_view key, std::string& name);
  template <class Json>
  static void write(Json& j, std::string_view key, const std::string& name) {
    j[std::string(key)] = name;
  }
};

/// "direction" (a non-zero body-axes vector with a positive z component) or "cant_angle" (from
/// body z towards +y, |cant| < 90 deg, default 0); written as "direction".
struct line_of_action_codec {
  static void read(object_reader& r, std::string_view key, std::array<double, 3>& direction_B);
  template <class Json>
  static void write(Json& j, std::string_view key, const std::array<double, 3>& d) {
    j[std::string(key)] = Json::array({d[0], d[1], d[2]});
  }
};

/// "force" (constant, > 0) or "force_curve" ({"argument": "stroke" | "time", "points": [[argument,
/// force], ...] | "csv": "file.csv"}); written inline.
struct piston_force_codec {
  static void read(object_reader& r, std::string_view key, piston_spec& p);
  template <class Json>
  static void write(Json& j, std::string_view key, const piston_spec& p);
};

struct piston_spec {
  std::string name;
  double station = 0;            ///< point of application aft of the nose [m]
  double height_above_axis = 0;  ///< above the store axis [m] (body z = −height)
  double lateral = 0;            ///< to starboard of the axis [m] (body y)
  std::array<double, 3> direction_B{0, 0, 1};  ///< line of action in body axes (any length, not zero)
  bool constant_force = true;
  double force = 0;  ///< [N] when `constant_force`
  curve_argument_kind curve_argument = curve_argument_kind::stroke;
  std::vector<std::array<double, 2>> curve;  ///< (stroke [m] or time [s], force [N])
  double stroke = 0;                         ///< [m]
  stroke_measure_kind measure = stroke_measure_kind::pylon_z;
  bool operator==(const piston_spec&) const = default;

  template <class Archive>
  void serialize(Archive& a, std::size_t index) {
    using schema::dimension;
    if constexpr (Archive::reading) name = "piston " + std::to_string(index + 1);
    a.custom("name", name, piston_name_codec{});
    a.required("station", station, dimension::length, schema::finite, "the station aft of the nose (a finite length)");
    a.required("height_above_axis", height_above_axis, dimension::length, schema::finite,
               "the height of the point above the store axis (a finite length)");
    a.optional("lateral", lateral, dimension::length, schema::finite, "a finite offset to starboard");
    a.custom("direction", direction_B, line_of_action_codec{});
    a.custom("force", *this, piston_force_codec{});
    a.required("stroke", stroke, dimension::length, schema::positive, "a stroke length > 0");
    a.choice("stroke_measure", measure,
             {{"pylon_z", stroke_measure_kind::pylon_z}, {"piston_axis", stroke_measure_kind::piston_axis}});
  }
};

template <class Json>
void piston_force_codec::write(Json& j, std::string_view key, const piston_spec& p) {
  if (p.constant_force) {
    j[std::string(key)] = p.force;
    return;
  }
  Json points = Json::array();
  for (const auto& pt : p.curve) points.push_back(Json::array({pt[0], pt[1]}));
  j["force_curve"] = Json{{"argument", p.curve_argument == curve_argument_kind::stroke ? "stroke" : "time"},
                          {"points", points}};
}

struct pistons_spec {
  std::vector<piston_spec> pistons;
  bool operator==(const pistons_spec&) const = default;

  template <class Archive>
  void serialize(Archive& a) {
    a.list("pistons", pistons, "pistons");
  }
};

/// The case-file descriptor (ejector_list.hpp); `build` is defined in impl/build.ipp.
struct pistons_model {
  using settings_type = pistons_spec;
  static any_ejector<double> build(const pistons_spec& s);
};

}  // namespace storesep::io::case_file
