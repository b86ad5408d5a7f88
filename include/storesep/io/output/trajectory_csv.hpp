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
inline trajectory_row make_trajectory_row(const trajectory_record& r, const output_units& u,
                                          const Eigen::Vector3d& carriage_W = Eigen::Vector3d::Zero()) {
  const frames::vector_in<frames::flight, double> d_F(Eigen::Vector3d(r.p_W - carriage_W));
  const frames::vector_in<frames::reporting, double> d_R = frames::to_reporting(d_F);
  const Eigen::Quaterniond q(r.q_WB(0), r.q_WB(1), r.q_WB(2), r.q_WB(3));
  const Eigen::Vector3d v_B = q.normalized().conjugate() * r.v_W;
  trajectory_row row;
  row[0] = r.t;
  row[1] = d_R.x() / u.length;
  row[2] = d_R.y() / u.length;
  row[3] = d_R.z() / u.length;
  row[4] = units::to_degrees(r.euler(2));  // phi
  row[5] = units::to_degrees(r.euler(1));  // theta
  row[6] = units::to_degrees(r.euler(0));  // psi
  for (int i = 0; i < 3; ++i) {
    row[7 + static_cast<std::size_t>(i)] = v_B(i) / u.velocity;
    row[10 + static_cast<std::size_t>(i)] = units::to_degrees(r.w_B(i));
  }
  return row;
}

/// The unit of each trajectory column.
inline std::array<std::string, 13> trajectory_column_units(const output_units& u) {
  return {"s", u.length_name, u.length_name, u.length_name, "deg", "deg", "deg",
          u.velocity_name, u.velocity_name, u.velocity_name, "deg/s", "deg/s", "deg/s"};
}

/// Writes the trajectory CSV row by row, header first, counting the bytes it writes (the case
/// runner streams a run's rows as it goes, within an output budget).
class trajectory_csv_writer {
 public:
  /// Creates `file` and writes the header; the case name goes in as `comment_safe` text.
  /// @throws std::runtime_error when the file cannot be created or written.
  trajectory_csv_writer(const std::filesystem::path& file, const output_units& u, const std::string& case_name)
      : file_(file), units_(u), out_(file, std::ios::binary | std::ios::trunc) {
    if (!out_) throw std::runtime_error("cannot write " + file.string());
    line_.precision(10);
    line_ << "# storesep-trajectory/1 case: " << comment_safe(case_name) << "\n";
    line_ << "# units: " << u.name() << "\n";
    line_ << "# column_units: ";
    const auto cu = trajectory_column_units(u);
    for (std::size_t i = 0; i < cu.size(); ++i) line_ << (i ? "," : "") << cu[i];
    line_ << "\n";
    line_ << "# x y z: CG displacement from carriage, reporting axes (x aft, y starboard, z down; reports 000, 004)\n";
    line_ << "# phi theta psi: 3-2-1 Euler angles, body axes in flight axes; u v w: CG velocity relative to the\n";
    line_ << "# inertial axes in body axes (report 003 B.4); p q r: body rates\n";
    for (std::size_t i = 0; i < trajectory_columns.size(); ++i) line_ << (i ? "," : "") << trajectory_columns[i];
    line_ << "\n";
    emit();
  }

  /// Appends the row of one sample.
  /// @throws std::runtime_error when the write fails.
  void row(const trajectory_record& r) {
    const trajectory_row row = make_trajectory_row(r, units_);
    for (std::size_t i = 0; i < row.values.size(); ++i) line_ << (i ? "," : "") << row[i] + 0.0;  // no "-0"
    line_ << "\n";
    emit();
  }

  /// Bytes written so far.
  std::uintmax_t bytes() const { return bytes_; }

  /// Flushes and closes the file; a non-empty `partial_note` (why the rows end early) becomes a
  /// `# PARTIAL:` first line.
  /// @throws std::runtime_error when a write fails.
  void close(const std::string& partial_note = {}) {
    out_.close();
    if (!out_) throw std::runtime_error("error writing " + file_.string());
    if (partial_note.empty()) return;
    std::string line = "# PARTIAL: ";  // piecewise: GCC 12 -Wrestrict misfires on "..." + std::string&&
    line += comment_safe(partial_note);
    prepend_line(file_, line);
  }

 private:
  void emit() {
    const std::string s = line_.str();
    out_.write(s.data(), static_cast<std::streamsize>(s.size()));
    if (!out_) throw std::runtime_error("error writing " + file_.string());
    bytes_ += s.size();
    line_.str(std::string());
  }
  std::filesystem::path file_;
  output_units units_;
  std::ofstream out_;
  std::ostringstream line_;
  std::uintmax_t bytes_ = 0;
};

/// Writes the trajectory CSV of recorded samples.
/// @param partial_note  non-empty for a failed run: why the rows end early
/// @throws std::runtime_error when the file cannot be written.
inline void write_trajectory_csv(const std::filesystem::path& file, const std::vector<trajectory_record>& records,
                                 const output_units& u, const std::string& case_name,
                                 const std::string& partial_note = {}) {
  trajectory_csv_writer w(file, u, case_name);
  for (const trajectory_record& r : records) w.row(r);
  w.close(partial_note);
}

}  // namespace storesep::io::output
