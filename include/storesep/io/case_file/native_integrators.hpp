#pragma once
/// @file
/// The native integrators under their case-file names (policy_names.hpp), as the list
/// `add_legal_pairs` (run_with.hpp) takes: the registry's native rows (registry.hpp).

#include <tuple>

#include "storesep/integrators/adams_bashforth_moulton.hpp"
#include "storesep/integrators/explicit_runge_kutta.hpp"
#include "storesep/integrators/sixdof_split.hpp"
#include "storesep/io/case_file/run_with.hpp"

namespace storesep::io::case_file {

inline auto native_integrators() {
  using namespace integrators;
  return std::tuple{named_integrator<classic_rk4<double>>{"classic_rk4"},
                    named_integrator<three_quarter_rk2<double>>{"three_quarter_rk2"},
                    named_integrator<lie_rk4<double>>{"lie_rk4"},
                    named_integrator<dormand_prince54<double>>{"dormand_prince54"},
                    named_integrator<lie_dormand_prince54<double>>{"lie_dormand_prince54"},
                    named_integrator<sixdof_split<double>>{"sixdof_split"},
                    named_integrator<adams_bashforth_moulton4<double>>{"adams_bashforth_moulton4"}};
}

}  // namespace storesep::io::case_file
