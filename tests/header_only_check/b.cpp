// Second translation unit of storesep_header_only_check (see a.cpp).
#include "check_case.hpp"

namespace storesep::header_only_check {

double lift_coefficient_in_b() {
  return rectangular_wing_model().flowfield(airspeed, alpha).lift_coefficient();
}

Eigen::Vector3d velocity_below_wing_in_b() {
  return rectangular_wing_model().flowfield(airspeed, alpha).perturbation_velocity(Eigen::Vector3d(-0.5, 0.0, 1.0));
}

}  // namespace storesep::header_only_check
