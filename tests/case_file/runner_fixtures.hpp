#pragma once
// Shared fixtures of the runner tests (io/output/run_case.hpp): the compiled registry (the
// cases run classic_rk4 x fixed), a run in this process, a run in a child process (fork) that the
// test can signal or limit, and reading the output files back.

#include <catch2/catch.hpp>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "case_fixtures.hpp"
#include "storesep/io/case_file/registry.hpp"
#include "storesep/io/output/run_case.hpp"

namespace storesep::test {

/// The registry the runs use: the library's compiled one (io/case_file/registry.hpp, built once in
/// storesep::compiled), which holds classic_rk4 x fixed, the pair of the cases run here.
inline const io::case_file::policy_registry& rk4_fixed_registry() { return io::case_file::case_registry(); }

struct run_outcome {
  int code;
  std::string out, err;
};

/// Runs a case file in this process; `out_dir` empty: the case's own output.directory.
inline run_outcome run_in_process(const std::filesystem::path& file, const std::optional<std::filesystem::path>& out_dir,
                                  const io::case_file::policy_registry& reg = rk4_fixed_registry()) {
  io::output::run_request req;
  req.case_file = file;
  req.out_dir = out_dir;
  req.quiet = true;
  std::ostringstream out, err;
  const int code = io::output::run_case(req, reg, out, err);
  return {code, out.str(), err.str()};
}

/// A run of a case file in a child process: `prepare` runs in the child first (limits,
/// signal dispositions); the child's stderr text goes to `err_file`.
class child_run {
 public:
  child_run(const std::filesystem::path& file, const std::filesystem::path& out_dir,
            const std::filesystem::path& err_file, const std::function<void()>& prepare = {}) {
    pid_ = ::fork();
    REQUIRE(pid_ >= 0);
    if (pid_ == 0) {
      if (prepare) prepare();
      io::output::run_request req;
      req.case_file = file;
      req.out_dir = out_dir;
      req.quiet = true;
      std::ostringstream out, err;
      int code = io::output::internal_error;
      try {
        code = io::output::run_case(req, rk4_fixed_registry(), out, err);
      } catch (const std::exception& e) {
        err << "exception: " << e.what() << "\n";
      }
      {
        std::ofstream(err_file) << err.str();
      }
      ::_exit(code);  // no Catch2 teardown in the child
    }
  }
  ~child_run() {
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  child_run(const child_run&) = delete;
  child_run& operator=(const child_run&) = delete;

  pid_t pid() const { return pid_; }
  void signal(int sig) const { ::kill(pid_, sig); }
  /// The exit code (128 + the signal when a signal ended it).
  int wait() {
    int status = 0;
    ::waitpid(pid_, &status, 0);
    reaped_ = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
};

inline std::vector<std::string> lines_of(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

inline std::string text_of(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

inline nlohmann::json json_of(const std::filesystem::path& p) {
  nlohmann::json j;
  std::ifstream(p) >> j;
  return j;
}

/// The data rows of an output CSV (after its header row, which starts with "t,"), each split
/// into numbers; a cell that is not a whole number fails the test.
inline std::vector<std::vector<double>> csv_rows(const std::filesystem::path& p) {
  const std::vector<std::string> lines = lines_of(p);
  std::vector<std::vector<double>> rows;
  bool header_seen = false;
  for (const std::string& l : lines) {
    if (!header_seen) {
      header_seen = l.rfind("t,", 0) == 0;
      continue;
    }
    std::vector<double> row;
    std::istringstream in(l);
    for (std::string cell; std::getline(in, cell, ',');) {
      std::size_t used = 0;
      double v = 0;
      try {
        v = std::stod(cell, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      INFO("cell \"" << cell << "\" of line \"" << l << "\" in " << p.string());
      REQUIRE((!cell.empty() && used == cell.size()));
      row.push_back(v);
    }
    rows.push_back(row);
  }
  INFO(p.string());
  REQUIRE(header_seen);
  return rows;
}

}  // namespace storesep::test
