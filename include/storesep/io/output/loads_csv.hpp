#pragma once
/// @file
/// The loads CSV: per recorded sample, the aerodynamic coefficients (report 003 conventions:
/// CA along −x_B, CY +y_B, CN −z_B; Cl, Cm, Cn about +x_B, +y_B, +z_B, referred to q∞ S and
/// q∞ S L), the aerodynamic, ejector, gravity and total forces and moments about the CG in
/// body axes (x forward, y right, z down), and the store's incidence, sideslip and Mach:
///
///   t,CA,CY,CN,Cl,Cm,Cn,
///   Fx_aero,Fy_aero,Fz_aero,Mx_aero,My_aero,Mz_aero,
///   Fx_ejector,Fy_ejector,Fz_ejector,Mx_ejector,My_ejector,Mz_ejector,
///   Fx_gravity,Fy_gravity,Fz_gravity,
///   Fx_total,Fy_total,Fz_total,Mx_total,My_total,Mz_total,alpha,beta,mach
///
/// Header comment lines as in trajectory_csv.hpp (`# units:`, `# column_units:`, the case name
/// `comment_safe`, a `# PARTIAL:` first line for a run that stopped early).

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "storesep/core/config.hpp"
#include "storesep/analysis/recorder.hpp"
#include "storesep/core/units.hpp"
#include "storesep/io/output/csv_comments.hpp"
#include "storesep/io/output/output_units.hpp"

namespace storesep::io::output {

/// Writes the loads CSV row by row, header first, counting the bytes it writes.
class loads_csv_writer {
 public:
  /// Creates `file` and writes the header; the case name goes in as `comment_safe` text.
  /// @throws std::runtime_error when the file cannot be created or written.
  loads_csv_writer(const std::filesystem::path& file, const output_units& u, const std::string& case_name);

  /// Appends the row of one sample.
  /// @throws std::runtime_error when the write fails.
  void row(const trajectory_record& r);

  /// Bytes written so far.
  std::uintmax_t bytes() const { return bytes_; }

  /// Flushes and closes the file; a non-empty `partial_note` becomes a `# PARTIAL:` first line.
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

/// Writes the loads CSV of recorded samples.
/// @throws std::runtime_error when the file cannot be written.
STORESEP_DECL void write_loads_csv(const std::filesystem::path& file, const std::vector<trajectory_record>& records,
                            const output_units& u, const std::string& case_name,
                            const std::string& partial_note = {});

}  // namespace storesep::io::output

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/io/output/impl/loads_csv.ipp"
#endif
