#pragma once
/// @file
/// Writing a `case_spec` back as a case file: `"units": "SI"`, plain numbers in SI, angles and
/// angular rates as {"value": v, "unit": "rad"} / "rad/s" (plain angles mean degrees), data
/// that came from CSV files written inline, and limits that are "unlimited" left out. Doubles
/// are written with round-trip precision, so parse(write(spec)) == spec exactly (the round-trip
/// test). The runner writes the resolved case next to its outputs with this. The JSON document
/// itself (`to_json`, `controller_json`) is in detail/json.hpp.

#include <filesystem>
#include <iosfwd>
#include <string>

#include "storesep/core/config.hpp"
#include "storesep/core/error.hpp"
#include "storesep/io/case_file/case_spec.hpp"
#include "storesep/io/case_file/policy_catalogue.hpp"

namespace storesep::io::case_file {

STORESEP_DECL const char* flowfield_model_name(flowfield_kind k);

/// The summary line's aero part: "grid_table + rate damping (captive-trajectory mode)", from
/// the model's name and its descriptor's `describe` (aero_list.hpp).
STORESEP_DECL void describe_aero(std::ostream& out, const aero_spec& s);

/// One line for summaries: "fixed (dt 0.0001 s)", from the controller's settings listing.
STORESEP_DECL std::string controller_summary(const controller_spec& s);
/// The integrator's name, with its settings when it is self-controlled.
STORESEP_DECL std::string integrator_summary(const integrator_spec& s);

/// Writes the case as a JSON file (2-space indent).
/// @throws std::runtime_error when the file cannot be written.
STORESEP_DECL void write_case_file(const case_spec& c, const std::filesystem::path& file);

}  // namespace storesep::io::case_file

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/io/case_file/impl/write.ipp"
#endif
