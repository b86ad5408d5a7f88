#pragma once
/// @file
/// Ejector model "initial_separation" of a case file (`ejectors/initial_separation.hpp`): the
/// store starts displaced and moving (report 002's "one store radius beneath, 10 fps", report
/// 004's 8 ft/s). Keys: "offset", "velocity" (Pylon axes), "angular_velocity" (body axes).

#include <array>

#include "storesep/core/schema.hpp"

namespace storesep::io {
template <class Scalar>
class any_ejector;
}  // namespace storesep::io

namespace storesep::io::case_file {

struct initial_separation_spec {
  std::array<double, 3> offset{0, 0, 0};            ///< Pylon axes [m]
  std::array<double, 3> velocity{0, 0, 0};          ///< Pylon axes [m/s]
  std::array<double, 3> angular_velocity{0, 0, 0};  ///< body rates added at release [rad/s]
  bool operator==(const initial_separation_spec&) const = default;

  template <class Archive>
  void serialize(Archive& a) {
    using schema::dimension;
    a.triple("offset", offset, dimension::length);
    a.triple("velocity", velocity, dimension::velocity);
    a.triple("angular_velocity", angular_velocity, dimension::angular_velocity);
  }
};

/// The case-file descriptor (ejector_list.hpp); `build` is defined in impl/build.ipp.
struct initial_separation_model {
  using settings_type = initial_separation_spec;
  static any_ejector<double> build(const initial_separation_spec& s);
};

}  // namespace storesep::io::case_file
