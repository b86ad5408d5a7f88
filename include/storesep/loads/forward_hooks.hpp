#pragma once
/// @file
/// The one place that forwards every optional hook (`core/policy_hooks.hpp`) and the
/// `reads_airflow` trait from a policy to the policy it holds: decorators (rate damping, the
/// captive-trajectory correction) and the io layer's erased holders derive from it.
///
///   template <class Scalar, class Model>
///   class my_decorator : public forward_hooks<my_decorator<Scalar, Model>, Scalar> {
///    public:
///     const Model& inner() const;  Model& inner();   // what the hooks go to
///   };
///
/// `Derived::inner()` gives the held policy. Each hook calls `hooks::<hook>(inner(), ...)`, so
/// the held policy's hooks are checked (a misspelt one does not compile) and absent ones cost
/// nothing. The trait is forwarded as `bool reads_airflow() const` (`hooks::reads_airflow(p)`):
/// the held policy's static trait, or an erased holder's run-time one. A decorator that reads
/// the airflow itself hides it with `static constexpr bool reads_airflow = true;`.
///
/// `Base`: an interface whose pure virtual hooks these definitions implement (the erased
/// policies' `erased_hooks<S>`, io/erased_policy.hpp); empty for decorators.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "storesep/core/policy_hooks.hpp"
#include "storesep/core/restart_archive.hpp"
#include "storesep/core/state.hpp"
#include "storesep/loads/run_context.hpp"

namespace storesep {

namespace detail {
struct no_hook_interface {};
}  // namespace detail

template <class Derived, class Scalar, class Base = detail::no_hook_interface>
class forward_hooks : public Base {
 public:
  void initialise(const run_context<Scalar>& ctx) { hooks::initialise(held(), ctx); }
  void adjust_initial_state(rigid_body_state<Scalar>& x) { hooks::adjust_initial_state(held(), x); }
  std::vector<std::string> validity_warnings(const run_context<Scalar>& ctx) const {
    return hooks::validity_warnings(held(), ctx);
  }
  void on_step_accepted(const Scalar& t, const rigid_body_state<Scalar>& x) {
    hooks::on_step_accepted(held(), t, x);
  }
  std::size_t event_count() const { return hooks::event_count(held()); }
  std::string_view event_name(std::size_t i) const { return hooks::event_name(held(), i); }
  Scalar event_function(std::size_t i, const Scalar& t, const rigid_body_state<Scalar>& x) const {
    return hooks::event_function(held(), i, t, x);
  }
  void on_event(std::size_t i, const Scalar& t, rigid_body_state<Scalar>& x) {
    hooks::on_event(held(), i, t, x);
  }
  void serialize_state(io::restart_archive& ar) { hooks::serialize_state(held(), ar); }
  bool reads_airflow() const { return hooks::reads_airflow(held()); }

 private:
  decltype(auto) held() { return static_cast<Derived&>(*this).inner(); }
  decltype(auto) held() const { return static_cast<const Derived&>(*this).inner(); }
};

}  // namespace storesep
