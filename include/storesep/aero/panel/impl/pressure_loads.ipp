#pragma once
/// @file
/// Definitions of `pressure_loads.hpp` (the compiled-once form: src/aero_panel_method.cpp).

#include <cmath>
#include <string>

#include "storesep/aero/panel/influence.hpp"
#include "storesep/aero/panel/pressure_loads.hpp"
#include "storesep/core/error.hpp"

namespace storesep::aero::panel {

STORESEP_DECL pressure_loads integrate_pressure(const surface_mesh& mesh, const Eigen::VectorXd& cp,
                                                double dynamic_pressure, const Eigen::Vector3d& about_A,
                                                bool store_only) {
  require(cp.size() == static_cast<Eigen::Index>(mesh.panel_count()), "cp", cp.size(),
          "one pressure coefficient per panel (" + std::to_string(mesh.panel_count()) + ")");
  require(std::isfinite(dynamic_pressure), "dynamic_pressure", dynamic_pressure, "a finite pressure [Pa]");
  pressure_loads out;
  for (const component& c : mesh.components) {
    if (store_only && !c.on_store) continue;
    const double side = c.type == surface_type::thin ? 1.0 : -1.0;
    for (int i = c.first_panel; i < c.first_panel + c.panel_count; ++i) {
      const auto& q = mesh.panels[static_cast<std::size_t>(i)];
      const int n = q[3] < 0 ? 3 : 4;
      Eigen::Vector3d corners[4];
      for (int k = 0; k < n; ++k) corners[k] = mesh.vertices[static_cast<std::size_t>(q[static_cast<std::size_t>(k)])];
      const panel_geometry g = panel_geometry::from_corners(corners, n);
      const Eigen::Vector3d dF = side * dynamic_pressure * cp[i] * g.area * g.normal;
      out.force_A += dF;
      out.moment_A += (g.centroid - about_A).cross(dF);
    }
  }
  return out;
}

}  // namespace storesep::aero::panel
