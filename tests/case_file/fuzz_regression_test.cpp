// Replays the fuzzer's crash inputs (tests/fuzz/regressions/, each one fixed when it was added;
// scripts/fuzz.sh, tests/fuzz/case_file_fuzz.cpp): each file must load, or be refused with
// `invalid_input`, never anything else. The same parse + build as the fuzz target, from memory.

#include <catch2/catch.hpp>
#include <algorithm>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "storesep/io/case_file/build.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

namespace {

const std::filesystem::path regressions =
    std::filesystem::path(STORESEP_TEST_DATA_DIR) / ".." / ".." / "tests" / "fuzz" / "regressions";

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// "loaded", "invalid_input" or what else escaped.
std::string outcome(const std::string& text) {
  using namespace storesep::io::case_file;
  try {
    const case_spec spec = parse_case_text(text, STORESEP_TEST_DATA_DIR, "fuzz");
    (void)build_case(spec);
    return "loaded";
  } catch (const storesep::invalid_input&) {
    return "invalid_input";
  } catch (const std::exception& e) {
    return std::string("other exception: ") + e.what();
  } catch (...) {
    return "a non-std exception";
  }
}

}  // namespace

TEST_CASE("Every fuzzer crash input kept in tests/fuzz/regressions loads or throws invalid_input",
          "[case_file][fuzz_regression]") {
  REQUIRE(std::filesystem::is_directory(regressions));
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(regressions))
    if (e.is_regular_file() && e.path().filename() != "README.md") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    const std::string result = outcome(read_all(f));
    INFO(f.filename().string() << ": " << result);
    CHECK((result == "loaded" || result == "invalid_input"));
  }
}

}  // namespace STORESEP_UNITY_ID
