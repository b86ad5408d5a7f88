#pragma once
/// @file
/// A progress line for long runs: "t = 0.2130 / 0.4000 s (53 %), 2130 steps, 3.1 s", rewritten
/// in place (carriage return) on a terminal stream (stderr), throttled to one update per
/// `interval` seconds of wall time and silent for the first `delay` seconds, so a short run
/// prints nothing. An observer (analysis/observers.hpp) wraps it (`progress_observer`): it asks
/// `due()` in `wants`, so between updates it costs one clock read per step.

#include <chrono>
#include <cstdio>
#include <ostream>

#include "storesep/core/config.hpp"

namespace storesep::io::output {

class progress_line {
 public:
  using clock = std::chrono::steady_clock;

  /// @param end_time  the run's end time [s] (for the percentage)
  /// @param os        where to print (std::cerr)
  /// @param interval  wall seconds between updates
  /// @param delay     wall seconds before the first update
  progress_line(double end_time, std::ostream& os, double interval = 0.5, double delay = 1.0);

  /// True when an update is due: `delay` after the start, then every `interval`.
  bool due() const;

  /// Prints the line for simulated time t after `steps` accepted steps.
  void update(double t, std::size_t steps);

  /// Ends the line (a newline) if anything was printed.
  void finish();

  bool printed() const { return printed_; }

 private:
  static double seconds(clock::duration d) { return std::chrono::duration<double>(d).count(); }
  double end_time_;
  std::ostream& os_;
  double interval_, delay_;
  clock::time_point start_, last_;
  bool printed_ = false;
};

}  // namespace storesep::io::output

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/io/output/impl/progress_line.ipp"
#endif
