#pragma once
/// @file
/// Reading the numeric CSV files a case refers to (aero data, force curves, prescribed motion).
///
/// Format: comma-separated; blank lines and lines starting with `#` are skipped, except a
/// comment `# units: SI` or `# units: ft-slug-lbf`, which sets the file's unit system (the
/// case's otherwise). The first other line is the header: column names, each optionally with a
/// unit in brackets, `dz [ft]`, `theta [deg]`, `t [s]`. Every following line has one number per
/// column. Errors name the case key that refers to the file, the file, the line and the column.

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "storesep/core/config.hpp"
#include "storesep/core/error.hpp"
#include "storesep/io/case_file/units_spec.hpp"

namespace storesep::io::case_file {

struct csv_column {
  std::string name;
  std::string unit;  ///< as written between brackets; empty when none
};

struct csv_table {
  std::string path;  ///< as resolved (for messages)
  std::optional<unit_system> units;  ///< from a `# units:` comment
  std::vector<csv_column> columns;
  std::vector<std::vector<double>> rows;
  std::vector<std::size_t> lines;  ///< file line of each row (1-based)

  /// Index of the column called `name`, if any.
  std::optional<std::size_t> column(std::string_view name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i].name == name) return i;
    return std::nullopt;
  }
};

/// Reads a CSV file.
/// @param file   path as resolved against the case file's folder
/// @param field  the case key that names the file (e.g. "aero.csv"), for messages
/// @throws invalid_input naming `field` when the file is missing or unreadable, has no header,
///         no data rows, a row with the wrong number of cells, or a cell that is not a number.
STORESEP_DECL csv_table read_csv(const std::filesystem::path& file, const std::string& field);

}  // namespace storesep::io::case_file

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/io/case_file/impl/csv.ipp"
#endif
