#pragma once
/// @file
/// Where the case runner writes, and how it replaces an earlier run's files.
///
/// Location. A case's `output.directory` (default `out/<name>`) must be a relative path below
/// the working directory: no root, no `..` component, not `.` itself, no control characters;
/// and when it is the default `out/<name>`, the name must be one path component (no `/` or
/// `\`, not `.` or `..`), so a case name never creates or escapes directories. A directory
/// elsewhere is given on the command line (`--out DIR`), which is taken as written. The check is
/// lexical: a symbolic link inside the working directory is followed, as the user set it up.
///
/// Replacement protocol (`staged_output`), so that a run killed, failed or interrupted never
/// leaves new files mixed with stale ones, nor a summary beside files it does not describe:
///  1. before the run: DIR's parent is created and the staging directory `DIR.tmp-<pid>` made
///     beside DIR (same parent, so same filesystem and `rename` is atomic); that it cannot be
///     made (unwritable parent, a file in the way, DIR not a writable directory) is an
///     `output_location_error`, reported before any work;
///  2. the run writes all its files into the staging directory (the CSV rows as it goes);
///  3. publish: each file is flushed to disk (fsync); when DIR does not exist the staging
///     directory is renamed to DIR (one atomic step); otherwise `summary.json` is removed from
///     DIR first, then the runner's other file names (`runner_file_names`: trajectory.csv,
///     loads.csv, case_resolved.json and the PNGs of scripts/plot.sh) and nothing else, then
///     each new file is renamed in, `summary.json` last, and the empty staging directory is
///     removed. So a `summary.json` in DIR always describes the files beside it, and a DIR
///     without one holds no complete run;
///  4. a run that does not publish (a write error, an exception) removes its staging directory:
///     DIR stays as the previous run left it. A process killed outright (SIGKILL, a second
///     SIGINT) leaves `DIR.tmp-<pid>` behind and DIR untouched; a staging directory of that name
///     found at the start is not removed (it is not this process's) but reported.

#include <array>
#include <cerrno>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include "storesep/core/error.hpp"
#include "storesep/io/output/csv_comments.hpp"

namespace storesep::io::output {

/// The file names the runner writes into an output directory, or plot.sh adds to it: the only
/// names it ever removes there. summary.json first (it is removed first and put back last).
inline constexpr std::array<const char*, 7> runner_file_names{
    "summary.json", "trajectory.csv", "loads.csv", "case_resolved.json",
    "trajectory.png", "velocities.png", "loads.png"};

namespace detail {
inline bool has_control_character(const std::string& s) {
  for (const char ch : s)
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) return true;
  return false;
}
/// `s` in double quotes (piecewise: GCC 12's -Wrestrict misfires on "\"" + std::string&&).
inline std::string quoted_text(const std::string& s) {
  std::string q = "\"";
  q += comment_safe(s);
  q += '"';
  return q;
}
}  // namespace detail

/// The output directory a case asks for, checked as the file comment says.
/// @param name       the case's `name`
/// @param directory  its `output.directory` (the default is "out/" + name)
/// @throws invalid_input naming "name" or "output.directory".
inline std::filesystem::path case_output_directory(const std::string& name, const std::string& directory) {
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

/// The output location cannot be used (the path and why).
class output_location_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writing or publishing the output failed.
class output_write_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A staging directory beside the output directory, published into it at the end (the
/// protocol of the file comment).
class staged_output {
 public:
  /// Creates DIR's parent and the staging directory `DIR.tmp-<pid>`.
  /// @throws output_location_error (the path and the reason) when either cannot be made, or
  ///         DIR exists and is not a writable directory.
  explicit staged_output(const std::filesystem::path& dir) {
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

  ~staged_output() { discard(); }
  staged_output(const staged_output&) = delete;
  staged_output& operator=(const staged_output&) = delete;

  /// The output directory (absolute).
  const std::filesystem::path& directory() const { return dir_; }
  /// The staging directory (absolute).
  const std::filesystem::path& staging() const { return staging_; }
  /// A file in the staging directory.
  std::filesystem::path file(const std::string& name) const { return staging_ / name; }

  /// Moves `files` (names in the staging directory; "summary.json" goes last) into the output
  /// directory, as step 3 of the protocol.
  /// @throws output_write_error; the staging directory is then kept (its path in the message).
  void publish(const std::vector<std::string>& files) {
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

  /// Removes the staging directory and what is in it (nothing is published).
  void discard() noexcept {
    if (!owned_) return;
    std::error_code ec;
    std::filesystem::remove_all(staging_, ec);
    owned_ = false;
  }

 private:
  /// Flushes a file (or directory) to disk.
  static void sync(const std::filesystem::path& p) {
    const int fd = ::open(p.c_str(), O_RDONLY);
    if (fd < 0) throw output_write_error("cannot open " + p.string() + ": " + std::generic_category().message(errno));
    const int rc = ::fsync(fd);
    const int why = errno;
    ::close(fd);
    if (rc != 0) throw output_write_error("cannot flush " + p.string() + ": " + std::generic_category().message(why));
  }

  std::filesystem::path dir_, staging_;
  bool owned_ = false;
};

}  // namespace storesep::io::output
