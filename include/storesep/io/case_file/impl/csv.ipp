#pragma once
// The definitions of case_file/csv.hpp (core/config.hpp): included by the header in the header-only
// form, compiled once in src/case_file_parse.cpp otherwise.

#include "storesep/io/case_file/csv.hpp"

namespace storesep::io::case_file {
namespace detail {
STORESEP_DECL std::string trim(std::string_view s) {
  std::size_t a = 0, b = s.size();
  while (a < b && (s[a] == ' ' || s[a] == '\t' || s[a] == '\r')) ++a;
  while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t' || s[b - 1] == '\r')) --b;
  return std::string(s.substr(a, b - a));
}

STORESEP_DECL std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (;;) {
    const std::size_t c = line.find(',', start);
    cells.push_back(trim(std::string_view(line).substr(start, c == std::string::npos ? std::string::npos : c - start)));
    if (c == std::string::npos) break;
    start = c + 1;
  }
  return cells;
}

/// The whole cell as a finite double, or nothing.
STORESEP_DECL std::optional<double> parse_number(const std::string& cell) {
  if (cell.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (end != cell.c_str() + cell.size() || errno == ERANGE || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace detail
STORESEP_DECL csv_table read_csv(const std::filesystem::path& file, const std::string& field) {
  csv_table t;
  t.path = file.string();
  std::ifstream in(file);
  if (!in)
    throw invalid_input(field, "\"" + t.path + "\"", "an existing, readable CSV file",
                        "paths are relative to the case file's folder");
  std::string line;
  std::size_t line_no = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string s = detail::trim(line);
    if (s.empty()) continue;
    if (s[0] == '#') {
      const std::string body = detail::trim(std::string_view(s).substr(1));
      if (body.rfind("units:", 0) == 0) {
        const std::string name = detail::trim(std::string_view(body).substr(6));
        t.units = unit_system_from_name(name, field + " (" + t.path + " line " +
                                                  std::to_string(line_no) + ")");
      }
      continue;
    }
    const std::vector<std::string> cells = detail::split_commas(s);
    if (!header) {
      for (const std::string& c : cells) {
        csv_column col;
        const std::size_t b = c.find('[');
        if (b != std::string::npos) {
          const std::size_t e = c.find(']', b);
          if (e == std::string::npos)
            throw invalid_input(field, "header '" + c + "' at " + t.path + ":" + std::to_string(line_no),
                                "a column name, optionally with a unit in brackets: 'dz [ft]'");
          col.name = detail::trim(std::string_view(c).substr(0, b));
          col.unit = detail::trim(std::string_view(c).substr(b + 1, e - b - 1));
        } else {
          col.name = c;
        }
        if (col.name.empty())
          throw invalid_input(field, "an empty column name at " + t.path + ":" + std::to_string(line_no),
                              "a header row naming every column");
        t.columns.push_back(col);
      }
      header = true;
      continue;
    }
    if (cells.size() != t.columns.size())
      throw invalid_input(field,
                          std::to_string(cells.size()) + " cells in '" + s + "' at " + t.path + ":" +
                              std::to_string(line_no),
                          std::to_string(t.columns.size()) + " cells, one per header column");
    std::vector<double> row(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::optional<double> v = detail::parse_number(cells[i]);
      if (!v)
        throw invalid_input(field,
                            "'" + cells[i] + "' in column '" + t.columns[i].name + "' at " + t.path +
                                ":" + std::to_string(line_no),
                            "a finite number in every cell");
      row[i] = *v;
    }
    t.rows.push_back(std::move(row));
    t.lines.push_back(line_no);
  }
  if (!header) throw invalid_input(field, "\"" + t.path + "\" (no header row)", "a CSV file with a header row");
  if (t.rows.empty()) throw invalid_input(field, "\"" + t.path + "\" (no data rows)", "at least one data row");
  return t;
}

}  // namespace storesep::io::case_file
