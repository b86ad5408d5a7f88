#pragma once
/// @file
/// What several aero models of a case file share (issue 9 item 1): the coefficient row, the
/// optional rate-damping derivatives, the out-of-range policy of tables, and the declarations
/// each model's descriptor uses (`build`, `check`, `describe`). Each model lists the shared
/// pieces it has in its own `serialize`.

#include <array>
#include <iosfwd>
#include <optional>
#include <string_view>

#include "storesep/core/config.hpp"
#include "storesep/core/schema.hpp"
#include "storesep/environment/flight_condition.hpp"

namespace storesep::io::case_file {

struct case_spec;        // case_spec.hpp
struct aero_build;       // build.hpp: the model and what building it found
class object_reader;     // detail/json.hpp: the codecs read with it

/// CA, CY, CN, Cl, Cm, Cn (report 003 conventions, loads/aero_coefficients.hpp).
using coefficient_row = std::array<double, 6>;
inline constexpr std::array<const char*, 6> coefficient_names{"CA", "CY", "CN", "Cl", "Cm", "Cn"};

/// Rate-damping derivatives added to a model (aero/rate_damping.hpp) [1/rad].
struct damping_spec {
  double Clp = 0, Cmq = 0, Cnr = 0;  ///< [1/rad]
  bool operator==(const damping_spec&) const = default;

  template <class Archive>
  void serialize(Archive& a) {
    using schema::dimension;
    a.optional("Clp", Clp, dimension::per_angle, schema::finite, "a finite damping derivative");
    a.optional("Cmq", Cmq, dimension::per_angle, schema::finite, "a finite damping derivative");
    a.optional("Cnr", Cnr, dimension::per_angle, schema::finite, "a finite damping derivative");
  }
};

/// `"damping"` of a model that takes it (absent: no damping).
template <class Archive>
void list_damping(Archive& a, std::optional<damping_spec>& d) {
  a.maybe_object("damping", d, "an object with Clp, Cmq, Cnr [1/rad]");
}

/// What a table does outside its data.
enum class range_policy { clamp, error };

/// `"out_of_range"` of the table models.
template <class Archive>
void list_out_of_range(Archive& a, range_policy& p) {
  a.choice("out_of_range", p, {{"clamp", range_policy::clamp}, {"error", range_policy::error}});
}

}  // namespace storesep::io::case_file
