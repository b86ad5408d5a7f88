#pragma once
// The definitions of the building side of aero model "synthesis" (io/case_file/aero/synthesis.hpp;
// core/config.hpp): included by build.hpp in the header-only form, compiled once in
// src/case_file_synthesis.cpp otherwise. Each source is built by its own model's descriptor
// (`build_aero` on the case with the source as its aero model), the four erased models then
// composed by aero/data_synthesis.hpp: one instantiation, data_synthesis<double, any_aero_model × 4>.

#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "storesep/aero/data_synthesis.hpp"
#include "storesep/aero/rate_damping.hpp"
#include "storesep/io/case_file/aero/synthesis.hpp"
#include "storesep/io/case_file/build.hpp"

namespace storesep::io::case_file {

STORESEP_DECL aero_build synthesis_model::build(const settings_type& s, const case_spec& c,
                                                const flight_condition<double>& fc) {
  const synthesis_source free = synthesis_freestream(s);
  const auto make = [&](synthesis_slot slot, const synthesis_source& src) {
    return under_synthesis_slot(slot, [&] { return build_aero(synthesis_source_case(c, src), fc); });
  };
  aero_build tunnel = make(synthesis_slot::tunnel, s.tunnel);
  aero_build carriage = make(synthesis_slot::carriage, s.carriage);
  aero_build computed = make(synthesis_slot::computed, s.computed);
  aero_build computed_free = make(synthesis_slot::computed_freestream, free);

  using erased = any_aero_model<double>;
  // report 000 "Synthesis": C = C_carriage + w (C_tunnel + C_computed − C_computed,free − C_carriage)
  aero::data_synthesis<double, erased, erased, erased, erased> synthesis(
      std::move(tunnel.aero), std::move(computed.aero), std::move(computed_free.aero), std::move(carriage.aero),
      s.blend_radius, "aero");

  aero_build b;
  if (s.damping)
    b.aero = aero::with_rate_damping<double, decltype(synthesis)>(std::move(synthesis),
                                                                  {s.damping->Clp, s.damping->Cmq, s.damping->Cnr});
  else
    b.aero = std::move(synthesis);
  std::ostringstream d;
  d.precision(6);
  d << "data synthesis (report 000, aero/data_synthesis.hpp): C = C_carriage + w (C_tunnel + C_computed - "
       "C_computed_freestream - C_carriage), w = 0 at carriage, 1 beyond the blend radius "
    << s.blend_radius << " m";
  const auto part = [&](synthesis_slot slot, const synthesis_source& src, const aero_build& built, bool derived) {
    d << "; " << synthesis_slot_name(slot) << ": " << synthesis_source_name(src)
      << (derived ? " (derived: the computed model in the uniform flowfield)" : "");
    if (src.reference) d << " on S " << src.reference->area << " m^2, L " << src.reference->length << " m";
    if (!built.description.empty()) d << ", " << built.description;
  };
  part(synthesis_slot::tunnel, s.tunnel, tunnel, false);
  part(synthesis_slot::carriage, s.carriage, carriage, false);
  part(synthesis_slot::computed, s.computed, computed, false);
  part(synthesis_slot::computed_freestream, free, computed_free, !s.computed_freestream);
  b.description = d.str();
  for (aero_build* p : {&computed, &tunnel, &carriage, &computed_free}) {
    for (std::string& w : p->warnings) b.warnings.push_back(std::move(w));
    if (!b.critical_mach) b.critical_mach = p->critical_mach;
  }
  return b;
}

}  // namespace storesep::io::case_file
