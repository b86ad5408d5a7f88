#pragma once
/// @file
/// Grid-method aerodynamics: coefficients tabulated from a captive-trajectory grid survey
/// (report 000, NAL CTS: "both grid and trajectory tests are possible"; report 003 section
/// 3.2.1) as a function of the store's position and attitude relative to carriage and of Mach,
/// read by N-dimensional multilinear interpolation (aero/tables/rectilinear_table.hpp).
///
/// The table's axes are named after the variables they hold; any subset, in any order, e.g.
/// (dz, theta, mach) or (dx, dy, dz, psi, theta, phi, mach):
///
/// | axis name | variable | unit | taken from the query |
/// |-----------|----------|------|----------------------|
/// | `dx`, `dy`, `dz` | CG displacement from carriage, p_WB_W − p_carriage_W, in W (the Flight Axis System of a steady release: x along the flight path, y right, z down) | m | `state.p_WB_W` |
/// | `psi`, `theta`, `phi` | 3-2-1 Euler angles of the store relative to its carriage attitude: R_CB = R_WCᵀ R_WB = Rz(ψ) Ry(θ) Rx(φ) (core/euler_angles.hpp) | rad | `state.q_WB` |
/// | `alpha`, `beta` | store incidence atan2(w, u) and sideslip asin(v/V) of the air-relative velocity in B | rad | `airflow.alpha`, `airflow.beta` |
/// | `mach` | freestream Mach V∞/a∞ (the tunnel Mach of the survey) | – | `flight.mach()` |
///
/// Position is in W, not in pylon axes: for a steady release W is the Flight Axis System, which
/// differs from the pylon-aligned frame by the carriage attitude (aircraft incidence plus pylon
/// setting); report 003 B.4 tabulates the CG translation in Flight axes. The attitude is
/// relative to carriage so that the carriage point is (0, 0, 0) whatever the carriage incidence.
/// The carriage position and attitude are taken from the run (`initialise`: the state at
/// carriage) or set with `set_carriage`; before either they are p = 0 and q = identity.
///
/// A grid survey is steady: the model reads the pose as it is and adds no motion effect. Used
/// alone, the Euler-angle variables ignore the store's translational velocity (the α, β
/// variables include it, since they come from the airflow). `captive_trajectory_mode` reads the
/// table the way a CTS rig does, with the attitude corrected for the induced incidence and the
/// damping added (aero/captive_trajectory_mode.hpp).
///
/// Out of range: each axis' own policy (clamp or error); an error is a `table_range_error`
/// that names the table, the variable, the value and the time of the query.

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "storesep/aero/concepts.hpp"
#include "storesep/aero/tables/rectilinear_table.hpp"
#include "storesep/core/euler_angles.hpp"
#include "storesep/loads/run_context.hpp"

namespace storesep::aero {

/// The physical variable a grid axis holds (see the table in grid_table_aero.hpp).
enum class grid_variable { dx, dy, dz, psi, theta, phi, alpha, beta, mach };

inline constexpr std::array<std::pair<std::string_view, grid_variable>, 9> grid_variable_names{{
    {"dx", grid_variable::dx},
    {"dy", grid_variable::dy},
    {"dz", grid_variable::dz},
    {"psi", grid_variable::psi},
    {"theta", grid_variable::theta},
    {"phi", grid_variable::phi},
    {"alpha", grid_variable::alpha},
    {"beta", grid_variable::beta},
    {"mach", grid_variable::mach},
}};

template <class Scalar>
class grid_table_aero {
 public:
  using policy_kind = aero_model_tag;
  using table_type = rectilinear_table<6>;

  /// @param table  six coefficients per node (CA, CY, CN, Cl, Cm, Cn), axes named after the
  ///               variables above
  /// @param ref    S [m²] and L [m] of the coefficients
  /// @throws invalid_input for an axis name that is not a grid variable
  ///         ("<table>.axes[d].name") or a bad reference geometry.
  grid_table_aero(table_type table, const reference_geometry<Scalar>& ref)
      : table_(std::move(table)), ref_(ref) {
    std::string known;
    for (const auto& [n, v] : grid_variable_names) known += (known.empty() ? "" : ", ") + std::string(n);
    for (std::size_t d = 0; d < table_.dimension(); ++d) {
      const std::string& n = table_.axes()[d].name();
      bool found = false;
      for (const auto& [name, v] : grid_variable_names)
        if (name == n) {
          variables_.push_back(v);
          found = true;
        }
      require(found, table_.name() + ".axes[" + std::to_string(d) + "].name", n,
              "one of " + known);
      uses_attitude_ = uses_attitude_ || variables_.back() == grid_variable::psi ||
                       variables_.back() == grid_variable::theta ||
                       variables_.back() == grid_variable::phi;
    }
    ref_.validate(table_.name() + ".reference");
  }

  /// The tabulated coefficients at the query's pose.
  /// @throws table_range_error (with the time) outside an axis whose policy is `error`.
  aero_coefficients<Scalar> coefficients(const load_query<Scalar>& q) const {
    std::array<Scalar, table_type::max_dimensions> point;
    const vec3<Scalar> dp = q.state.p_WB_W - p_carriage_W_.template cast<Scalar>();
    euler_321<Scalar> e;
    if (uses_attitude_)
      e = euler_angles(quaternion<Scalar>(q_WC_.template cast<Scalar>().conjugate() * q.state.q_WB));
    for (std::size_t d = 0; d < variables_.size(); ++d) {
      switch (variables_[d]) {
        case grid_variable::dx: point[d] = dp.x(); break;
        case grid_variable::dy: point[d] = dp.y(); break;
        case grid_variable::dz: point[d] = dp.z(); break;
        case grid_variable::psi: point[d] = e.psi; break;
        case grid_variable::theta: point[d] = e.theta; break;
        case grid_variable::phi: point[d] = e.phi; break;
        case grid_variable::alpha: point[d] = q.airflow.alpha; break;
        case grid_variable::beta: point[d] = q.airflow.beta; break;
        case grid_variable::mach: point[d] = q.flight.mach(); break;
      }
    }
    try {
      const Eigen::Matrix<Scalar, 6, 1> v =
          table_.value(std::span<const Scalar>(point.data(), variables_.size()));
      return aero_coefficients<Scalar>{v(0), v(1), v(2), v(3), v(4), v(5)};
    } catch (const table_range_error& err) {
      throw err.at_time(value_of(q.t));
    }
  }
  reference_geometry<Scalar> reference() const { return ref_; }

  /// Hook: the carriage pose is the run's state at carriage.
  void initialise(const run_context<Scalar>& ctx) { set_carriage(ctx.carriage); }
  /// The pose the displacement and the relative attitude are measured from.
  void set_carriage(const rigid_body_state<Scalar>& carriage) {
    for (int i = 0; i < 3; ++i) p_carriage_W_(i) = value_of(carriage.p_WB_W(i));
    q_WC_ = Eigen::Quaterniond(value_of(carriage.q_WB.w()), value_of(carriage.q_WB.x()),
                               value_of(carriage.q_WB.y()), value_of(carriage.q_WB.z()))
                .normalized();
  }

  /// Restart files: the carriage pose. A resumed run also re-derives it in `initialise` from the
  /// restored carriage state; archiving it keeps the restart text self-contained and makes the
  /// restored pose win whatever the order of the two.
  template <class Archive>
  void serialize_state(Archive& ar) {
    Eigen::Vector4d q(q_WC_.w(), q_WC_.x(), q_WC_.y(), q_WC_.z());
    ar.vector("grid_table_aero.carriage_position_W", p_carriage_W_);
    ar.vector("grid_table_aero.carriage_attitude", q);
    if (ar.reading()) q_WC_ = Eigen::Quaterniond(q(0), q(1), q(2), q(3));
  }

  const table_type& table() const { return table_; }
  const std::vector<grid_variable>& variables() const { return variables_; }
  const Eigen::Vector3d& carriage_position_W() const { return p_carriage_W_; }
  const Eigen::Quaterniond& carriage_attitude() const { return q_WC_; }

 private:
  table_type table_;
  reference_geometry<Scalar> ref_;
  std::vector<grid_variable> variables_;
  bool uses_attitude_ = false;
  Eigen::Vector3d p_carriage_W_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WC_ = Eigen::Quaterniond::Identity();
};

}  // namespace storesep::aero
