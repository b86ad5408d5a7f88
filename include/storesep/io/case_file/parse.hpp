#pragma once
/// @file
/// Reading a case file (`storesep-case/1`, JSON) into a `case_spec` (SI).
///
/// Every field is checked where it is read, and the first bad one throws `invalid_input` whose
/// `field()` is its key path ("store.inertia.Ixx", "ejector.pistons[1].stroke",
/// "aero.csv") and whose message says what was found and what was expected. Unknown keys are
/// errors too (a misspelt key would otherwise be silently ignored), except `comment`, `note`
/// and keys starting with `_`, which are free text anywhere. Units: see `units_spec.hpp`.
///
/// The reader (`parse_case_file`, `parse_case_text`) checks the JSON and the ranges; library
/// constructors check the rest (inertia tensor, flight condition, tables) when `build.hpp` makes
/// the policies, with the same key paths. `load_case_file` (build.hpp) does both, and nothing is
/// run or written before it returns. The reader of an nlohmann-json document (`parse_case`,
/// `object_reader`) is in detail/json.hpp: this header does not include nlohmann-json.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "storesep/core/config.hpp"
#include "storesep/core/error.hpp"
#include "storesep/core/units.hpp"
#include "storesep/io/case_file/case_spec.hpp"
#include "storesep/io/case_file/policy_catalogue.hpp"
#include "storesep/io/case_file/units_spec.hpp"

namespace storesep::io::case_file {

/// Limits on a case document, checked while it is read (before the tree is built deeper):
/// nlohmann's destructor, `dump` and this reader recurse, so depth is bounded up front.
inline constexpr std::size_t max_case_file_bytes = std::size_t{64} << 20;  ///< 64 MiB
inline constexpr int max_json_depth = 64;                                   ///< nested arrays/objects
inline constexpr std::size_t max_json_string = std::size_t{1} << 20;       ///< 1 MiB per string or key

/// Reads and parses a case file.
/// @throws invalid_input naming the file for a missing, unreadable, non-regular or oversized
///         file and for malformed JSON (with its byte, line and column), else naming the key
///         path of the first bad field.
STORESEP_DECL case_spec parse_case_file(const std::filesystem::path& file);

/// Parses case text (tests, tools); relative CSV paths start at `base_dir`.
STORESEP_DECL case_spec parse_case_text(const std::string& text, const std::filesystem::path& base_dir = ".",
                                 const std::string& default_name = "case");

}  // namespace storesep::io::case_file

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/io/case_file/impl/parse.ipp"
#  include "storesep/io/case_file/impl/parse_slender_body.ipp"
#  include "storesep/io/case_file/impl/parse_synthesis.ipp"
#endif
