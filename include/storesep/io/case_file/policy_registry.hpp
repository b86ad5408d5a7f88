#pragma once
/// @file
/// The registry that maps a case's integrator and step-controller names onto compiled runners:
/// one function pointer per legal pair, keyed by the names of `integrator_list.hpp` and
/// `controller_list.hpp` (a self-controlled integrator's controller name is empty). The runners
/// are made by `run_with.hpp` (`run_case_with<I, C>`, `add_legal_pairs`); the library's own
/// registry of every legal pair is `case_registry()` (`registry.hpp`). This header needs no
/// simulator: a program that only runs cases through a registry includes this one.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "storesep/core/config.hpp"
#include "storesep/analysis/recorder.hpp"
#include "storesep/io/case_file/build.hpp"
#include "storesep/io/output/progress_line.hpp"
#include "storesep/simulator/run_result.hpp"

namespace storesep::io::case_file {

/// What a run reports to, besides its result: a recorder and a progress line, each optional;
/// and a termination callback, asked once per accepted step (and at the initial state): when
/// it returns true the run ends there (status `stopped_by_monitor`), that step recorded. The
/// case runner stops this way on SIGINT/SIGTERM and at its output budget.
struct case_observers {
  recorder<double>* record = nullptr;
  output::progress_line* progress = nullptr;
  std::function<bool()> stop_requested{};
};

/// A compiled run of a built case with one integrator × controller pair.
/// @throws integration_error (numerical failure), aero::table_range_error (a table left its
///         range under out_of_range "error"), invalid_input (options the run rejects).
using case_runner = run_result<double> (*)(const case_setup&, case_observers&);

struct registry_entry {
  std::string_view integrator;
  std::string_view controller;  ///< empty: the integrator controls its own step
  case_runner run;
};

/// The controller name a case's runner is filed under: its model, or empty when it has none.
inline std::string_view controller_name_of(const case_spec& c) {
  return c.step_controller ? controller_name(*c.step_controller) : std::string_view{};
}

/// Name → compiled runner, for every legal integrator × controller pair.
class policy_registry {
 public:
  void add(registry_entry e) { entries_.push_back(e); }
  void append(const policy_registry& other) {
    entries_.insert(entries_.end(), other.entries_.begin(), other.entries_.end());
  }
  /// The runner for a pair (controller "" for a self-controlled integrator), or nullptr.
  case_runner find(std::string_view integrator, std::string_view controller) const {
    for (const registry_entry& e : entries_)
      if (e.integrator == integrator && e.controller == controller) return e.run;
    return nullptr;
  }
  /// The runner for the case's pair, or nullptr.
  case_runner find(const case_spec& c) const { return find(c.integrator.name, controller_name_of(c)); }
  const std::vector<registry_entry>& entries() const { return entries_; }

 private:
  std::vector<registry_entry> entries_;
};

}  // namespace storesep::io::case_file

