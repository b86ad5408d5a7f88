#pragma once
/// @file
/// Text that goes into the `# ...` comment lines of the output CSV files (and onto the
/// terminal): one line, whatever the case file holds. Control characters (a newline in a case
/// name would start a line of its own in the header, an escape sequence would drive the
/// terminal) are written as C escapes (`\n`, `\t`, `\x1b`) and the backslash as `\\`, so the
/// text reads back unambiguously. And the `# PARTIAL:` first line that a run which stopped
/// early puts in front of a file written while it ran.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace storesep::io::output {

/// `text` on one line: control characters (below 0x20, and 0x7f) as C escapes, `\` as `\\`.
inline std::string comment_safe(const std::string& text) {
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

/// Rewrites `file` with `line` (plus a newline) in front of its content: through a sibling
/// `<file>.prepend` renamed over it, so the file is never seen half-copied.
/// @throws std::runtime_error when a read, write or rename fails.
inline void prepend_line(const std::filesystem::path& file, const std::string& line) {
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
