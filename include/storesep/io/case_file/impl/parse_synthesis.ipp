#pragma once
// The definitions of the reading side of aero model "synthesis" (io/case_file/aero/synthesis.hpp;
// core/config.hpp): included by parse.hpp in the header-only form, compiled once in
// src/case_file_parse.cpp otherwise. Reading a source, checking the four against the case, and
// the summary line.

#include <ostream>
#include <string>
#include <utility>
#include <variant>

#include "storesep/io/case_file/aero/synthesis.hpp"
#include "storesep/io/case_file/case_spec.hpp"
#include "storesep/io/case_file/detail/json.hpp"
#include "storesep/io/case_file/detail/schema_archives.hpp"

namespace storesep::io::case_file {

namespace detail {
/// Default-constructed settings of source entry `index`.
template <std::size_t... I>
synthesis_source_spec synthesis_source_at(std::size_t index, std::index_sequence<I...>) {
  synthesis_source_spec s;
  ((index == I ? (void)s.template emplace<I>() : (void)0), ...);
  return s;
}

STORESEP_DECL const char* synthesis_slot_meaning(synthesis_slot s) {
  switch (s) {
    case synthesis_slot::tunnel: return "the isolated store's test data (report 000 Fig. 4 A12)";
    case synthesis_slot::carriage: return "the test data at carriage";
    case synthesis_slot::computed: return "the computation in the aircraft's field (A21)";
    case synthesis_slot::computed_freestream: return "the same computation for the isolated store (A11)";
  }
  return "";
}

STORESEP_DECL const char* synthesis_flowfield_name(flowfield_kind k) {
  switch (k) {
    case flowfield_kind::uniform: return "uniform";
    case flowfield_kind::vortex_lattice: return "vortex_lattice";
    case flowfield_kind::grid: return "grid";
    case flowfield_kind::panel: return "panel";
    case flowfield_kind::full_potential: return "full_potential";
  }
  return "grid";
}
}  // namespace detail

STORESEP_DECL void read_synthesis_source(object_reader& r, std::string_view key, synthesis_slot slot,
                                         synthesis_source& v) {
  std::string names;
  for (std::string_view n : synthesis_source_list::names)
    if (synthesis_slot_allows(slot, n)) detail::append_quoted(names, n);
  object_reader s = r.child(key, "an object {\"model\": " + names + ", ...}: " + detail::synthesis_slot_meaning(slot));
  const nlohmann::json& m = s.required("model", "one of " + names);
  const std::string name = m.is_string() ? m.get<std::string>() : std::string();
  if (name == "synthesis")
    throw invalid_input(s.key_path("model"), detail::type_name(m),
                        "one of " + names + ": a source model (a synthesis inside a synthesis is refused)");
  const std::size_t index = synthesis_source_list::index_of(name);
  if (!m.is_string() || index == synthesis_source_list::size || !synthesis_slot_allows(slot, name)) {
    const bool known = m.is_string() && aero_list::index_of(name) != aero_list::size;
    throw invalid_input(s.key_path("model"), detail::type_name(m),
                        "one of " + names + (known ? " (\"" + name + "\" is not a source for " +
                                                         std::string(synthesis_slot_name(slot)) + ": " +
                                                         detail::synthesis_slot_meaning(slot) + ")" +
                                                         (name == "full_potential"
                                                              ? "; aero model \"full_potential\" is not built as a "
                                                                "synthesis source: for report 000's field as the "
                                                                "computation give {\"model\": \"slender_body\", "
                                                                "\"flowfield\": {\"model\": \"full_potential\"}}"
                                                              : std::string())
                                                   : std::string()));
  }
  v.model = detail::synthesis_source_at(index, std::make_index_sequence<synthesis_source_list::size>{});
  if (s.has("reference")) {
    object_reader ref = s.child("reference", "an object {\"area\", \"length\"}: the source's reference geometry");
    v.reference.emplace();
    detail::read_settings(ref, *v.reference);
  } else {
    s.optional("reference");
    v.reference.reset();
  }
  std::visit([&](auto& settings) { detail::read_settings(s, settings, "for this aero model"); }, v.model);
}

STORESEP_DECL void synthesis_freestream_codec::read(object_reader& r, std::string_view key,
                                                    std::optional<synthesis_source>& v) {
  if (!r.has(key)) {
    r.optional(key);
    v.reset();
    return;
  }
  v.emplace();
  read_synthesis_source(r, key, synthesis_slot::computed_freestream, *v);
}

STORESEP_DECL case_spec synthesis_source_case(const case_spec& c, const synthesis_source& source) {
  case_spec out = c;
  std::visit([&](const auto& m) { out.aero = m; }, source.model);
  out.aero_step.reset();  // the held step goes around the synthesis
  if (source.reference) {
    out.store.reference_area = source.reference->area;
    out.store.reference_length = source.reference->length;
  }
  return out;
}

STORESEP_DECL synthesis_source synthesis_freestream(const synthesis_spec& s) {
  if (s.computed_freestream) return *s.computed_freestream;
  if (std::holds_alternative<slender_body_spec>(s.computed.model)) {
    synthesis_source f = s.computed;  // the same store, options and CA, without the aircraft
    std::get<slender_body_spec>(f.model).flowfield = flowfield_spec{};
    std::get<slender_body_spec>(f.model).flowfield.model = flowfield_kind::uniform;
    return f;
  }
  throw invalid_input("aero.computed_freestream", "nothing (missing)",
                      "the computed model's loads on the isolated store (report 000 Fig. 4 A11): derived only "
                      "for computed model \"slender_body\" (its uniform flowfield), so required with \"" +
                          std::string(synthesis_source_name(s.computed)) + "\"",
                      "e.g. {\"model\": \"slender_body\", \"CA\": ..., \"flowfield\": {\"model\": \"uniform\"}}, "
                      "or tables of the computation in the freestream");
}

STORESEP_DECL void synthesis_model::check(const settings_type& s, const case_spec& c) {
  const auto check_source = [&](synthesis_slot slot, const synthesis_source& src) {
    under_synthesis_slot(slot, [&] {
      const case_spec sc = synthesis_source_case(c, src);
      if (aero_damping(sc.aero))
        throw invalid_input("aero.damping", "rate damping derivatives in a synthesis source",
                            "no \"damping\" in a source: rate damping goes once, around the synthesis "
                            "(the synthesis's own aero.damping)");
      if (const auto* g = std::get_if<grid_table_spec>(&src.model); g && g->captive_trajectory)
        throw invalid_input("aero.captive_trajectory", "true",
                            "false in a synthesis source (the captive-trajectory mode is a whole aero model "
                            "with its own damping)");
      if (const auto* sb = std::get_if<slender_body_spec>(&src.model);
          sb && (slot == synthesis_slot::tunnel || slot == synthesis_slot::computed_freestream) &&
          sb->flowfield.model != flowfield_kind::uniform)
        throw invalid_input("aero.flowfield.model", std::string("\"") + detail::synthesis_flowfield_name(sb->flowfield.model) + "\"",
                            std::string("\"uniform\": ") + detail::synthesis_slot_meaning(slot) +
                                " is the isolated store's, without the aircraft");
      synthesis_source_list::for_each([&](auto entry) {
        using M = typename decltype(entry)::type;
        if constexpr (requires { M::check(std::declval<const typename M::settings_type&>(), sc); })
          if (const auto* m = std::get_if<typename M::settings_type>(&sc.aero)) M::check(*m, sc);
      });
      return 0;
    });
  };
  check_source(synthesis_slot::tunnel, s.tunnel);
  check_source(synthesis_slot::carriage, s.carriage);
  check_source(synthesis_slot::computed, s.computed);
  check_source(synthesis_slot::computed_freestream, synthesis_freestream(s));
}

STORESEP_DECL void synthesis_model::describe(std::ostream& out, const settings_type& s) {
  const auto source = [&](synthesis_slot slot, const synthesis_source& src) {
    out << synthesis_slot_name(slot) << ' ' << synthesis_source_name(src);
    if (const auto* sb = std::get_if<slender_body_spec>(&src.model))
      out << " (flowfield " << detail::synthesis_flowfield_name(sb->flowfield.model) << ", CA "
          << sb->axial_force_coefficient << ")";
  };
  out << " (report 000: ";
  source(synthesis_slot::tunnel, s.tunnel);
  out << ", ";
  source(synthesis_slot::carriage, s.carriage);
  out << ", ";
  source(synthesis_slot::computed, s.computed);
  out << ", ";
  if (s.computed_freestream)
    source(synthesis_slot::computed_freestream, *s.computed_freestream);
  else
    out << "computed_freestream derived (the computed model in the uniform flowfield)";
  out << ", blend radius " << s.blend_radius << " m)";
}

}  // namespace storesep::io::case_file
