#pragma once
/// @file
/// The store-load pieces shared by the panel method's store model (panel_aero.hpp) and its
/// full-potential sibling (full_potential/full_potential_aero.hpp): the pose and onset of a load
/// query (panel_aero.hpp steps 1–2: R_AB = C_AW R_WB, cg_A = carriage + C_AW p_WB_W; u∞_A, the
/// store's velocity C_AW v_WB_W and rate R_AB ω_B about cg_A, report 000 eq. 8), the store
/// panels' ∓A_i n_i and centroids in B (pressure_loads.hpp's sign convention), and the wrench
/// F_B = q∞ Σ Cp_i (∓A_i n_i), M_B = Σ c_i × F_i with the axial force CA's (steps 4–5).
/// One arithmetic for both models: the panel model's results are those it had before the split.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "storesep/aero/flowfield/aircraft_axes.hpp"
#include "storesep/aero/panel/moving_store.hpp"
#include "storesep/aero/panel/panel_method.hpp"
#include "storesep/aero/slender_body_aero.hpp"
#include "storesep/dynamics/wrench.hpp"
#include "storesep/loads/load_query.hpp"

namespace storesep::aero::panel::detail {

/// The pose of the store and the onset flow of a load query (panel_aero.hpp steps 1–2).
struct store_query_frame {
  store_pose pose;
  onset_flow onset;
};

inline store_query_frame query_frame(const carriage_placement& carriage, const load_query<double>& q) {
  const double alpha = q.flight.angle_of_attack, beta = q.flight.sideslip;
  const Eigen::Matrix3d C_AW = aircraft_from_flight_path(alpha, beta);
  const Eigen::Matrix3d R_AB = C_AW * q.state.q_WB.toRotationMatrix();
  store_query_frame f;
  f.pose = store_pose{R_AB, Eigen::Vector3d(carriage.cg_A + C_AW * q.state.p_WB_W)};
  f.onset.freestream_A = freestream_in_aircraft_axes(q.flight.airspeed, alpha, beta);
  f.onset.store_velocity_A = C_AW * q.state.v_WB_W;
  f.onset.store_rate_A = R_AB * q.state.w_WB_B;
  f.onset.store_cg_A = f.pose.cg_A;
  return f;
}

/// The store panels' load geometry in B about the CG (the store mesh's own axes).
struct store_panel_geometry {
  Eigen::Index panels = 0;
  Eigen::Matrix3Xd area_normal_B, centroid_B;  ///< ∓A_i n_i and c_i of the store's panels, B about the CG

  explicit store_panel_geometry(const surface_mesh& s) {
    panels = static_cast<Eigen::Index>(s.panel_count());
    area_normal_B.resize(3, panels);
    centroid_B.resize(3, panels);
    for (const component& c : s.components) {
      // pressure_loads.hpp: −Cp A n on a closed panel (n into the fluid), +ΔCp A n on a thin sheet
      const double side = c.type == surface_type::thin ? 1.0 : -1.0;
      for (int i = c.first_panel; i < c.first_panel + c.panel_count; ++i) {
        const auto& v = s.panels[static_cast<std::size_t>(i)];
        const int corners = v[3] < 0 ? 3 : 4;
        Eigen::Vector3d x[4];
        for (int k = 0; k < corners; ++k) x[k] = s.vertices[static_cast<std::size_t>(v[static_cast<std::size_t>(k)])];
        const panel_geometry p = panel_geometry::from_corners(x, corners);  // as pressure_loads.hpp
        area_normal_B.col(i) = side * p.area * p.normal;
        centroid_B.col(i) = p.centroid;
      }
    }
  }

  /// The wrench about the CG in B from the store panels' Cp (steps 4–5): the axial force is
  /// −q̄ S CA (potential flow gives no drag; the integrated x-force's moments are kept).
  body_wrench<double> wrench(const Eigen::VectorXd& cp, double q_inf, double q_bar, double reference_area,
                             double CA) const {
    Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero();
    for (Eigen::Index i = 0; i < panels; ++i) {
      const Eigen::Vector3d f = q_inf * cp[i] * area_normal_B.col(i);
      F += f;
      M += centroid_B.col(i).cross(f);
    }
    F.x() = -q_bar * reference_area * CA;
    body_wrench<double> out;
    out.force_B = F;
    out.moment_B = M;
    return out;
  }
};

}  // namespace storesep::aero::panel::detail
