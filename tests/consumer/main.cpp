// Builds against the installed storesep, in both forms (tests/consumer/CMakeLists.txt): drops a
// store for 0.1 s against the exact z = g t²/2, then reads a shipped case file. The compiled
// form also runs that case end to end with the library's registry of integrator x controller
// pairs (io/case_file/registry.hpp), as a user would without copying any example code; the
// header-only form only parses it (its registry would compile 47 simulators here).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <storesep/storesep.hpp>
#include <storesep/io/case_file/parse.hpp>
#if defined(STORESEP_SEPARATE_COMPILATION)
#  include <storesep/io/case_file/registry.hpp>
#  include <storesep/io/output/run_case.hpp>
#endif

int main() {
  using namespace storesep;
  using sim_t = simulator<default_policies<double>>;
  const auto store = mass_properties<double>::from_products(907.2, 27.12, 488.1, 488.1, 0, 0, 0);
  sim_t sim({.store = store, .step_controller = stepping::fixed_step<double>(1e-3)});
  run_options o;
  o.end_time = 0.1;
  const auto r = sim.run(rigid_body_state<double>{}, o);
  const double z_exact = 0.5 * units::standard_gravity * 0.1 * 0.1;
  std::printf("consumer: z(0.1 s) = %.9f m (exact %.9f)\n", r.state.p_WB_W.z(), z_exact);
  if (std::abs(r.state.p_WB_W.z() - z_exact) >= 1e-12) return 1;

  const io::case_file::case_spec c = io::case_file::parse_case_file(STORESEP_CONSUMER_CASE);
  std::printf("consumer: read case '%s'\n", c.name.c_str());
#if defined(STORESEP_SEPARATE_COMPILATION)
  io::output::run_request req;
  req.case_file = STORESEP_CONSUMER_CASE;
  req.out_dir = std::filesystem::temp_directory_path() / "storesep_consumer_out";
  req.quiet = true;
  std::ostringstream out, err;
  const int code = io::output::run_case(req, io::case_file::case_registry(), out, err);
  std::printf("consumer: ran it with the compiled registry: exit %d\n", code);
  if (code != io::output::ok) {
    std::cerr << err.str();
    return 1;
  }
#endif
  return 0;
}
