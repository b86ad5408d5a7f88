#pragma once
// The definitions of output/summary_json.hpp (core/config.hpp): included by the header in the header-only
// form, compiled once in src/case_file_write.cpp otherwise.

#include "storesep/io/output/summary_json.hpp"

#include <fstream>

#include <nlohmann/json.hpp>

#include "storesep/io/case_file/detail/json.hpp"
#include "storesep/io/case_file/write.hpp"

namespace storesep::io::output {

namespace detail {
/// The summary as JSON (schema storesep-summary/1).
STORESEP_DECL nlohmann::json to_json(const run_summary& s) {
  nlohmann::json j;
  j["schema"] = "storesep-summary/1";
  j["case"] = {{"name", s.case_name}, {"file", s.case_file}, {"description", s.description}};
  j["status"] = s.status;
  j["aero_model"] = s.aero_model;
  if (!s.notice.empty()) j["notice"] = s.notice;
  if (!s.aero_description.empty()) j["aero_description"] = s.aero_description;
  if (s.critical_mach) j["critical_mach_estimate"] = *s.critical_mach;
  j["warnings"] = s.warnings;
  j["integrator"] = case_file::integrator_json(s.integrator);
  if (s.step_controller) j["step_controller"] = case_file::controller_json(*s.step_controller);
  j["units"] = s.units.name();
  j["t_final"] = s.t_final;
  if (s.final_state) {
    nlohmann::json f;
    const auto cu = trajectory_column_units(s.units);
    for (std::size_t i = 0; i < trajectory_columns.size(); ++i) f[trajectory_columns[i]] = (*s.final_state)[i];
    j["final_state"] = f;
    nlohmann::json u;
    for (std::size_t i = 0; i < trajectory_columns.size(); ++i) u[trajectory_columns[i]] = cu[i];
    j["final_state_units"] = u;
  }
  nlohmann::json ev = nlohmann::json::array();
  for (const event_record& e : s.events) ev.push_back({{"name", e.name}, {"t", e.t}});
  j["events"] = ev;
  j["accepted_steps"] = s.accepted_steps;
  j["rejected_steps"] = s.rejected_steps;
  j["rhs_evaluations"] = s.rhs_evaluations;
  j["wall_time_s"] = s.wall_time;
  j["partial_output"] = s.partial || s.failure.has_value();
  if (!s.stop_reason.empty()) j["stop_reason"] = s.stop_reason;
  if (s.failure)
    j["failure"] = {{"reason", s.failure->reason},
                    {"t", s.failure->t},
                    {"dt", s.failure->dt},
                    {"message", s.failure->message},
                    {"last_state", s.failure->last_state}};
  j["files"] = s.files;
  return j;
}
}  // namespace detail

STORESEP_DECL void write_summary_json(const std::filesystem::path& file, const run_summary& s) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  out << detail::to_json(s).dump(2) << "\n";
  if (!out) throw std::runtime_error("error writing " + file.string());
}

}  // namespace storesep::io::output
