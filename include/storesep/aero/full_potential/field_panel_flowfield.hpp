#pragma once
/// @file
/// Issue 11 stage 4, the aircraft-alone transonic field of report 000's coupled method as an
/// `AircraftFlowfield` (aero/flowfield/concepts.hpp), so that `slender_body_aero` and
/// `flowfield_grid` run in it: the perturbation velocity is the panels' (their solution with the
/// volume field's velocity in the sources: panel_flowfield.hpp, its cluster far field) plus the
/// volume potential's (volume_source_field.hpp), rotated from the solver's frame S into A:
///   u'_A(p) = u'_panels(p) + V∞ R v_vol(R^T (p − origin_A)),
/// R = placement.axes_A (full_potential_flowfield.hpp `solver_placement`: R e_x = u∞_A/V∞).
/// Both parts are defined everywhere (inside and outside the box, inside bodies the panels'
/// internal Dirichlet value), so no point is refused; the store's load points should lie in the
/// box, where the volume part is the interpolated field rather than its multipole expansion.
///
/// Immutable, cheap to copy (shared parts), thread-safe queries.

#include <Eigen/Core>

#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "storesep/aero/flowfield/concepts.hpp"
#include "storesep/aero/full_potential/full_potential_flowfield.hpp"
#include "storesep/aero/full_potential/volume_source_field.hpp"
#include "storesep/aero/panel/panel_flowfield.hpp"
#include "storesep/core/error.hpp"
#include "storesep/core/parallel_for.hpp"

namespace storesep::aero::full_potential {

/// What the coupled solve reports that the flowfield's validity warnings need.
struct field_panel_validity {
  double max_local_mach = 0.0;  ///< over the field's unknown cells
  bool converged = true;        ///< the outer coupling loop met its load tolerance
};

class field_panel_flowfield {
 public:
  /// `panels`: the coupled solution of the aircraft (its onset u∞(V, α, β)); `volume`: the
  /// volume sources' field in S; `placement`: S in A, whose x axis must be u∞_A/V∞.
  /// @throws invalid_input naming "flowfield.placement.axes_A" when the placement's x axis is
  ///         not the panels' freestream direction.
  field_panel_flowfield(panel::panel_flowfield panels, volume_source_field volume, const solver_placement& placement,
                        const field_panel_validity& validity = {}, int threads = 1)
      : panels_(std::move(panels)), volume_(std::move(volume)), placement_(placement), validity_(validity),
        threads_(threads) {
    placement_.validate("flowfield.placement");
    const Eigen::Vector3d along = panels_.freestream_A() / panels_.freestream_speed();
    require((placement_.axes_A.col(0) - along).norm() < 1e-9, "flowfield.placement.axes_A", placement_.axes_A.col(0).transpose(),
            "the freestream direction of the panel solution (" + storesep::detail::to_text(along.x()) + ", " +
                storesep::detail::to_text(along.y()) + ", " + storesep::detail::to_text(along.z()) + ")",
            "build the placement with solver_placement::for_flight(alpha, sideslip, origin)");
    require(threads >= 0, "flowfield.threads", threads, ">= 0 (0: all cores)");
  }

  /// Disturbance velocity at p_A [m], A axes [m/s].
  Eigen::Vector3d perturbation_velocity(const Eigen::Vector3d& p_A) const {
    return panels_.perturbation_velocity(p_A) + volume_velocity_A(p_A);
  }
  /// The same for the columns of `points_A` (3×N); bit-identical for any thread count.
  void perturbation_velocities(const Eigen::Matrix3Xd& points_A, Eigen::Matrix3Xd& out_A) const {
    panels_.perturbation_velocities(points_A, out_A);
    parallel_for(
        points_A.cols(), threads_,
        [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
          for (std::ptrdiff_t c = begin; c < end; ++c) out_A.col(c) += volume_velocity_A(points_A.col(c));
        },
        256);
  }
  double freestream_speed() const { return panels_.freestream_speed(); }
  Eigen::Vector3d freestream_A() const { return panels_.freestream_A(); }
  double mach() const { return panels_.mach(); }
  const panel::panel_flowfield& panels() const { return panels_; }
  const volume_source_field& volume() const { return volume_; }
  const solver_placement& placement() const { return placement_; }
  const field_panel_validity& validity() const { return validity_; }

  /// The volume sources' part alone at p_A [m/s, A axes].
  Eigen::Vector3d volume_velocity_A(const Eigen::Vector3d& p_A) const {
    if (volume_.empty()) return Eigen::Vector3d::Zero();
    const Eigen::Matrix3d& R = placement_.axes_A;
    return panels_.freestream_speed() * (R * volume_.velocity(R.transpose() * (p_A - placement_.origin_A)));
  }

 private:
  panel::panel_flowfield panels_;
  volume_source_field volume_;
  solver_placement placement_;
  field_panel_validity validity_;
  int threads_ = 1;
};

static_assert(AircraftFlowfield<field_panel_flowfield>);

/// Validity warnings (found by argument-dependent lookup from slender_body_aero): the field used
/// at another Mach number than it was solved for, a coupling that did not converge, and a local
/// Mach number above 1.3 (the isentropic shock is then too strong: the design brief's P4).
inline std::vector<std::string> flowfield_validity_warnings(const field_panel_flowfield& f, double mach) {
  std::vector<std::string> out;
  if (std::abs(mach - f.mach()) > 1e-3) {
    std::ostringstream os;
    os << "the full-potential flowfield was solved at M " << f.mach() << " and is used at M " << mach
       << ": its compressibility (the Goethert stretch, the density) is that of M " << f.mach();
    out.push_back(os.str());
  }
  if (!f.validity().converged)
    out.push_back("the full-potential field-panel coupling did not reach its load tolerance: the flowfield is its last iterate");
  if (f.validity().max_local_mach > 1.3) {
    std::ostringstream os;
    os << "the full-potential flowfield reaches local Mach " << f.validity().max_local_mach
       << " (above 1.3: the isentropic full potential overpredicts the shock's strength; Euler is needed there)";
    out.push_back(os.str());
  }
  return out;
}

}  // namespace storesep::aero::full_potential
