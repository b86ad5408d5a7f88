#pragma once
/// @file
/// Ejector model "imposed_stroke" of a case file (`ejectors/imposed_stroke.hpp`): the store
/// pushed down along Pylon z at a given velocity until the stroke length (report 001: 5 m/s).
/// Keys: "stroke", "velocity".

#include "storesep/core/schema.hpp"

namespace storesep::io {
template <class Scalar>
class any_ejector;
}  // namespace storesep::io

namespace storesep::io::case_file {

struct imposed_stroke_spec {
  double stroke = 0;           ///< [m]
  double stroke_velocity = 0;  ///< [m/s] (the key "velocity")
  bool operator==(const imposed_stroke_spec&) const = default;

  template <class Archive>
  void serialize(Archive& a) {
    using schema::dimension;
    a.required("stroke", stroke, dimension::length, schema::positive, "a stroke length > 0");
    a.required("velocity", stroke_velocity, dimension::velocity, schema::positive,
               "an imposed velocity > 0 (downward, along pylon z)");
  }
};

/// The case-file descriptor (ejector_list.hpp); `build` is defined in impl/build.ipp.
struct imposed_stroke_model {
  using settings_type = imposed_stroke_spec;
  static any_ejector<double> build(const imposed_stroke_spec& s);
};

}  // namespace storesep::io::case_file
