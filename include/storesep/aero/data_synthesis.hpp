#pragma once
/// @file
/// Synthesis of wind-tunnel and computed data, report 000 section "Synthesis of computation and
/// test data": freestream tunnel data carried into the aircraft's interference zone by computed
/// interference increments, with the carriage values taken from the tunnel.
///
/// The accuracy–interference increment parallelogram (report 000, Fig. 4). With A_ij the
/// coefficient at interference level i (1: freestream, 2: the store's pose near the aircraft)
/// from method j (1: computation, 2: tunnel), the increment due to interference is independent
/// of the method, A21 − A11 = A22 − A12, hence "the increment due to methodological accuracy at
/// interference level 1 is projected unmodified into interference level 2":
///
///   C_synth(pose) = C_tunnel,freestream(α, β) + [C_cfd(pose) − C_cfd,freestream(α, β)]
///                 =  A12                      + [A21          − A11                ].
///
/// Carriage. "Aerodynamic data at carriage position is taken exclusively from WT tests", since
/// the empirical corrections fail where store and aircraft disturbances couple (shocks,
/// separation). The carriage source (tunnel data at carriage, e.g. a `constant_coefficients` or
/// the tunnel's grid at its carriage node) is blended into the synthesis over a user-given
/// blend radius D around the carriage CG position:
///
///   C = C_carriage + w (C_synth − C_carriage),   w = S(r²/D²),   S(u) = 6u⁵ − 15u⁴ + 10u³ (u ≤ 1),
///
/// with r = |p_WB_W − p_carriage_W| the CG's distance from carriage in W. So C = C_carriage
/// exactly at carriage (w = 0; and w, ∂w/∂p vanish there), C = C_synth exactly for r ≥ D
/// (w = 1 with continuous first and second derivatives: the load stays smooth inside a step),
/// w = 1/2 at r = D/√2. Writing w in r² keeps it a polynomial in position (no √ at r = 0 for
/// dual numbers). Report 000 states the rule ("at/very-near carriage") but no distance: D is
/// the user's engineering judgement, e.g. the depth of the channel flow under the pylon.
///
/// Sources. Four AeroModels, each given the same load query: `Tunnel` (freestream tunnel data,
/// e.g. `static_stability_model` or a table in α, β), `Cfd` (the computation in the
/// interference field, e.g. a `grid_table_aero`), `CfdFreestream` (the same computation for the
/// isolated store, read at the same α, β as `Tunnel`), `Carriage`. Each may have its own
/// reference geometry; coefficients are rescaled to the tunnel's: forces by S_src/S, moments
/// by S_src L_src/(S L). Every hook is forwarded to every source (`initialise`,
/// `on_step_accepted`, `serialize_state`, `validity_warnings`; events numbered tunnel, cfd,
/// cfd_freestream, carriage in turn).
/// Rate damping, if wanted, goes around the synthesis (`with_rate_damping`), once.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "storesep/aero/concepts.hpp"
#include "storesep/core/policy_hooks.hpp"
#include "storesep/loads/run_context.hpp"

namespace storesep::aero {

template <class Scalar, class Tunnel, class Cfd, class CfdFreestream, class Carriage>
class data_synthesis {
  static_assert(AeroModel<Tunnel, Scalar>, "data_synthesis: the tunnel freestream source must satisfy AeroModel.");
  static_assert(AeroModel<Cfd, Scalar>, "data_synthesis: the computed interference source must satisfy AeroModel.");
  static_assert(AeroModel<CfdFreestream, Scalar>, "data_synthesis: the computed freestream source must satisfy AeroModel.");
  static_assert(AeroModel<Carriage, Scalar>, "data_synthesis: the tunnel carriage source must satisfy AeroModel.");

 public:
  using policy_kind = aero_model_tag;

  /// @param blend_radius  D [m]: carriage data at the carriage CG position, synthesis for a CG
  ///                      displacement ≥ D
  /// @throws invalid_input for a blend radius that is not finite and > 0, or a bad reference
  ///         geometry of a source.
  data_synthesis(Tunnel tunnel_freestream, Cfd cfd, CfdFreestream cfd_freestream,
                 Carriage tunnel_carriage, double blend_radius,
                 const std::string& field = "aero.synthesis")
      : tunnel_(std::move(tunnel_freestream)), cfd_(std::move(cfd)),
        cfd_free_(std::move(cfd_freestream)), carriage_(std::move(tunnel_carriage)),
        blend_radius_(blend_radius) {
    require(std::isfinite(blend_radius) && blend_radius > 0.0, field + ".blend_radius",
            blend_radius, "a blend radius > 0 m", "carriage data at carriage, synthesis beyond it");
    tunnel_.reference().validate(field + ".tunnel.reference");
    cfd_.reference().validate(field + ".cfd.reference");
    cfd_free_.reference().validate(field + ".cfd_freestream.reference");
    carriage_.reference().validate(field + ".carriage.reference");
  }

  aero_coefficients<Scalar> coefficients(const load_query<Scalar>& q) const {
    const aero_coefficients<Scalar> synth = synthesised(q);
    const Scalar u = blend_argument(q.state.p_WB_W);
    if (value_of(u) >= 1.0) return synth;
    const aero_coefficients<Scalar> c = in_reference(carriage_, q);
    const Scalar w = u * u * u * (Scalar(10) + u * (Scalar(-15) + Scalar(6) * u));
    return c + w * (synth - c);
  }
  reference_geometry<Scalar> reference() const { return tunnel_.reference(); }

  /// C_tunnel,freestream + (C_cfd − C_cfd,freestream) at the query, before the carriage blend.
  aero_coefficients<Scalar> synthesised(const load_query<Scalar>& q) const {
    return in_reference(tunnel_, q) + (in_reference(cfd_, q) - in_reference(cfd_free_, q));
  }
  /// The carriage blend weight w ∈ [0, 1] at a CG position in W.
  Scalar blend_weight(const vec3<Scalar>& p_WB_W) const {
    const Scalar u = blend_argument(p_WB_W);
    if (value_of(u) >= 1.0) return Scalar(1);
    return u * u * u * (Scalar(10) + u * (Scalar(-15) + Scalar(6) * u));
  }

  template <class Context>
  void initialise(const Context& ctx) {
    for (int i = 0; i < 3; ++i) p_carriage_W_(i) = value_of(ctx.carriage.p_WB_W(i));
    hooks::initialise(tunnel_, ctx);
    hooks::initialise(cfd_, ctx);
    hooks::initialise(cfd_free_, ctx);
    hooks::initialise(carriage_, ctx);
  }
  /// The sources' validity warnings (tunnel, cfd, cfd_freestream, carriage in turn; a text two
  /// sources give is given once), so that a source's warning is not lost inside the synthesis.
  std::vector<std::string> validity_warnings(const run_context<Scalar>& ctx) const {
    std::vector<std::string> out;
    const auto add = [&](std::vector<std::string> w) {
      for (std::string& s : w)
        if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(std::move(s));
    };
    add(hooks::validity_warnings(tunnel_, ctx));
    add(hooks::validity_warnings(cfd_, ctx));
    add(hooks::validity_warnings(cfd_free_, ctx));
    add(hooks::validity_warnings(carriage_, ctx));
    return out;
  }
  /// The CG position the blend radius is measured from (default: W's origin).
  void set_carriage_position(const Eigen::Vector3d& p_W) { p_carriage_W_ = p_W; }
  void on_step_accepted(const Scalar& t, const rigid_body_state<Scalar>& x) {
    hooks::on_step_accepted(tunnel_, t, x);
    hooks::on_step_accepted(cfd_, t, x);
    hooks::on_step_accepted(cfd_free_, t, x);
    hooks::on_step_accepted(carriage_, t, x);
  }
  /// Events of the sources, numbered tunnel, cfd, cfd_freestream, carriage in turn.
  std::size_t event_count() const {
    return hooks::event_count(tunnel_) + hooks::event_count(cfd_) +
           hooks::event_count(cfd_free_) + hooks::event_count(carriage_);
  }
  std::string_view event_name(std::size_t i) const {
    return with_event_source(i, [&](const auto& s, std::size_t j) { return hooks::event_name(s, j); });
  }
  Scalar event_function(std::size_t i, const Scalar& t, const rigid_body_state<Scalar>& x) const {
    return with_event_source(
        i, [&](const auto& s, std::size_t j) { return hooks::event_function(s, j, t, x); });
  }
  void on_event(std::size_t i, const Scalar& t, rigid_body_state<Scalar>& x) {
    std::size_t j = i;
    if (j < hooks::event_count(tunnel_)) return hooks::on_event(tunnel_, j, t, x);
    j -= hooks::event_count(tunnel_);
    if (j < hooks::event_count(cfd_)) return hooks::on_event(cfd_, j, t, x);
    j -= hooks::event_count(cfd_);
    if (j < hooks::event_count(cfd_free_)) return hooks::on_event(cfd_free_, j, t, x);
    j -= hooks::event_count(cfd_free_);
    hooks::on_event(carriage_, j, t, x);
  }

  template <class Archive>
  void serialize_state(Archive& ar) {
    ar.vector("data_synthesis.carriage_position_W", p_carriage_W_);
    hooks::serialize_state(tunnel_, ar);
    hooks::serialize_state(cfd_, ar);
    hooks::serialize_state(cfd_free_, ar);
    hooks::serialize_state(carriage_, ar);
  }

  const Tunnel& tunnel_freestream() const { return tunnel_; }
  const Cfd& cfd() const { return cfd_; }
  const CfdFreestream& cfd_freestream() const { return cfd_free_; }
  const Carriage& tunnel_carriage() const { return carriage_; }
  double blend_radius() const { return blend_radius_; }

 private:
  /// Calls f(source, local index) for the source that owns event i.
  template <class F>
  decltype(auto) with_event_source(std::size_t i, F&& f) const {
    if (i < hooks::event_count(tunnel_)) return f(tunnel_, i);
    i -= hooks::event_count(tunnel_);
    if (i < hooks::event_count(cfd_)) return f(cfd_, i);
    i -= hooks::event_count(cfd_);
    if (i < hooks::event_count(cfd_free_)) return f(cfd_free_, i);
    i -= hooks::event_count(cfd_free_);
    return f(carriage_, i);
  }

  Scalar blend_argument(const vec3<Scalar>& p_WB_W) const {
    const vec3<Scalar> d = p_WB_W - p_carriage_W_.template cast<Scalar>();
    return d.squaredNorm() / Scalar(blend_radius_ * blend_radius_);
  }

  /// A source's coefficients referred to the tunnel's S and L.
  template <class Source>
  aero_coefficients<Scalar> in_reference(const Source& s, const load_query<Scalar>& q) const {
    aero_coefficients<Scalar> c = s.coefficients(q);
    const reference_geometry<Scalar> from = s.reference(), to = tunnel_.reference();
    if (value_of(from.area) == value_of(to.area) && value_of(from.length) == value_of(to.length))
      return c;
    const Scalar kf = from.area / to.area;
    const Scalar km = kf * from.length / to.length;
    c.CA *= kf; c.CY *= kf; c.CN *= kf;
    c.Cl *= km; c.Cm *= km; c.Cn *= km;
    return c;
  }

  Tunnel tunnel_;
  Cfd cfd_;
  CfdFreestream cfd_free_;
  Carriage carriage_;
  double blend_radius_;
  Eigen::Vector3d p_carriage_W_ = Eigen::Vector3d::Zero();
};

/// Deduces the source types: `make_data_synthesis<double>(tunnel, cfd, cfd_free, carriage, D)`.
template <class Scalar, class Tunnel, class Cfd, class CfdFreestream, class Carriage>
data_synthesis<Scalar, Tunnel, Cfd, CfdFreestream, Carriage> make_data_synthesis(
    Tunnel tunnel_freestream, Cfd cfd, CfdFreestream cfd_freestream, Carriage tunnel_carriage,
    double blend_radius) {
  return {std::move(tunnel_freestream), std::move(cfd), std::move(cfd_freestream),
          std::move(tunnel_carriage), blend_radius};
}

}  // namespace storesep::aero
