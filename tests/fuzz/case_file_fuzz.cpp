// libFuzzer target for the case-file reader: parse (parse.hpp) + build (build.hpp) of one case
// text, exactly what `load_case_file` does, from memory. Bad input must end in `invalid_input`
// (the library's input error, naming the key); any other exception escaping is a bug and
// aborts, as do the sanitizers' findings (built with -fsanitize=fuzzer,address,undefined).
// Run by scripts/fuzz.sh; crash inputs, once fixed, go to tests/fuzz/regressions/ and are
// replayed by tests/case_file/fuzz_regression_test.cpp.
//
// Environment (for looking at inputs by hand, not used by scripts/fuzz.sh):
//   STORESEP_FUZZ_VERBOSE=1     print each input's outcome (loaded / the invalid_input message);
//   STORESEP_FUZZ_SKIP_KNOWN=1  do not stop at the reader bugs already filed (issue 8, section 2:
//                               nesting deeper than 200, nlohmann's out_of_range for 1e400), to
//                               look for others while those are being fixed.

#include <cxxabi.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <string>
#include <string_view>
#include <typeinfo>

#include <nlohmann/json.hpp>

#include "storesep/io/case_file/build.hpp"

namespace {

bool env_flag(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' && *v != '0';
}

std::string demangled(const std::type_info& t) {
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> s(abi::__cxa_demangle(t.name(), nullptr, nullptr, &status), std::free);
  return status == 0 && s ? std::string(s.get()) : std::string(t.name());
}

[[noreturn]] void fail(const std::string& type, const char* what) {
  std::fprintf(stderr, "case_file_fuzz: %s escaped the case-file reader: %s\n", type.c_str(), what);
  std::abort();
}

/// Largest bracket depth, outside strings.
std::size_t nesting_depth(std::string_view text) {
  std::size_t depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (const char c : text) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return deepest;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace storesep::io::case_file;
  static const bool verbose = env_flag("STORESEP_FUZZ_VERBOSE");
  static const bool skip_known = env_flag("STORESEP_FUZZ_SKIP_KNOWN");
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (skip_known && nesting_depth(text) > 200) return 0;
  try {
    // Relative CSV paths start at the shipped cases (none exist there: a missing-file error).
    const case_spec spec = parse_case_text(text, STORESEP_FUZZ_BASE_DIR, "fuzz");
    (void)build_case(spec);
    if (verbose) std::fprintf(stderr, "case_file_fuzz: loaded\n");
  } catch (const storesep::invalid_input& e) {
    // the expected outcome for bad input
    if (verbose) std::fprintf(stderr, "case_file_fuzz: invalid_input: %s\n", e.what());
  } catch (const nlohmann::json::out_of_range& e) {
    if (!skip_known) fail(demangled(typeid(e)), e.what());
  } catch (const std::exception& e) {
    fail(demangled(typeid(e)), e.what());
  } catch (...) {
    fail("a non-std exception", "");
  }
  return 0;
}
