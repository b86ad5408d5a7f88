#pragma once
// The definitions of output/csv_comments.hpp (core/config.hpp): included by the header in the header-only
// form, compiled once in src/case_file_output.cpp otherwise.

#include "storesep/io/output/csv_comments.hpp"

namespace storesep::io::output {
STORESEP_DECL std::string comment_safe(const std::string& text) {
  std::string s;
  s.reserve(text.size());
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (ch == '\\') s += "\\\\";
    else if (ch == '\n') s += "\\n";
    else if (ch == '\r') s += "\\r";
    else if (ch == '\t') s += "\\t";
    else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned>(c));
      s += buf;
    } else {
      s += ch;
    }
  }
  return s;
}

STORESEP_DECL void prepend_line(const std::filesystem::path& file, const std::string& line) {
  const std::filesystem::path tmp = file.string() + ".prepend";
  {
    std::ifstream in(file, std::ios::binary);
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!in || !out) throw std::runtime_error("cannot rewrite " + file.string());
    out << line << "\n";
    if (in.peek() != std::ifstream::traits_type::eof()) out << in.rdbuf();
    out.flush();
    if (!out) throw std::runtime_error("error writing " + tmp.string());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) throw std::runtime_error("cannot rename " + tmp.string() + " to " + file.string() + ": " + ec.message());
}

}  // namespace storesep::io::output
