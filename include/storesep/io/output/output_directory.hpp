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

#include "storesep/core/config.hpp"
#include "storesep/core/error.hpp"
#include "storesep/io/output/csv_comments.hpp"

namespace storesep::io::output {

/// The file names the runner writes into an output directory, or plot.sh adds to it: the only
/// names it ever removes there. summary.json first (it is removed first and put back last).
inline constexpr std::array<const char*, 7> runner_file_names{
    "summary.json", "trajectory.csv", "loads.csv", "case_resolved.json",
    "trajectory.png", "velocities.png", "loads.png"};

/// The output directory a case asks for, checked as the file comment says.
/// @param name       the case's `name`
/// @param directory  its `output.directory` (the default is "out/" + name)
/// @throws invalid_input naming "name" or "output.directory".
STORESEP_DECL std::filesystem::path case_output_directory(const std::string& name, const std::string& directory);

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
  explicit staged_output(const std::filesystem::path& dir);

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
  void publish(const std::vector<std::string>& files);

  /// Removes the staging directory and what is in it (nothing is published).
  void discard() noexcept;

 private:
  /// Flushes a file (or directory) to disk.
  static void sync(const std::filesystem::path& p);

  std::filesystem::path dir_, staging_;
  bool owned_ = false;
};

}  // namespace storesep::io::output

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/io/output/impl/output_directory.ipp"
#endif
