#pragma once
// The validation report's log (scripts/validation_report.sh): a test calls `validation_figure`
// where it asserts a validation figure, with the figure's value, its reference (exact solution,
// published value, design order, ...) and the tolerance the test asserts, |value − reference| ≤
// tolerance. When the environment variable STORESEP_VALIDATION_LOG names a file, one JSON line
// per call is appended to it; otherwise nothing happens. It never throws and never changes a
// test's outcome: the test's own CHECK stays the assertion.
//
// A figure that is one point of a series (an error against the step, an order against the mesh)
// gives `figure_series{series name, parameter name, parameter value}`: the report plots the
// series' values against the parameter.

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

namespace storesep::test {

/// The tolerance of a figure the test does not assert on its own (a point of a series whose
/// order, say, is the asserted figure): the report shows it without a verdict.
inline constexpr double not_asserted = std::numeric_limits<double>::infinity();

/// A number for a figure's name, short ("0.005", "1e-04").
inline std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

/// One point of a plotted series: `parameter` is the abscissa (a step, a panel count, ...).
struct figure_series {
  std::string_view name;
  std::string_view parameter_name;
  double parameter = 0.0;
};

namespace detail {

inline void append_json_string(std::string& out, std::string_view s) {
  out += '"';
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", u);
      out += buf;
    } else {
      out += c;
    }
  }
  out += '"';
}

inline void append_json_number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    // JSON has no NaN or infinity: null (a value or reference of null is a failure in the
    // report; a tolerance of null is `not_asserted`)
    out += "null";
    return;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  out += buf;
}

inline std::string current_test_name() {
  try {
    return Catch::getResultCapture().getCurrentTestName();
  } catch (...) {
    return {};
  }
}

}  // namespace detail

/// Logs one validation figure for the report (see the top of this file); a no-op unless
/// STORESEP_VALIDATION_LOG is set. `tolerance` is absolute (`not_asserted`: no verdict). `unit` is the unit of value, reference and tolerance ("" for
/// a plain number); `source` cites the reference ("report 003 B.2", "exact", "DATCOM").
inline void validation_figure(std::string_view group, std::string_view name, double value,
                              double reference, double tolerance, std::string_view unit,
                              std::string_view source,
                              const std::optional<figure_series>& series = std::nullopt) noexcept {
  const char* path = std::getenv("STORESEP_VALIDATION_LOG");
  if (path == nullptr || *path == '\0') return;
  try {
    std::string line = "{\"group\":";
    detail::append_json_string(line, group);
    line += ",\"name\":";
    detail::append_json_string(line, name);
    line += ",\"value\":";
    detail::append_json_number(line, value);
    line += ",\"reference\":";
    detail::append_json_number(line, reference);
    line += ",\"tolerance\":";
    detail::append_json_number(line, tolerance);
    line += ",\"unit\":";
    detail::append_json_string(line, unit);
    line += ",\"source\":";
    detail::append_json_string(line, source);
    line += ",\"test\":";
    detail::append_json_string(line, detail::current_test_name());
    if (series) {
      line += ",\"series\":";
      detail::append_json_string(line, series->name);
      line += ",\"parameter_name\":";
      detail::append_json_string(line, series->parameter_name);
      line += ",\"parameter\":";
      detail::append_json_number(line, series->parameter);
    }
    line += "}\n";
    static std::mutex m;
    const std::lock_guard<std::mutex> lock(m);
    if (std::FILE* f = std::fopen(path, "a")) {  // append + flush: safe across test processes
      std::fputs(line.c_str(), f);
      std::fclose(f);
    }
  } catch (...) {
    // a log that cannot be written must not change the test
  }
}

}  // namespace storesep::test
