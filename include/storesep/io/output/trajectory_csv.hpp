#pragma once
/// @file
/// The trajectory CSV: one row per recorded sample with the columns
///
///   t,x,y,z,phi,theta,psi,u,v,w,p,q,r
///
///  - t [s];
///  - x, y, z: CG displacement from carriage in the reporting axes of reports 000 and 004
///    (x aft, y starboard, z down; `frames::to_reporting` of the Flight-axis displacement, which
///    for a steady release is the displacement in W) [m or ft];
///  - phi, theta, psi: 3-2-1 Euler angles of the body axes in the Flight axes [deg]
///    (core/euler_angles.hpp);
///  - u, v, w: CG velocity relative to the Inertial axes, in body axes (report 003 B.4) [m/s or ft/s];
///  - p, q, r: body rates [deg/s].
///
/// Header: comment lines `# storesep-trajectory/1`, `# units: SI|ft-slug-lbf`, `# column_units:
/// s,m,...` (machine-readable, the same `# units:` convention the case reader accepts for its
/// CSV inputs), a description of the columns, then the header row. A run that failed writes the
/// rows up to its last accepted step and says so in a `# PARTIAL:` line first. The case name
/// in the first line is `comment_safe` (one line, control characters escaped).

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "storesep/core/config.hpp"
#include "storesep/analysis/recorder.hpp"
#include "storesep/core/frames.hpp"
#include "storesep/core/units.hpp"
#include "storesep/io/output/csv_comments.hpp"
#include "storesep/io/output/output_units.hpp"

namespace storesep::io::output {

/// One trajectory row in output units (see the file comment), in column order.
struct trajectory_row {
  std::array<double, 13> values{};
  double& operator[](std::size_t i) { return values[i]; }
  double operator[](std::size_t i) const { return values[i]; }
};

inline constexpr std::array<const char*, 13> trajectory_columns{"t", "x", "y", "z", "phi", "theta", "psi",
                                                                "u", "v", "w", "p", "q", "r"};

/// The row of a recorded sample; `carriage_W` is the CG at carriage in W [m] (W's origin: zero).
STORESEP_DECL trajectory_row make_trajectory_row(const trajectory_record& r, const output_units& u,
                                          const Eigen::Vector3d& carriage_W = Eigen::Vector3d::Zero());

/// The unit of each trajectory column.
STORESEP_DECL std::array<std::string, 13> trajectory_column_units(const output_units& u);

/// Writes the trajectory CSV row by row, header first, counting the bytes it writes (the case
/// runner streams a run's rows as it goes, within an output budget).
class trajectory_csv_writer {
 public:
  /// Creates `file` and writes the header; the case name goes in as `comment_safe` text.
  /// @throws std::runtime_error when the file cannot be created or written.
  trajectory_csv_writer(const std::filesystem::path& file, const output_units& u, const std::string& case_name);

  /// Appends the row of one sample.
  /// @throws std::runtime_error when the write fails.
  void row(const trajectory_record& r);

  /// Bytes written so far.
  std::uintmax_t bytes() const { return bytes_; }

  /// Flushes and closes the file; a non-empty `partial_note` (why the rows end early) becomes a
  /// `# PARTIAL:` first line.
  /// @throws std::runtime_error when a write fails.
  void close(const std::string& partial_note = {});

 private:
  void emit();
  std::filesystem::path file_;
  output_units units_;
  std::ofstream out_;
  std::ostringstream line_;
  std::uintmax_t bytes_ = 0;
};

/// Writes the trajectory CSV of recorded samples.
/// @param partial_note  non-empty for a failed run: why the rows end early
/// @throws std::runtime_error when the file cannot be written.
STORESEP_DECL void write_trajectory_csv(const std::filesystem::path& file, const std::vector<trajectory_record>& records,
                                 const output_units& u, const std::string& case_name,
                                 const std::string& partial_note = {});

}  // namespace storesep::io::output

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/io/output/impl/trajectory_csv.ipp"
#endif
