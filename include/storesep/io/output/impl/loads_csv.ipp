#pragma once
// The definitions of output/loads_csv.hpp (core/config.hpp): included by the header in the header-only
// form, compiled once in src/case_file_output.cpp otherwise.

#include "storesep/io/output/loads_csv.hpp"

namespace storesep::io::output {
STORESEP_DECL void write_loads_csv(const std::filesystem::path& file, const std::vector<trajectory_record>& records,
                            const output_units& u, const std::string& case_name,
                            const std::string& partial_note) {
  loads_csv_writer w(file, u, case_name);
  for (const trajectory_record& r : records) w.row(r);
  w.close(partial_note);
}

STORESEP_DECL loads_csv_writer::loads_csv_writer(const std::filesystem::path& file, const output_units& u, const std::string& case_name)
    : file_(file), units_(u), out_(file, std::ios::binary | std::ios::trunc) {
  if (!out_) throw std::runtime_error("cannot write " + file.string());
  line_.precision(10);
  line_ << "# storesep-loads/1 case: " << comment_safe(case_name) << "\n";
  line_ << "# units: " << u.name() << "\n";
  std::vector<std::string> names{"t", "CA", "CY", "CN", "Cl", "Cm", "Cn"};
  std::vector<std::string> col_units{"s", "1", "1", "1", "1", "1", "1"};
  for (const char* src : {"aero", "ejector", "gravity", "total"}) {
    const bool moments = std::string(src) != "gravity";
    for (const char* c : {"Fx_", "Fy_", "Fz_"}) {
      names.push_back(c + std::string(src));
      col_units.push_back(u.force_name);
    }
    if (moments)
      for (const char* c : {"Mx_", "My_", "Mz_"}) {
        names.push_back(c + std::string(src));
        col_units.push_back(u.moment_name);
      }
  }
  for (const char* c : {"alpha", "beta"}) {
    names.push_back(c);
    col_units.push_back("deg");
  }
  names.push_back("mach");
  col_units.push_back("1");
  line_ << "# column_units: ";
  for (std::size_t i = 0; i < col_units.size(); ++i) line_ << (i ? "," : "") << col_units[i];
  line_ << "\n# forces and moments about the CG in body axes (x forward, y right, z down); coefficients:\n"
           "# report 003 conventions (CA along -x, CN along -z), referred to the freestream q S and q S L\n";
  for (std::size_t i = 0; i < names.size(); ++i) line_ << (i ? "," : "") << names[i];
  line_ << "\n";
  emit();
}

STORESEP_DECL void loads_csv_writer::row(const trajectory_record& r) {
  line_ << r.t;
  for (int i = 0; i < 6; ++i) line_ << "," << r.coefficients(i);
  auto force = [&](const Eigen::Vector3d& f) {
    for (int i = 0; i < 3; ++i) line_ << "," << f(i) / units_.force;
  };
  auto moment = [&](const Eigen::Vector3d& m) {
    for (int i = 0; i < 3; ++i) line_ << "," << m(i) / units_.moment;
  };
  force(r.aero_force_B);
  moment(r.aero_moment_B);
  force(r.ejector_force_B);
  moment(r.ejector_moment_B);
  force(r.gravity_force_B);
  force(r.total_force_B);
  moment(r.total_moment_B);
  line_ << "," << units::to_degrees(r.alpha) << "," << units::to_degrees(r.beta) << "," << r.mach << "\n";
  emit();
}

STORESEP_DECL void loads_csv_writer::close(const std::string& partial_note) {
  out_.close();
  if (!out_) throw std::runtime_error("error writing " + file_.string());
  if (partial_note.empty()) return;
  std::string line = "# PARTIAL: ";  // piecewise: GCC 12 -Wrestrict misfires on "..." + std::string&&
  line += comment_safe(partial_note);
  prepend_line(file_, line);
}

STORESEP_DECL void loads_csv_writer::emit() {
  const std::string s = line_.str();
  out_.write(s.data(), static_cast<std::streamsize>(s.size()));
  if (!out_) throw std::runtime_error("error writing " + file_.string());
  bytes_ += s.size();
  line_.str(std::string());
}

}  // namespace storesep::io::output
