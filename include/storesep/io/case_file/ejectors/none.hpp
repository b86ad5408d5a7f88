#pragma once
/// @file
/// Ejector model "none" of a case file: no ejector force (`ejectors/no_ejector.hpp`); the store
/// falls from carriage under gravity and aero loads only. No keys besides "model".

#include "storesep/core/schema.hpp"

namespace storesep::io {
template <class Scalar>
class any_ejector;
}  // namespace storesep::io

namespace storesep::io::case_file {

struct no_ejector_spec {
  bool operator==(const no_ejector_spec&) const = default;
  template <class Archive>
  void serialize(Archive&) {}
};

/// The case-file descriptor (ejector_list.hpp); `build` is defined in impl/build.ipp.
struct no_ejector_model {
  using settings_type = no_ejector_spec;
  static any_ejector<double> build(const no_ejector_spec& s);
};

}  // namespace storesep::io::case_file
