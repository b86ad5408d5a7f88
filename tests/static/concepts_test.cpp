// The policy concepts, proved at compile time (STYLE section 2, "prove the messages"): every
// shipped policy satisfies its concept; a type with the right members but no `policy_kind` does
// not; a type with the tag but a wrong signature does not, and the failing piece is the named
// sub-concept a mandate's sentence reports. STATIC_REQUIRE is a static_assert that Catch also
// counts as an assertion.
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <catch2/catch.hpp>
#include <type_traits>

#include "storesep/aero/callable_coefficients.hpp"
#include "storesep/aero/concepts.hpp"
#include "storesep/aero/constant_coefficients.hpp"
#include "storesep/aero/no_aero.hpp"
#include "storesep/aero/rate_damping.hpp"
#include "storesep/constraints/concepts.hpp"
#include "storesep/constraints/dof_hold.hpp"
#include "storesep/constraints/free_flight.hpp"
#include "storesep/core/frames.hpp"
#include "storesep/ejectors/concepts.hpp"
#include "storesep/ejectors/no_ejector.hpp"
#include "storesep/integrators/adams_bashforth_moulton.hpp"
#include "storesep/integrators/concepts.hpp"
#include "storesep/integrators/explicit_runge_kutta.hpp"
#include "storesep/integrators/sixdof_split.hpp"
#include "storesep/loads/concepts.hpp"
#include "storesep/loads/user_loads.hpp"
#include "storesep/simulator/policies.hpp"
#include "storesep/stepping/angular_rate_limit.hpp"
#include "storesep/stepping/concepts.hpp"
#include "storesep/stepping/error_controlled.hpp"
#include "storesep/stepping/fixed_step.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using S = double;

namespace {

// ---- look-alikes: right members, no policy_kind ---------------------------------------------
struct untagged_integrator {
  static constexpr int order = 4;
  static constexpr bool has_error_estimate = false;
  template <class System>
  step_outcome<S> step(System&, const rigid_body_state<S>&, const S&, const S&) { return {}; }
  void reset() {}
};
struct untagged_controller {
  S initial_step(const controller_start<S>&) const { return 1e-3; }
  step_decision<S> decide(const step_attempt<S>&) const { return {}; }
};
struct untagged_aero {
  aero_coefficients<S> coefficients(const load_query<S>&) const { return {}; }
  reference_geometry<S> reference() const { return {}; }
};
struct untagged_ejector {
  body_wrench<S> wrench(const load_query<S>&) const { return {}; }
};
struct untagged_constraint {
  void apply(const S&, const rigid_body_state<S>&, state_rate<S>&) const {}
};
struct untagged_loads {
  body_wrench<S> wrench(const load_query<S>&) const { return {}; }
};
/// A tag of the wrong kind: an aero model declaring itself an ejector.
struct mistagged_aero : untagged_aero {
  using policy_kind = ejector_tag;
};

// ---- tagged, wrong signatures ---------------------------------------------------------------
struct integrator_without_order {  // no `has_error_estimate`
  using policy_kind = integrator_tag;
  static constexpr int order = 4;
  template <class System>
  step_outcome<S> step(System&, const rigid_body_state<S>&, const S&, const S&) { return {}; }
  void reset() {}
};
struct integrator_returning_state {  // step returns the state, not a step_outcome
  using policy_kind = integrator_tag;
  static constexpr int order = 4;
  static constexpr bool has_error_estimate = false;
  template <class System>
  rigid_body_state<S> step(System&, const rigid_body_state<S>&, const S&, const S&) { return {}; }
  void reset() {}
};
struct integrator_without_reset {
  using policy_kind = integrator_tag;
  static constexpr int order = 4;
  static constexpr bool has_error_estimate = false;
  template <class System>
  step_outcome<S> step(System&, const rigid_body_state<S>&, const S&, const S&) { return {}; }
};
struct controller_deciding_bool {  // decide returns bool
  using policy_kind = time_step_controller_tag;
  S initial_step(const controller_start<S>&) const { return 1e-3; }
  bool decide(const step_attempt<S>&) const { return true; }
};
struct controller_without_initial_step {
  using policy_kind = time_step_controller_tag;
  step_decision<S> decide(const step_attempt<S>&) const { return {}; }
};
struct aero_returning_wrench {  // forces instead of coefficients
  using policy_kind = aero_model_tag;
  body_wrench<S> coefficients(const load_query<S>&) const { return {}; }
  reference_geometry<S> reference() const { return {}; }
};
struct aero_taking_state {  // takes the state instead of the query
  using policy_kind = aero_model_tag;
  aero_coefficients<S> coefficients(const rigid_body_state<S>&) const { return {}; }
  reference_geometry<S> reference() const { return {}; }
};
struct aero_without_reference {
  using policy_kind = aero_model_tag;
  aero_coefficients<S> coefficients(const load_query<S>&) const { return {}; }
};
struct ejector_non_const {  // wrench must be callable on a const ejector (trial stages)
  using policy_kind = ejector_tag;
  body_wrench<S> wrench(const load_query<S>&) { return {}; }
};
struct ejector_returning_force {
  using policy_kind = ejector_tag;
  vec3<S> wrench(const load_query<S>&) const { return vec3<S>::Zero(); }
};
struct constraint_on_state {  // masks the state instead of the rate
  using policy_kind = constraint_tag;
  void apply(const S&, rigid_body_state<S>&) const {}
};
struct loads_returning_force {
  using policy_kind = load_source_tag;
  vec3<S> wrench(const load_query<S>&) const { return vec3<S>::Zero(); }
};

auto query_lambda = [](const load_query<S>&) { return body_wrench<S>{}; };
auto time_state_lambda = [](S, const rigid_body_state<S>&) { return body_wrench<S>{}; };
auto coefficient_lambda = [](const load_query<S>&) { return aero_coefficients<S>{}; };

}  // namespace

TEST_CASE("Every shipped policy satisfies its concept", "[static][concepts]") {
  // Integrators (integrators/concepts.hpp)
  STATIC_REQUIRE(Integrator<integrators::classic_rk4<S>, S>);
  STATIC_REQUIRE(Integrator<integrators::three_quarter_rk2<S>, S>);
  STATIC_REQUIRE(Integrator<integrators::lie_rk4<S>, S>);
  STATIC_REQUIRE(Integrator<integrators::dormand_prince54<S>, S>);
  STATIC_REQUIRE(Integrator<integrators::lie_dormand_prince54<S>, S>);
  STATIC_REQUIRE(Integrator<integrators::sixdof_split<S>, S>);
  STATIC_REQUIRE(Integrator<integrators::adams_bashforth_moulton4<S>, S>);
  STATIC_REQUIRE(ErrorEstimatingIntegrator<integrators::dormand_prince54<S>, S>);
  STATIC_REQUIRE(ErrorEstimatingIntegrator<integrators::lie_dormand_prince54<S>, S>);
  STATIC_REQUIRE_FALSE(ErrorEstimatingIntegrator<integrators::classic_rk4<S>, S>);
  STATIC_REQUIRE_FALSE(ErrorEstimatingIntegrator<integrators::adams_bashforth_moulton4<S>, S>);
  // Time-step controllers (stepping/concepts.hpp)
  STATIC_REQUIRE(TimeStepController<stepping::fixed_step<S>, S>);
  STATIC_REQUIRE(TimeStepController<stepping::error_controlled<S>, S>);
  STATIC_REQUIRE(TimeStepController<stepping::angular_rate_limit<S>, S>);
  // Aero models (aero/concepts.hpp)
  STATIC_REQUIRE(AeroModel<aero::no_aero<S>, S>);
  STATIC_REQUIRE(AeroModel<aero::constant_coefficients<S>, S>);
  STATIC_REQUIRE(AeroModel<aero::callable_coefficients<S, decltype(coefficient_lambda)>, S>);
  STATIC_REQUIRE(AeroModel<aero::with_rate_damping<S, aero::constant_coefficients<S>>, S>);
  // Ejectors, constraints, load sources
  STATIC_REQUIRE(Ejector<ejectors::no_ejector<S>, S>);
  STATIC_REQUIRE(Constraint<constraints::free_flight<S>, S>);
  STATIC_REQUIRE(Constraint<constraints::dof_hold<S>, S>);
  STATIC_REQUIRE(LoadSource<loads::no_user_loads<S>, S>);
  STATIC_REQUIRE(LoadSource<loads::user_loads<S, decltype(query_lambda)>, S>);
  STATIC_REQUIRE(LoadSource<loads::user_loads<S, decltype(time_state_lambda)>, S>);
  // The default policy set passes every mandate.
  STATIC_REQUIRE(detail::policy_mandates<default_policies<S>>::ok);
}

TEST_CASE("Policies are generic in the scalar: they satisfy their concepts for dual numbers",
          "[static][concepts][autodiff]") {
  using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;
  STATIC_REQUIRE(Scalar<AD>);
  STATIC_REQUIRE(Scalar<double>);
  STATIC_REQUIRE(Scalar<float>);
  STATIC_REQUIRE_FALSE(Scalar<int>);
  STATIC_REQUIRE(Integrator<integrators::lie_rk4<AD>, AD>);
  STATIC_REQUIRE(Integrator<integrators::adams_bashforth_moulton4<AD>, AD>);
  STATIC_REQUIRE(TimeStepController<stepping::fixed_step<AD>, AD>);
  STATIC_REQUIRE(AeroModel<aero::constant_coefficients<AD>, AD>);
  STATIC_REQUIRE(Ejector<ejectors::no_ejector<AD>, AD>);
  STATIC_REQUIRE(Constraint<constraints::dof_hold<AD>, AD>);
  // A policy for double is not one for dual numbers: the signatures name the scalar.
  STATIC_REQUIRE_FALSE(AeroModel<aero::constant_coefficients<double>, AD>);
}

TEST_CASE("A type with the right members but no policy_kind satisfies no concept",
          "[static][concepts]") {
  STATIC_REQUIRE_FALSE(Integrator<untagged_integrator, S>);
  STATIC_REQUIRE_FALSE(DeclaredIntegrator<untagged_integrator>);
  STATIC_REQUIRE(StatesItsOrder<untagged_integrator>);  // everything but the tag is there
  STATIC_REQUIRE(StepsRigidBody<untagged_integrator, S>);

  STATIC_REQUIRE_FALSE(TimeStepController<untagged_controller, S>);
  STATIC_REQUIRE(ProposesAndJudgesSteps<untagged_controller, S>);

  STATIC_REQUIRE_FALSE(AeroModel<untagged_aero, S>);
  STATIC_REQUIRE(ReturnsAeroCoefficients<untagged_aero, S>);
  STATIC_REQUIRE(HasReferenceGeometry<untagged_aero, S>);

  STATIC_REQUIRE_FALSE(Ejector<untagged_ejector, S>);
  STATIC_REQUIRE(ReturnsEjectorWrench<untagged_ejector, S>);
  STATIC_REQUIRE_FALSE(Constraint<untagged_constraint, S>);
  STATIC_REQUIRE_FALSE(LoadSource<untagged_loads, S>);

  // The tag must be of the right kind: an aero model tagged as an ejector is neither.
  STATIC_REQUIRE_FALSE(AeroModel<mistagged_aero, S>);
  STATIC_REQUIRE_FALSE(Ejector<mistagged_aero, S>);
  // And one kind is not another: an aero model is not an ejector or a load source, a load
  // source not an ejector (their wrench() has the same shape).
  STATIC_REQUIRE_FALSE(Ejector<aero::constant_coefficients<S>, S>);
  STATIC_REQUIRE_FALSE(Ejector<loads::no_user_loads<S>, S>);
  STATIC_REQUIRE_FALSE(LoadSource<ejectors::no_ejector<S>, S>);
  STATIC_REQUIRE_FALSE(Integrator<stepping::fixed_step<S>, S>);
}

TEST_CASE("DeclaresPolicyKind checks the tag exactly", "[static][concepts]") {
  STATIC_REQUIRE(DeclaresPolicyKind<aero::no_aero<S>, aero_model_tag>);
  STATIC_REQUIRE_FALSE(DeclaresPolicyKind<aero::no_aero<S>, ejector_tag>);
  STATIC_REQUIRE_FALSE(DeclaresPolicyKind<untagged_aero, aero_model_tag>);
  STATIC_REQUIRE(DeclaresPolicyKind<mistagged_aero, ejector_tag>);
  STATIC_REQUIRE_FALSE(DeclaresPolicyKind<int, aero_model_tag>);
  STATIC_REQUIRE(DeclaresPolicyKind<integrators::classic_rk4<S>, integrator_tag>);
  STATIC_REQUIRE(DeclaresPolicyKind<stepping::fixed_step<S>, time_step_controller_tag>);
  STATIC_REQUIRE(DeclaresPolicyKind<constraints::free_flight<S>, constraint_tag>);
  STATIC_REQUIRE(DeclaresPolicyKind<loads::no_user_loads<S>, load_source_tag>);
}

TEST_CASE("A tagged type with a wrong signature fails exactly the sub-concept that names it",
          "[static][concepts]") {
  // Integrators
  STATIC_REQUIRE(DeclaredIntegrator<integrator_without_order>);
  STATIC_REQUIRE_FALSE(StatesItsOrder<integrator_without_order>);
  STATIC_REQUIRE_FALSE(Integrator<integrator_without_order, S>);
  STATIC_REQUIRE(StatesItsOrder<integrator_returning_state>);
  STATIC_REQUIRE_FALSE(StepsRigidBody<integrator_returning_state, S>);
  STATIC_REQUIRE_FALSE(Integrator<integrator_returning_state, S>);
  STATIC_REQUIRE_FALSE(StepsRigidBody<integrator_without_reset, S>);
  STATIC_REQUIRE_FALSE(Integrator<integrator_without_reset, S>);
  // Controllers
  STATIC_REQUIRE(DeclaredTimeStepController<controller_deciding_bool>);
  STATIC_REQUIRE_FALSE(ProposesAndJudgesSteps<controller_deciding_bool, S>);
  STATIC_REQUIRE_FALSE(TimeStepController<controller_deciding_bool, S>);
  STATIC_REQUIRE_FALSE(TimeStepController<controller_without_initial_step, S>);
  // Aero models
  STATIC_REQUIRE(DeclaredAeroModel<aero_returning_wrench>);
  STATIC_REQUIRE_FALSE(ReturnsAeroCoefficients<aero_returning_wrench, S>);
  STATIC_REQUIRE_FALSE(AeroModel<aero_returning_wrench, S>);
  STATIC_REQUIRE_FALSE(ReturnsAeroCoefficients<aero_taking_state, S>);
  STATIC_REQUIRE_FALSE(AeroModel<aero_taking_state, S>);
  STATIC_REQUIRE(ReturnsAeroCoefficients<aero_without_reference, S>);
  STATIC_REQUIRE_FALSE(HasReferenceGeometry<aero_without_reference, S>);
  STATIC_REQUIRE_FALSE(AeroModel<aero_without_reference, S>);
  // Ejectors
  STATIC_REQUIRE(DeclaredEjector<ejector_non_const>);
  STATIC_REQUIRE_FALSE(ReturnsEjectorWrench<ejector_non_const, S>);
  STATIC_REQUIRE_FALSE(Ejector<ejector_non_const, S>);
  STATIC_REQUIRE_FALSE(Ejector<ejector_returning_force, S>);
  // Constraints and load sources
  STATIC_REQUIRE_FALSE(Constraint<constraint_on_state, S>);
  STATIC_REQUIRE_FALSE(LoadSource<loads_returning_force, S>);
}

TEST_CASE("The controller/integrator pairing mandates read the optional traits",
          "[static][concepts][mandates]") {
  // error_controlled needs an error estimate; the others do not care.
  STATIC_REQUIRE(detail::controller_requires_error_estimate<stepping::error_controlled<S>>());
  STATIC_REQUIRE_FALSE(detail::controller_requires_error_estimate<stepping::fixed_step<S>>());
  STATIC_REQUIRE_FALSE(detail::controller_requires_error_estimate<stepping::angular_rate_limit<S>>());
  STATIC_REQUIRE(detail::integrator_has_error_estimate<integrators::dormand_prince54<S>>());
  STATIC_REQUIRE_FALSE(detail::integrator_has_error_estimate<integrators::classic_rk4<S>>());
  STATIC_REQUIRE_FALSE(detail::integrator_has_error_estimate<untagged_controller>());  // absent: false
  STATIC_REQUIRE_FALSE(SelfControlled<integrators::lie_rk4<S>>);  // a stepper: a controller judges it
  STATIC_REQUIRE_FALSE(detail::controller_needs_loads<stepping::fixed_step<S>>());
}

namespace {
template <class A, class B>
concept Multipliable = requires(const A& a, const B& b) { a * b; };
template <class A, class B>
concept Addable = requires(const A& a, const B& b) { a + b; };
template <class V>
concept Reportable = requires(const V& v) { storesep::frames::to_reporting(v); };
}  // namespace

TEST_CASE("Typed frames: rotations compose and vectors add only when the frames match",
          "[static][frames]") {
  using namespace storesep::frames;
  using R_WB = rotation<inertial, body, S>;
  using R_B_CB = rotation<body, cfd_body, S>;
  using R_G_W = rotation<global_grid, inertial, S>;
  STATIC_REQUIRE(Multipliable<R_WB, R_B_CB>);  // W←B after B←CB: W←CB
  STATIC_REQUIRE(std::is_same_v<decltype(R_WB{} * R_B_CB{}), rotation<inertial, cfd_body, S>>);
  STATIC_REQUIRE(Multipliable<R_G_W, R_WB>);
  STATIC_REQUIRE_FALSE(Multipliable<R_B_CB, R_WB>);  // takes CFD Body, given a rotation to W
  STATIC_REQUIRE_FALSE(Multipliable<R_WB, R_G_W>);   // takes body, given a grid rotation
  STATIC_REQUIRE(std::is_same_v<decltype(R_WB{} * vector_in<body, S>{}), vector_in<inertial, S>>);
  // Applying a rotation to a vector of the wrong frame is declared (so that its static_assert
  // can speak, see tests/compile_fail/frame_mismatch.cpp) but returns void: it cannot be used.
  STATIC_REQUIRE(std::is_void_v<decltype(R_WB{} * vector_in<cfd_body, S>{})>);
  STATIC_REQUIRE(Addable<vector_in<body, S>, vector_in<body, S>>);
  STATIC_REQUIRE_FALSE(Addable<vector_in<body, S>, vector_in<cfd_body, S>>);
  STATIC_REQUIRE(Addable<point_in<body, S>, vector_in<body, S>>);
  STATIC_REQUIRE_FALSE(Addable<point_in<body, S>, vector_in<inertial, S>>);
  STATIC_REQUIRE_FALSE(Addable<point_in<body, S>, point_in<body, S>>);  // points do not add
  STATIC_REQUIRE(std::is_same_v<decltype(point_in<body, S>{} - point_in<body, S>{}), vector_in<body, S>>);
  STATIC_REQUIRE(Multipliable<transform<inertial, body, S>, point_in<body, S>>);
  STATIC_REQUIRE_FALSE(Multipliable<transform<inertial, body, S>, point_in<cfd_body, S>>);
  // The reporting axes are a reflection: there is no rotation to them, only to_reporting.
  STATIC_REQUIRE(std::is_same_v<decltype(to_reporting(vector_in<flight, S>{})), vector_in<reporting, S>>);
  STATIC_REQUIRE(Reportable<vector_in<flight, S>>);
  STATIC_REQUIRE_FALSE(Reportable<vector_in<inertial, S>>);
}

}  // namespace STORESEP_UNITY_ID
