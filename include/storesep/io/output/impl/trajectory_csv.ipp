#pragma once
// The definitions of output/trajectory_csv.hpp (core/config.hpp): included by the header in the header-only
// form, compiled once in src/case_file_output.cpp otherwise.

#include "storesep/io/output/trajectory_csv.hpp"

namespace storesep::io::output {
STORESEP_DECL trajectory_row make_trajectory_row(const trajectory_record& r, const output_units& u,
                                          const Eigen::Vector3d& carriage_W) {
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

STORESEP_DECL std::array<std::string, 13> trajectory_column_units(const output_units& u) {
  return {"s", u.length_name, u.length_name, u.length_name, "deg", "deg", "deg",
          u.velocity_name, u.velocity_name, u.velocity_name, "deg/s", "deg/s", "deg/s"};
}

STORESEP_DECL void write_trajectory_csv(const std::filesystem::path& file, const std::vector<trajectory_record>& records,
                                 const output_units& u, const std::string& case_name,
                                 const std::string& partial_note) {
  trajectory_csv_writer w(file, u, case_name);
  for (const trajectory_record& r : records) w.row(r);
  w.close(partial_note);
}

STORESEP_DECL trajectory_csv_writer::trajectory_csv_writer(const std::filesystem::path& file, const output_units& u, const std::string& case_name)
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

STORESEP_DECL void trajectory_csv_writer::row(const trajectory_record& r) {
  const trajectory_row row = make_trajectory_row(r, units_);
  for (std::size_t i = 0; i < row.values.size(); ++i) line_ << (i ? "," : "") << row[i] + 0.0;  // no "-0"
  line_ << "\n";
  emit();
}

STORESEP_DECL void trajectory_csv_writer::close(const std::string& partial_note) {
  out_.close();
  if (!out_) throw std::runtime_error("error writing " + file_.string());
  if (partial_note.empty()) return;
  std::string line = "# PARTIAL: ";  // piecewise: GCC 12 -Wrestrict misfires on "..." + std::string&&
  line += comment_safe(partial_note);
  prepend_line(file_, line);
}

STORESEP_DECL void trajectory_csv_writer::emit() {
  const std::string s = line_.str();
  out_.write(s.data(), static_cast<std::streamsize>(s.size()));
  if (!out_) throw std::runtime_error("error writing " + file_.string());
  bytes_ += s.size();
  line_.str(std::string());
}

}  // namespace storesep::io::output
