#pragma once
/// @file
/// Aero model "synthesis" of a case file: report 000's synthesis of computation and test data
/// (aero/data_synthesis.hpp: the accuracy–interference increment parallelogram, Fig. 4, and the
/// carriage blend), its four sources each an aero spec of its own:
///
///   "aero": {"model": "synthesis", "blend_radius": 0.5,
///            "tunnel":   {"model": "constant" | "stability_derivatives" | "grid_table" | "slender_body", ...},
///            "carriage": {"model": "constant" | "stability_derivatives" | "grid_table", ...},
///            "computed": {"model": "slender_body" | "panel" | "grid_table", ...},
///            "computed_freestream": {"model": "constant" | "stability_derivatives" | "grid_table" | "slender_body", ...},
///            "damping": {"Clp", "Cmq", "Cnr"}}
///
///   C = C_carriage + w (C_synth − C_carriage),  C_synth = C_tunnel + (C_computed − C_computed_freestream)
///
/// (report 000 "Synthesis of computation and test data"; w = S(r²/D²), data_synthesis.hpp). The
/// keys sit beside "model" as every model's do. Decisions:
/// - What each source may be. `tunnel` is freestream test data: tables or derivatives in α, β
///   (or a constant, valid only where the store stays near its tabulated attitude), or the
///   slender body in the uniform flowfield where no tunnel data exist (the synthesis is then the
///   computation with tunnel carriage data: say so in the case). `carriage` is test data at
///   carriage. `computed` is the computation in the aircraft's field: the slender body in any
///   flowfield (the vortex lattice, the panel solution, report 000's full-potential field, or a
///   grid of them), the 3-D panel model, or a grid table of computed loads. `computed_freestream`
///   is the same computation for the isolated store; absent, it is derived from `computed` for
///   the slender body (the same spec with the uniform flowfield) and refused for the others (the
///   panel model needs the aircraft; a grid table's freestream is not known): give it then.
///   A slender body in the `tunnel` or `computed_freestream` slot must have the uniform flowfield.
/// - Each source is built as the case's aero model would be (the same descriptor, the same
///   checks of the rest of the case), its messages' key paths under its slot
///   ("aero.computed.flowfield.spacing"). A source takes no "damping" (nor a captive-trajectory
///   grid): rate damping goes once, around the synthesis (`"damping"` here, as data_synthesis.hpp
///   says). The slender body's own rotation terms cancel in C_computed − C_computed_freestream
///   at equal rates (exactly where they are linear; to first order with the viscous crossflow),
///   so the synthesis's damping is the tunnel source's: with tunnel tables (no rate terms) give
///   `"damping"` here, or the synthesised store has none. Inside D the sources' rate terms are
///   blended like the rest: at carriage the store has the carriage source's (none for a constant).
/// - `"reference": {"area", "length"}` of a source: the reference its coefficients are given on
///   (absent: the store's, `store.reference`); data_synthesis rescales every source to the
///   tunnel's, and the synthesis reports on the tunnel's.
/// - `blend_radius` D: finite, > 0 and ≤ 100 m (a store-separation distance; beyond that the
///   synthesis would never be reached: a slip of units, not a choice).
/// - A synthesis inside a synthesis is refused (the message names the key); so are the sources
///   that are not functions of the pose ("none", "coefficient_history").
/// What is measured: tests/case_file/synthesis_case_test.cpp ("[synthesis]", about 1 s in
/// Release): the composition against the four sources built alone (the slender body in the
/// coupled full-potential field; C_carriage exactly at carriage, the parallelogram for r ≥ D and
/// the half blend at r = D/√2 to 1e-12), a rescaled source, a source's validity warning carried
/// through, the refusals, a trajectory run and the round trip;
/// examples/cases/generic_store_release_fp_synthesis.json's figures are in examples/cases/README.md.
/// Not built: a derived freestream for the panel model or a grid table (give it); a source's
/// message keeps its key, value and expectation under the slot's key but loses its hint.
/// Built by impl/build_synthesis.ipp; read by impl/parse_synthesis.ipp.

#include <cmath>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "storesep/core/error.hpp"

#include "storesep/io/case_file/aero/constant.hpp"
#include "storesep/io/case_file/aero/grid_table.hpp"
#include "storesep/io/case_file/aero/panel.hpp"
#include "storesep/io/case_file/aero/shared.hpp"
#include "storesep/io/case_file/aero/slender_body.hpp"
#include "storesep/io/case_file/aero/stability_derivatives.hpp"
#include "storesep/io/case_file/policy_list.hpp"

namespace storesep::io::case_file {

// clang-format off
/// The models a synthesis source may name (each slot allows some of them, `synthesis_slot_allows`).
using synthesis_source_list = policy_list<
    named_policy<constant_model,              "constant",              "fixed coefficients">,
    named_policy<stability_derivatives_model, "stability_derivatives", "static stability derivatives in alpha and beta">,
    named_policy<grid_table_model,            "grid_table",            "coefficients on a grid of position, attitude, Mach">,
    named_policy<slender_body_model,          "slender_body",          "report 002's slender-body loads in a flowfield">,
    named_policy<panel_model,                 "panel",                 "3-D panel method, store and aircraft together">>;
// clang-format on

/// A source's model spec: the settings of one entry of `synthesis_source_list`.
using synthesis_source_spec = settings_variant<synthesis_source_list>;

/// The four sources of the synthesis (report 000 Fig. 4: A12, the carriage data, A21, A11).
enum class synthesis_slot { tunnel, carriage, computed, computed_freestream };

/// The slot's key ("tunnel", "carriage", "computed", "computed_freestream").
constexpr std::string_view synthesis_slot_name(synthesis_slot s) {
  switch (s) {
    case synthesis_slot::tunnel: return "tunnel";
    case synthesis_slot::carriage: return "carriage";
    case synthesis_slot::computed: return "computed";
    case synthesis_slot::computed_freestream: return "computed_freestream";
  }
  return "tunnel";
}

/// Whether `slot` takes the model `name` (see the file comment).
constexpr bool synthesis_slot_allows(synthesis_slot slot, std::string_view name) {
  switch (slot) {
    case synthesis_slot::tunnel:
    case synthesis_slot::computed_freestream:
      return name == "constant" || name == "stability_derivatives" || name == "grid_table" || name == "slender_body";
    case synthesis_slot::carriage:
      return name == "constant" || name == "stability_derivatives" || name == "grid_table";
    case synthesis_slot::computed:
      return name == "slender_body" || name == "panel" || name == "grid_table";
  }
  return false;
}

/// `"reference"` of a source: the area and length its coefficients are referred to.
struct synthesis_reference_spec {
  double area = 0, length = 0;  ///< [m²], [m]
  bool operator==(const synthesis_reference_spec&) const = default;
  template <class Archive>
  void serialize(Archive& a) {
    a.required("area", area, schema::dimension::area, schema::positive, "a reference area > 0");
    a.required("length", length, schema::dimension::length, schema::positive, "a reference length > 0");
  }
};

/// One source: its model's spec and, optionally, its own reference geometry.
struct synthesis_source {
  synthesis_source_spec model{};
  std::optional<synthesis_reference_spec> reference{};
  bool operator==(const synthesis_source&) const = default;
};

/// The case-file name of the model a source holds.
inline std::string_view synthesis_source_name(const synthesis_source& s) {
  return synthesis_source_list::names[s.model.index()];
}

/// Reads a source object at `key` for `slot` (the model first: a model the slot does not take,
/// a nested synthesis, or an unknown name is refused naming `<path>.<key>.model`); absent: the
/// missing-key message (impl/parse_synthesis.ipp).
STORESEP_DECL void read_synthesis_source(object_reader& r, std::string_view key, synthesis_slot slot,
                                         synthesis_source& v);

namespace detail {
class schema_writer;  // detail/schema_archives.hpp
}

/// A required source of `Slot`.
template <synthesis_slot Slot>
struct synthesis_source_codec {
  static void read(object_reader& r, std::string_view key, synthesis_source& v) {
    read_synthesis_source(r, key, Slot, v);
  }
  template <class Json, class Writer = detail::schema_writer>
  static Json written(const synthesis_source& v) {
    Json j = std::visit([](const auto& m) { return Writer::written(m); }, v.model);
    j["model"] = std::string(synthesis_source_name(v));
    if (v.reference) j["reference"] = Writer::written(*v.reference);
    return j;
  }
  template <class Json, class Writer = detail::schema_writer>
  static void write(Json& j, std::string_view key, const synthesis_source& v) {
    j[std::string(key)] = written<Json, Writer>(v);
  }
};

/// `"computed_freestream"`: optional (absent: derived from `computed`, see the file comment).
struct synthesis_freestream_codec {
  /// Absent: nullopt; present: `read_synthesis_source` (impl/parse_synthesis.ipp).
  STORESEP_DECL static void read(object_reader& r, std::string_view key, std::optional<synthesis_source>& v);
  template <class Json, class Writer = detail::schema_writer>
  static void write(Json& j, std::string_view key, const std::optional<synthesis_source>& v) {
    if (v) synthesis_source_codec<synthesis_slot::computed_freestream>::write<Json, Writer>(j, key, *v);
  }
};

/// Aero model "synthesis".
struct synthesis_spec {
  static constexpr double max_blend_radius = 100.0;  ///< [m]
  double blend_radius = 0;  ///< D [m]
  synthesis_source tunnel{}, carriage{}, computed{};
  std::optional<synthesis_source> computed_freestream{};
  std::optional<damping_spec> damping;  ///< once, around the synthesis
  bool operator==(const synthesis_spec&) const = default;

  template <class Archive>
  void serialize(Archive& a) {
    a.required("blend_radius", blend_radius, schema::dimension::length,
               [](double v) { return std::isfinite(v) && v > 0.0 && v <= max_blend_radius; },
               "a blend radius D > 0 and <= 100 m (carriage data at carriage, the synthesis for a CG "
               "displacement >= D)");
    a.custom("tunnel", tunnel, synthesis_source_codec<synthesis_slot::tunnel>{});
    a.custom("carriage", carriage, synthesis_source_codec<synthesis_slot::carriage>{});
    a.custom("computed", computed, synthesis_source_codec<synthesis_slot::computed>{});
    a.custom("computed_freestream", computed_freestream, synthesis_freestream_codec{});
    list_damping(a, damping);
  }
};

/// The case with `source` as its aero model (and its own reference geometry, if given): how a
/// source is checked and built, by its model's own descriptor (impl/parse_synthesis.ipp).
STORESEP_DECL case_spec synthesis_source_case(const case_spec& c, const synthesis_source& source);

/// `computed_freestream` as given, or derived from `computed` (the slender body in the uniform
/// flowfield).
/// @throws invalid_input ("aero.computed_freestream") for a computed model with no derived freestream.
STORESEP_DECL synthesis_source synthesis_freestream(const synthesis_spec& s);

/// Runs `f`, moving the key paths of its invalid_input under the source's slot: "aero.x" (the
/// source's model keys) becomes "aero.<slot>.x"; other keys (store, aircraft, flight) stay.
template <class F>
auto under_synthesis_slot(synthesis_slot slot, F&& f) {
  try {
    return f();
  } catch (const invalid_input& e) {
    const std::string& k = e.field();
    const std::string slot_key = "aero." + std::string(synthesis_slot_name(slot));
    if (k == "aero") throw invalid_input(slot_key, e.value(), e.expected());
    if (k.rfind("aero.", 0) == 0) throw invalid_input(slot_key + k.substr(4), e.value(), e.expected());
    throw;
  }
}

struct synthesis_model {
  using settings_type = synthesis_spec;
  STORESEP_DECL static aero_build build(const settings_type& s, const case_spec& c, const flight_condition<double>& fc);
  /// Each source against the rest of the case (its own model's check, under its key path); no
  /// damping in a source; the freestream derivable or given.
  STORESEP_DECL static void check(const settings_type& s, const case_spec& c);
  /// " (tunnel ..., carriage ..., computed ..., computed_freestream ..., D ... m)" on the summary line.
  STORESEP_DECL static void describe(std::ostream& out, const settings_type& s);
};

}  // namespace storesep::io::case_file
