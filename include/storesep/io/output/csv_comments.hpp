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

#include "storesep/core/config.hpp"

namespace storesep::io::output {

/// `text` on one line: control characters (below 0x20, and 0x7f) as C escapes, `\` as `\\`.
STORESEP_DECL std::string comment_safe(const std::string& text);

/// Rewrites `file` with `line` (plus a newline) in front of its content: through a sibling
/// `<file>.prepend` renamed over it, so the file is never seen half-copied.
/// @throws std::runtime_error when a read, write or rename fails.
STORESEP_DECL void prepend_line(const std::filesystem::path& file, const std::string& line);

}  // namespace storesep::io::output

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/io/output/impl/csv_comments.ipp"
#endif
