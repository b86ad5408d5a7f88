#pragma once
/// @file
/// Umbrella header: the engine and its light policies. Heavy or optional parts are included on
/// purpose: `integrators/odeint.hpp` (Boost.Odeint), the case-file reader and type-erased
/// policies in `io/` (nlohmann-json), the engineering aerodynamics (`aero/slender_body_aero.hpp`,
/// `aero/store/`, `aero/aircraft/`: slender-body store loads, vortex-lattice aircraft
/// flowfield) and the geometry they use (`geometry/`).

#include "storesep/version.hpp"

#include "storesep/core/error.hpp"
#include "storesep/core/frames.hpp"
#include "storesep/core/so3.hpp"
#include "storesep/core/state.hpp"
#include "storesep/core/units.hpp"

#include "storesep/dynamics/mass_properties.hpp"
#include "storesep/dynamics/rigid_body.hpp"
#include "storesep/environment/aircraft_motion.hpp"
#include "storesep/environment/flight_condition.hpp"
#include "storesep/environment/standard_atmosphere.hpp"

#include "storesep/aero/callable_coefficients.hpp"
#include "storesep/aero/captive_trajectory_mode.hpp"
#include "storesep/aero/coefficient_history.hpp"
#include "storesep/aero/constant_coefficients.hpp"
#include "storesep/aero/data_synthesis.hpp"
#include "storesep/aero/grid_table_aero.hpp"
#include "storesep/aero/no_aero.hpp"
#include "storesep/aero/rate_damping.hpp"
#include "storesep/aero/stability_derivatives.hpp"
#include "storesep/constraints/dof_hold.hpp"
#include "storesep/constraints/free_flight.hpp"
#include "storesep/ejectors/generic_store_ejector.hpp"
#include "storesep/ejectors/imposed_stroke.hpp"
#include "storesep/ejectors/initial_separation.hpp"
#include "storesep/ejectors/no_ejector.hpp"
#include "storesep/ejectors/piston_ejector.hpp"
#include "storesep/ejectors/prescribed_motion.hpp"
#include "storesep/loads/user_loads.hpp"

#include "storesep/integrators/adams_bashforth_moulton.hpp"
#include "storesep/integrators/explicit_runge_kutta.hpp"
#include "storesep/integrators/sixdof_split.hpp"
#include "storesep/stepping/angular_rate_limit.hpp"
#include "storesep/stepping/error_controlled.hpp"
#include "storesep/stepping/fixed_step.hpp"
#include "storesep/stepping/fuzzy_logic_controller.hpp"
#include "storesep/stepping/inverse_rate_law.hpp"

#include "storesep/core/euler_angles.hpp"
#include "storesep/analysis/observers.hpp"
#include "storesep/analysis/recorder.hpp"
#include "storesep/simulator.hpp"
