#pragma once
// The definitions of output/output_directory.hpp (core/config.hpp): included by the header in the header-only
// form, compiled once in src/case_file_output.cpp otherwise.

#include "storesep/io/output/output_directory.hpp"

namespace storesep::io::output {
namespace detail {
STORESEP_DECL bool has_control_character(const std::string& s) {
  for (const char ch : s)
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) return true;
  return false;
}

/// `s` in double quotes (piecewise: GCC 12's -Wrestrict misfires on "\"" + std::string&&).
STORESEP_DECL std::string quoted_text(const std::string& s) {
  std::string q = "\"";
  q += comment_safe(s);
  q += '"';
  return q;
}

}  // namespace detail
STORESEP_DECL std::filesystem::path case_output_directory(const std::string& name, const std::string& directory) {
  const std::string hint = "give --out DIR on the command line to write elsewhere";
  if (directory == "out/" + name) {
    const bool one_component = !name.empty() && name != "." && name != ".." &&
                               name.find_first_of("/\\") == std::string::npos && !detail::has_control_character(name);
    if (!one_component)
      throw invalid_input("name", detail::quoted_text(name),
                          "a name that is one path component (no '/', '\\', control characters, not \".\" or "
                          "\"..\") when it names the output directory out/<name>",
                          "set output.directory, or " + hint);
  }
  const std::filesystem::path p(directory);
  bool escapes = directory.empty() || detail::has_control_character(directory) || p.has_root_name() ||
                 p.has_root_directory();
  for (const std::filesystem::path& part : p)
    if (part == "..") escapes = true;
  const std::filesystem::path normal = p.lexically_normal();
  if (normal.empty() || normal == "." || normal == "./") escapes = true;
  if (escapes)
    throw invalid_input("output.directory", detail::quoted_text(directory),
                        "a relative path below the working directory (no leading '/', no '..', not '.')", hint);
  return p;
}

STORESEP_DECL staged_output::staged_output(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path d = fs::absolute(dir, ec).lexically_normal();
  if (ec || dir.empty()) throw output_location_error(dir.string() + ": not a usable path");
  if (!d.has_filename()) d = d.parent_path();  // "out/x/" names "out/x"
  if (d == d.root_path() || d.filename() == "..")
    throw output_location_error(dir.string() + ": not a directory the runner can replace files in");
  dir_ = d;
  if (fs::exists(d, ec) && !fs::is_directory(d, ec))
    throw output_location_error(d.string() + " exists and is not a directory");
  const fs::path parent = d.parent_path();
  fs::create_directories(parent, ec);
  if (ec) throw output_location_error("cannot create " + parent.string() + ": " + ec.message());
  if (fs::is_directory(d, ec) && ::access(d.c_str(), W_OK | X_OK) != 0)
    throw output_location_error(d.string() + " is not writable: " + std::generic_category().message(errno));
  staging_ = parent / (d.filename().string() + ".tmp-" + std::to_string(::getpid()));
  if (fs::exists(fs::symlink_status(staging_, ec)))
    throw output_location_error(staging_.string() +
                                " already exists (left by an earlier run that was killed?); remove it");
  if (!fs::create_directory(staging_, ec) || ec)
    throw output_location_error("cannot create " + staging_.string() + ": " +
                                (ec ? ec.message() : std::string("it already exists")));
  owned_ = true;
}

STORESEP_DECL void staged_output::publish(const std::vector<std::string>& files) {
  namespace fs = std::filesystem;
  try {
    for (const std::string& f : files) sync(file(f));
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(dir_, ec))) {
      fs::rename(staging_, dir_, ec);
      if (!ec) {
        owned_ = false;
        sync(dir_.parent_path());
        return;
      }
      fs::create_directory(dir_, ec);  // e.g. made meanwhile by someone else: go file by file
      if (ec && !fs::is_directory(dir_)) throw output_write_error("cannot create " + dir_.string() + ": " + ec.message());
    }
    for (const char* name : runner_file_names) {
      fs::remove(dir_ / name, ec);
      if (ec) throw output_write_error("cannot remove the earlier " + (dir_ / name).string() + ": " + ec.message());
    }
    std::vector<std::string> order;
    for (const std::string& f : files)
      if (f != "summary.json") order.push_back(f);
    for (const std::string& f : files)
      if (f == "summary.json") order.push_back(f);
    for (const std::string& f : order) {
      fs::rename(file(f), dir_ / f, ec);
      if (ec) throw output_write_error("cannot move " + file(f).string() + " to " + dir_.string() + ": " + ec.message());
    }
    sync(dir_);
    fs::remove(staging_, ec);  // empty now; a failure leaves an empty directory, harmless
    owned_ = false;
  } catch (const output_write_error& e) {
    owned_ = false;  // keep it: it holds the run's files
    throw output_write_error(std::string(e.what()) + "; the run's files are in " + staging_.string());
  }
}

STORESEP_DECL void staged_output::discard() noexcept {
  if (!owned_) return;
  std::error_code ec;
  std::filesystem::remove_all(staging_, ec);
  owned_ = false;
}

STORESEP_DECL void staged_output::sync(const std::filesystem::path& p) {
  const int fd = ::open(p.c_str(), O_RDONLY);
  if (fd < 0) throw output_write_error("cannot open " + p.string() + ": " + std::generic_category().message(errno));
  const int rc = ::fsync(fd);
  const int why = errno;
  ::close(fd);
  if (rc != 0) throw output_write_error("cannot flush " + p.string() + ": " + std::generic_category().message(why));
}

}  // namespace storesep::io::output
