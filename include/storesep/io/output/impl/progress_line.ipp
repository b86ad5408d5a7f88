#pragma once
// The definitions of output/progress_line.hpp (core/config.hpp): included by the header in the header-only
// form, compiled once in src/case_file_output.cpp otherwise.

#include "storesep/io/output/progress_line.hpp"

namespace storesep::io::output {

STORESEP_DECL progress_line::progress_line(double end_time, std::ostream& os, double interval, double delay)
    : end_time_(end_time), os_(os), interval_(interval), delay_(delay), start_(clock::now()), last_(start_) {}

STORESEP_DECL bool progress_line::due() const {
  const clock::time_point now = clock::now();
  return seconds(now - start_) >= delay_ && (!printed_ || seconds(now - last_) >= interval_);
}

STORESEP_DECL void progress_line::update(double t, std::size_t steps) {
  last_ = clock::now();
  char buf[160];
  std::snprintf(buf, sizeof buf, "\r  t = %.4f / %.4f s (%3.0f %%), %zu steps, %.1f s wall   ", t, end_time_,
                end_time_ > 0 ? 100.0 * t / end_time_ : 0.0, steps, seconds(last_ - start_));
  os_ << buf << std::flush;
  printed_ = true;
}

STORESEP_DECL void progress_line::finish() {
  if (printed_) os_ << "\n" << std::flush;
  printed_ = false;
}

}  // namespace storesep::io::output
