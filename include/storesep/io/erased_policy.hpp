#pragma once
/// @file
/// Type erasure for the io layer: the case-file runner chooses an aero model and an ejector at
/// run time, and would otherwise need a compiled simulator for every combination. `any_aero_model`
/// and `any_ejector` hold any policy of their kind behind one virtual call per use and forward
/// every optional hook (`core/policy_hooks.hpp`), the held model's workspace, and `reads_airflow`
/// as a run-time property of what they hold (`loads/forward_hooks.hpp`): a case without aero
/// skips the airflow in every derivative call, as a compiled one does. Library code and hot
/// loops use the concrete policies; these wrappers are for programs that read their
/// configuration (STYLE section 6: runtime polymorphism only at the io layer). Value
/// semantics: copies clone the policy.

#include <any>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "storesep/aero/concepts.hpp"
#include "storesep/core/policy_hooks.hpp"
#include "storesep/ejectors/concepts.hpp"
#include "storesep/core/restart_archive.hpp"
#include "storesep/loads/forward_hooks.hpp"
#include "storesep/loads/run_context.hpp"

namespace storesep::io {

namespace detail {

/// The optional hooks and the `reads_airflow` trait every erased policy forwards, as virtuals
/// that `forward_hooks` (loads/forward_hooks.hpp) implements for the held policy.
template <class Scalar>
struct erased_hooks {
  virtual ~erased_hooks() = default;
  virtual void initialise(const run_context<Scalar>& ctx) = 0;
  virtual void adjust_initial_state(rigid_body_state<Scalar>& x) = 0;
  virtual std::vector<std::string> validity_warnings(const run_context<Scalar>& ctx) const = 0;
  virtual void on_step_accepted(const Scalar& t, const rigid_body_state<Scalar>& x) = 0;
  virtual std::size_t event_count() const = 0;
  virtual std::string_view event_name(std::size_t i) const = 0;
  virtual Scalar event_function(std::size_t i, const Scalar& t, const rigid_body_state<Scalar>& x) const = 0;
  virtual void on_event(std::size_t i, const Scalar& t, rigid_body_state<Scalar>& x) = 0;
  virtual void serialize_state(restart_archive& ar) = 0;
  virtual bool reads_airflow() const = 0;
};

/// Implements `erased_hooks` (declared in `Interface`) for a concrete policy `P`.
template <class Scalar, class Interface, class P>
struct hooks_model : forward_hooks<hooks_model<Scalar, Interface, P>, Scalar, Interface> {
  explicit hooks_model(P p) : policy(std::move(p)) {}
  P& inner() { return policy; }
  const P& inner() const { return policy; }
  P policy;
};

/// Shared value-semantics shell: owns an `Interface` and forwards the hooks to it.
template <class Scalar, class Interface>
class erased_holder : public forward_hooks<erased_holder<Scalar, Interface>, Scalar> {
 public:
  erased_holder() = default;
  erased_holder(const erased_holder& o) : impl_(o.impl_ ? o.impl_->clone() : nullptr) {}
  erased_holder(erased_holder&&) noexcept = default;
  erased_holder& operator=(const erased_holder& o) {
    if (this != &o) impl_ = o.impl_ ? o.impl_->clone() : nullptr;
    return *this;
  }
  erased_holder& operator=(erased_holder&&) noexcept = default;

  bool has_value() const { return impl_ != nullptr; }

 protected:
  explicit erased_holder(std::unique_ptr<Interface> impl) : impl_(std::move(impl)) {}
  std::unique_ptr<Interface> impl_;

 private:
  friend class forward_hooks<erased_holder<Scalar, Interface>, Scalar>;
  Interface& inner() { return *impl_; }
  const Interface& inner() const { return *impl_; }
};

template <class Scalar>
struct aero_interface : erased_hooks<Scalar> {
  virtual std::unique_ptr<aero_interface> clone() const = 0;
  virtual aero_coefficients<Scalar> coefficients(const load_query<Scalar>& q) const = 0;
  virtual aero_coefficients<Scalar> coefficients(const load_query<Scalar>& q, std::any& ws) const = 0;
  virtual std::any make_workspace() const = 0;
  virtual reference_geometry<Scalar> reference() const = 0;
};

template <class Scalar>
struct ejector_interface : erased_hooks<Scalar> {
  virtual std::unique_ptr<ejector_interface> clone() const = 0;
  virtual body_wrench<Scalar> wrench(const load_query<Scalar>& q) const = 0;
  virtual void constrain_rate(const Scalar& t, const rigid_body_state<Scalar>& x,
                              state_rate<Scalar>& r) const = 0;
  virtual std::optional<rigid_body_state<Scalar>> prescribed_state(
      const Scalar& t, const rigid_body_state<Scalar>& x) const = 0;
};

}  // namespace detail

/// Any aero model, chosen at run time.
template <class Scalar>
class any_aero_model : public detail::erased_holder<Scalar, detail::aero_interface<Scalar>> {
  using interface = detail::aero_interface<Scalar>;
  template <class M>
  struct model : detail::hooks_model<Scalar, interface, M> {
    using detail::hooks_model<Scalar, interface, M>::hooks_model;
    std::unique_ptr<interface> clone() const override { return std::make_unique<model>(*this); }
    aero_coefficients<Scalar> coefficients(const load_query<Scalar>& q) const override {
      return this->policy.coefficients(q);
    }
    aero_coefficients<Scalar> coefficients(const load_query<Scalar>& q, std::any& ws) const override {
      if constexpr (aero::has_workspace<M>())
        return this->policy.coefficients(q, std::any_cast<aero::workspace_t<M>&>(ws));
      else
        return this->policy.coefficients(q);
    }
    std::any make_workspace() const override {
      if constexpr (aero::has_workspace<M>())
        return std::any(aero::make_workspace(this->policy));
      else
        return std::any();
    }
    reference_geometry<Scalar> reference() const override { return this->policy.reference(); }
  };

 public:
  using policy_kind = aero_model_tag;
  any_aero_model() = default;
  template <class M>
    requires(AeroModel<M, Scalar> && !std::is_same_v<std::remove_cvref_t<M>, any_aero_model>)
  any_aero_model(M m)  // NOLINT: implicit by design, like std::function
      : detail::erased_holder<Scalar, interface>(std::make_unique<model<M>>(std::move(m))) {}

  /// The held model's workspace (empty for a model without one); `std::any` keeps the holder's
  /// value semantics.
  using workspace = std::any;

  aero_coefficients<Scalar> coefficients(const load_query<Scalar>& q) const {
    return this->impl_->coefficients(q);
  }
  aero_coefficients<Scalar> coefficients(const load_query<Scalar>& q, workspace& ws) const {
    return this->impl_->coefficients(q, ws);
  }
  workspace make_workspace() const { return this->impl_->make_workspace(); }
  reference_geometry<Scalar> reference() const { return this->impl_->reference(); }
};

/// Any ejector, chosen at run time.
template <class Scalar>
class any_ejector : public detail::erased_holder<Scalar, detail::ejector_interface<Scalar>> {
  using interface = detail::ejector_interface<Scalar>;
  template <class E>
  struct model : detail::hooks_model<Scalar, interface, E> {
    using detail::hooks_model<Scalar, interface, E>::hooks_model;
    std::unique_ptr<interface> clone() const override { return std::make_unique<model>(*this); }
    body_wrench<Scalar> wrench(const load_query<Scalar>& q) const override {
      return this->policy.wrench(q);
    }
    void constrain_rate(const Scalar& t, const rigid_body_state<Scalar>& x,
                        state_rate<Scalar>& r) const override {
      hooks::constrain_rate(this->policy, t, x, r);
    }
    std::optional<rigid_body_state<Scalar>> prescribed_state(
        const Scalar& t, const rigid_body_state<Scalar>& x) const override {
      if constexpr (hooks::can_prescribe_motion<E, Scalar>())
        return this->policy.prescribed_state(t, x);
      else
        return std::nullopt;
    }
  };

 public:
  using policy_kind = ejector_tag;
  any_ejector() = default;
  template <class E>
    requires(Ejector<E, Scalar> && !std::is_same_v<std::remove_cvref_t<E>, any_ejector>)
  any_ejector(E e)  // NOLINT: implicit by design
      : detail::erased_holder<Scalar, interface>(std::make_unique<model<E>>(std::move(e))) {}

  body_wrench<Scalar> wrench(const load_query<Scalar>& q) const { return this->impl_->wrench(q); }
  void constrain_rate(const Scalar& t, const rigid_body_state<Scalar>& x, state_rate<Scalar>& r) const {
    this->impl_->constrain_rate(t, x, r);
  }
  std::optional<rigid_body_state<Scalar>> prescribed_state(const Scalar& t,
                                                           const rigid_body_state<Scalar>& x) const {
    return this->impl_->prescribed_state(t, x);
  }
};

}  // namespace storesep::io
