#pragma once
/// @file
/// Definitions of `field_panel_solver.hpp` (the compiled-once form:
/// src/aero_full_potential_field_panel_solver.cpp).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>

#include "storesep/aero/full_potential/field_panel_solver.hpp"
#include "storesep/aero/full_potential/volume_source_field.hpp"
#include "storesep/aero/panel/detail/assembly.hpp"
#include "storesep/aero/panel/pressure_loads.hpp"
#include "storesep/core/error.hpp"
#include "storesep/core/parallel_for.hpp"

namespace storesep::aero::full_potential {

STORESEP_DECL void field_panel_settings::validate(const std::string& path) const {
  require(std::isfinite(airspeed) && airspeed > 0.0, path + ".airspeed", airspeed, "a positive airspeed [m/s]");
  require(relaxation > 0.0 && relaxation <= 1.0, path + ".relaxation", relaxation,
          "an under-relaxation factor in (0, 1] (the brief: 0.5 to 0.8)");
  require(load_tolerance > 0.0 && load_tolerance < 1.0, path + ".load_tolerance", load_tolerance, "in (0, 1)");
  require(load_floor > 0.0 && std::isfinite(load_floor), path + ".load_floor", load_floor, "a positive coefficient");
  require(potential_tolerance > 0.0 && potential_tolerance < 1.0, path + ".potential_tolerance", potential_tolerance,
          "in (0, 1)");
  require(max_outer_iterations >= 1 && max_outer_iterations <= 1000, path + ".max_outer_iterations",
          max_outer_iterations, "1 to 1000 outer iterations");
  require(divergence_factor > 1.0 && std::isfinite(divergence_factor), path + ".divergence_factor", divergence_factor,
          "a finite factor > 1");
  require(moment_reference_A.allFinite(), path + ".moment_reference_A", moment_reference_A.transpose(),
          "finite coordinates [m]");
  require(reference_area > 0.0 && std::isfinite(reference_area), path + ".reference_area", reference_area,
          "a positive area [m^2]");
  require(reference_length > 0.0 && std::isfinite(reference_length), path + ".reference_length", reference_length,
          "a positive length [m]");
  require(near_cells >= 2.0 && std::isfinite(near_cells), path + ".near_cells", near_cells, ">= 2 cells");
  require(threads >= 1, path + ".threads", threads, ">= 1");
}

namespace detail {
namespace {
using clock = std::chrono::steady_clock;
double seconds_since(clock::time_point t0) { return std::chrono::duration<double>(clock::now() - t0).count(); }

/// The panels and the wake strips (A axes) as triangles in S.
std::vector<band_field::triangle> surface_triangles(const coupled_panels& panels, const solver_placement& p) {
  const panel::surface_mesh& m = panels.mesh();
  auto to_S = [&](const Eigen::Vector3d& x_A) -> Eigen::Vector3d { return p.axes_A.transpose() * (x_A - p.origin_A); };
  std::vector<band_field::triangle> t;
  auto quad = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
    t.push_back({to_S(a), to_S(b), to_S(c)});
    t.push_back({to_S(a), to_S(c), to_S(d)});
  };
  for (const auto& q : m.panels) {
    const Eigen::Vector3d& a = m.vertices[static_cast<std::size_t>(q[0])];
    const Eigen::Vector3d& b = m.vertices[static_cast<std::size_t>(q[1])];
    const Eigen::Vector3d& c = m.vertices[static_cast<std::size_t>(q[2])];
    if (q[3] < 0) t.push_back({to_S(a), to_S(b), to_S(c)});
    else quad(a, b, c, m.vertices[static_cast<std::size_t>(q[3])]);
  }
  // panel_method's wake strips (panel/impl/assembly.ipp, make_influence_set): along −x_A, length L
  const double L = panels.wake_length();
  const Eigen::Vector3d aft(-L, 0.0, 0.0);
  for (const panel::component& c : m.components)
    for (const panel::trailing_edge_segment& te : c.trailing_edge) {
      const Eigen::Vector3d& a = m.vertices[static_cast<std::size_t>(te.vertex_a)];
      const Eigen::Vector3d& b = m.vertices[static_cast<std::size_t>(te.vertex_b)];
      quad(a, b, b + aft, a + aft);
    }
  return t;
}

/// C_F, C_M (A axes) of a solution's Cp.
std::array<double, 6> load_coefficients(const coupled_panels& panels, const panel::panel_solution& s,
                                        const field_panel_settings& o) {
  const panel::pressure_loads l =
      panel::integrate_pressure(panels.mesh(), s.pressure_coefficient, 1.0, o.moment_reference_A, o.store_only);
  std::array<double, 6> c{};
  for (int k = 0; k < 3; ++k) {
    c[static_cast<std::size_t>(k)] = l.force_A[k] / o.reference_area;
    c[static_cast<std::size_t>(3 + k)] = l.moment_A[k] / (o.reference_area * o.reference_length);
  }
  return c;
}
}  // namespace
}  // namespace detail

STORESEP_DECL double method_panels::wake_length() const {
  // panel_method's wake strips (panel/impl/assembly.ipp, make_influence_set)
  return method_.options().wake_length > 0.0 ? method_.options().wake_length
                                             : panel::detail::default_wake_length(method_.mesh());
}

STORESEP_DECL store_system_panels::store_system_panels(const panel::aircraft_store_system& system,
                                                       const panel::store_pose& pose,
                                                       panel::aircraft_store_system::workspace& scratch)
    : system_(system), pose_(pose), scratch_(scratch), mesh_(system.merged_mesh(pose)),
      physical_(system.physical_panels(pose)) {}

STORESEP_DECL panel::panel_solution store_system_panels::solve(const panel::onset_flow& onset,
                                                               const Eigen::Matrix3Xd& u_vol_A) const {
  return system_.solve(pose_, onset, u_vol_A, scratch_, &report_);
}

STORESEP_DECL void store_system_panels::perturbation_potentials(const panel::panel_solution& s,
                                                                const Eigen::Matrix3Xd& points_A,
                                                                Eigen::VectorXd& out) const {
  system_.perturbation_potentials(pose_, s, points_A, out);
}

STORESEP_DECL field_panel_box::field_panel_box(const box_grid_settings& grid, double mach,
                                               const volume_integral_options& volume)
    : grid_([&] {
        grid.validate("field_panel.grid");
        return grid;
      }()),
      mach_(mach) {
  require(grid.stretch_mach == mach, "field_panel.grid.stretch_mach", grid.stretch_mach,
          "the panel method's Mach number " + storesep::detail::to_text(mach) +
              " (the volume integral's kernel is Laplace's in the flow's stretched coordinates)");
  require(!grid.symmetry_y && !grid.symmetry_z, "field_panel.grid.symmetry_y", grid.symmetry_y || grid.symmetry_z,
          "no symmetry plane (the volume integral has no mirror image)");
  beta_ = grid_.stretch();
  cartesian_box box;
  box.cells = {grid_.count(0), grid_.count(1), grid_.count(2)};
  box.spacing = Eigen::Vector3d(grid_.spacing().x() / beta_, grid_.spacing().y(), grid_.spacing().z());
  box.origin = Eigen::Vector3d(grid_.lower().x() / beta_, grid_.lower().y(), grid_.lower().z());
  volume_ = std::make_unique<const volume_integral>(box, volume);
}

STORESEP_DECL field_panel_solver::field_panel_solver(const panel::panel_method& method, const solver_placement& placement,
                                                     const box_grid_settings& grid, const field_panel_settings& settings)
    : own_panels_(std::make_unique<const method_panels>(method)), placement_(placement), s_(settings) {
  panels_ = own_panels_.get();
  grid.validate("field_panel.grid");
  settings.validate("field_panel");
  placement.validate("field_panel.placement");
  require(grid.stretch_mach == method.mach(), "field_panel.grid.stretch_mach", grid.stretch_mach,
          "the panel method's Mach number " + storesep::detail::to_text(method.mach()) +
              " (the volume integral's kernel is Laplace's in the flow's stretched coordinates)");
  require(!grid.symmetry_y && !grid.symmetry_z, "field_panel.grid.symmetry_y", grid.symmetry_y || grid.symmetry_z,
          "no symmetry plane (the volume integral has no mirror image)");
  s_.band.mach = method.mach();
  s_.band.validate("field_panel.band");
  box_ = std::make_shared<const field_panel_box>(grid, method.mach(), s_.volume);
  classify();
}

STORESEP_DECL field_panel_solver::field_panel_solver(const coupled_panels& panels, const solver_placement& placement,
                                                     std::shared_ptr<const field_panel_box> box,
                                                     const field_panel_settings& settings)
    : panels_(&panels), placement_(placement), s_(settings), box_(std::move(box)) {
  require(box_ != nullptr, "field_panel.grid", "none", "a field box");
  settings.validate("field_panel");
  placement.validate("field_panel.placement");
  require(box_->mach() == panels.mach(), "field_panel.grid.stretch_mach", box_->mach(),
          "the panel method's Mach number " + storesep::detail::to_text(panels.mach()) +
              " (the volume integral's kernel is Laplace's in the flow's stretched coordinates)");
  s_.band.mach = panels.mach();
  s_.band.validate("field_panel.band");
  s_.volume = box_->volume().options();
  classify();
}

STORESEP_DECL void field_panel_solver::classify() {
  const box_grid& grid = box_->grid();
  beta_ = box_->beta();
  surfaces_ = detail::surface_triangles(*panels_, placement_);
  band_ = std::make_unique<band_field>(grid, surfaces_, s_.band);
  for (int c = 0; c < grid.cell_count(); ++c) {
    if (band_->kind(c) != band_cell_kind::dirichlet) continue;
    const auto ijk = grid.ijk(c);
    std::vector<int> list{c};
    for (int d = 0; d < 3; ++d)
      for (int step : {-1, 1}) {
        std::array<int, 3> q = ijk;
        q[static_cast<std::size_t>(d)] += step;
        if (!grid.inside(q[0], q[1], q[2])) continue;
        const int nb = grid.index(q[0], q[1], q[2]);
        if (band_->kind(nb) == band_cell_kind::unknown) list.push_back(nb);
      }
    if (list.size() > 1) band_neighbours_.push_back(std::move(list));
  }
}

STORESEP_DECL void field_panel_solver::volume_velocities_S(const Eigen::Matrix3Xd& points_S, const Eigen::VectorXd& source,
                                                           const Eigen::VectorXd& volume_potential,
                                                           Eigen::Matrix3Xd& out_S) const {
  const Eigen::Index n = points_S.cols();
  out_S.setZero(3, n);
  if (source.size() == 0 || source.cwiseAbs().maxCoeff() == 0.0) return;  // G = 0: u_vol = 0 exactly
  const cartesian_box& box = box_->volume().box();
  // potential_at within the centres of the outer cells; the direct sum beyond (the outer half
  // cell, where potential_at's stencil is one-sided, and outside the box)
  const Eigen::Vector3d lo = box.origin + 0.5 * box.spacing,
                        hi = box.origin + box.spacing.cwiseProduct(
                                              Eigen::Vector3d(box.cells[0] - 0.5, box.cells[1] - 0.5, box.cells[2] - 0.5));
  std::vector<Eigen::Vector3d> inside_points, outside_points;
  std::vector<Eigen::Index> inside_index, outside_index;
  for (Eigen::Index j = 0; j < n; ++j) {
    const Eigen::Vector3d xi(points_S(0, j) / beta_, points_S(1, j), points_S(2, j));
    if ((xi.array() >= lo.array()).all() && (xi.array() <= hi.array()).all()) {
      inside_points.push_back(xi);
      inside_index.push_back(j);
    } else {
      outside_points.push_back(xi);
      outside_index.push_back(j);
    }
  }
  Eigen::Matrix3Xd grad_xi(3, n);
  const std::span<const double> g(source.data(), static_cast<std::size_t>(source.size()));
  const std::span<const double> phi(volume_potential.data(), static_cast<std::size_t>(volume_potential.size()));
  const std::vector<point_potential> pp = box_->volume().potentials_at(inside_points, g, phi, s_.threads);
  for (std::size_t k = 0; k < pp.size(); ++k) grad_xi.col(inside_index[k]) = pp[k].gradient;
  if (!outside_points.empty()) {
    // The direct sum over the source cells, the flowfield's own evaluation there (volume_source_field.hpp):
    // closed form near, point source (a cube's quadrupole is 0) beyond, distant blocks by their quadrupole.
    const volume_direct_sum direct(box, g, s_.near_cells);
    parallel_for(static_cast<std::ptrdiff_t>(outside_points.size()), s_.threads,
                 [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
                   for (std::ptrdiff_t k = begin; k < end; ++k)
                     grad_xi.col(outside_index[static_cast<std::size_t>(k)]) =
                         direct.gradient(outside_points[static_cast<std::size_t>(k)]);
                 },
                 1);
  }
  for (Eigen::Index j = 0; j < n; ++j)
    out_S.col(j) = Eigen::Vector3d(grad_xi(0, j) / beta_, grad_xi(1, j), grad_xi(2, j));  // ∂/∂x_S = β⁻¹ ∂/∂ξ
}

STORESEP_DECL void field_panel_solver::volume_velocities(const Eigen::VectorXd& source,
                                                         const Eigen::VectorXd& volume_potential,
                                                         Eigen::Matrix3Xd& out_A) const {
  const std::vector<panel::panel_geometry>& panels = panels_->physical_panels();
  Eigen::Matrix3Xd points_S(3, static_cast<Eigen::Index>(panels.size())), u_S;
  for (std::size_t j = 0; j < panels.size(); ++j)
    points_S.col(static_cast<Eigen::Index>(j)) = placement_.axes_A.transpose() * (panels[j].centroid - placement_.origin_A);
  volume_velocities_S(points_S, source, volume_potential, u_S);
  out_A = s_.airspeed * (placement_.axes_A * u_S);
}

STORESEP_DECL void field_panel_solver::total_potentials(const panel::panel_solution& s, const Eigen::VectorXd& source,
                                                        const Eigen::VectorXd& volume_potential,
                                                        const Eigen::Matrix3Xd& points_S, Eigen::VectorXd& out) const {
  const Eigen::Matrix3Xd points_A = (placement_.axes_A * points_S).colwise() + placement_.origin_A;
  panels_->perturbation_potentials(s, points_A, out);
  out = points_S.row(0).transpose() + out / s_.airspeed;
  if (source.size() == 0 || source.cwiseAbs().maxCoeff() == 0.0) return;
  // A cell centre takes the convolution's own value; the centre of a box face the cubic
  // extrapolation (15 φ₀ − 10 φ₁ + 3 φ₂)/8 from the three cells inside along its normal (φ_vol
  // is smooth there, its sources inside the box); other points volume_integral::potential_at.
  const cartesian_box& box = box_->volume().box();
  std::vector<Eigen::Vector3d> xi;
  std::vector<Eigen::Index> general;
  for (Eigen::Index k = 0; k < points_S.cols(); ++k) {
    const Eigen::Vector3d x(points_S(0, k) / beta_, points_S(1, k), points_S(2, k));
    std::array<int, 3> c{};
    int face = -1, centred = 0;
    for (int a = 0; a < 3; ++a) {
      const double u = (x[a] - box.origin[a]) / box.spacing[a];
      const double nearest_centre = std::floor(u) + 0.5;
      if (std::abs(u - nearest_centre) < 1e-9 && nearest_centre > 0.0 && nearest_centre < box.cells[a]) {
        c[static_cast<std::size_t>(a)] = static_cast<int>(std::floor(u));
        ++centred;
      } else if (std::abs(u) < 1e-9 || std::abs(u - box.cells[a]) < 1e-9) {
        face = a;
        c[static_cast<std::size_t>(a)] = std::abs(u) < 1e-9 ? 0 : box.cells[a] - 1;
      }
    }
    if (centred == 3) {
      out[k] += volume_potential[static_cast<Eigen::Index>(box.index(c[0], c[1], c[2]))];
    } else if (centred == 2 && face >= 0) {
      const int step = c[static_cast<std::size_t>(face)] == 0 ? 1 : -1;
      double v[3];
      for (int m = 0; m < 3; ++m) {
        std::array<int, 3> q = c;
        q[static_cast<std::size_t>(face)] += m * step;
        v[m] = volume_potential[static_cast<Eigen::Index>(box.index(q[0], q[1], q[2]))];
      }
      out[k] += (15.0 * v[0] - 10.0 * v[1] + 3.0 * v[2]) / 8.0;
    } else {
      xi.push_back(x);
      general.push_back(k);
    }
  }
  if (xi.empty()) return;
  const std::vector<point_potential> pp =
      box_->volume().potentials_at(xi, std::span<const double>(source.data(), static_cast<std::size_t>(source.size())),
                             std::span<const double>(volume_potential.data(), static_cast<std::size_t>(volume_potential.size())),
                             s_.threads);
  for (std::size_t m = 0; m < general.size(); ++m) out[general[m]] += pp[m].value;
}

STORESEP_DECL field_panel_result field_panel_solver::solve() {
  panel::onset_flow onset;
  onset.freestream_A = s_.airspeed * placement_.axes_A.col(0);
  return solve(onset, nullptr);
}

STORESEP_DECL field_panel_result field_panel_solver::solve(const Eigen::VectorXd& initial_source) {
  panel::onset_flow onset;
  onset.freestream_A = s_.airspeed * placement_.axes_A.col(0);
  return solve(onset, &initial_source);
}

STORESEP_DECL field_panel_result field_panel_solver::solve(const panel::onset_flow& onset,
                                                           const Eigen::VectorXd* initial_source) {
  using detail::clock;
  const volume_integral& volume = box_->volume();
  const Eigen::Index cells = box_->grid().cell_count();
  const Eigen::Vector3d u_inf = s_.airspeed * placement_.axes_A.col(0);
  require((onset.freestream_A - u_inf).norm() <= 1e-9 * s_.airspeed, "onset.freestream_A",
          onset.freestream_A.transpose(),
          "the field's freestream, airspeed x the placement's x_S axis (" + storesep::detail::to_text(u_inf.transpose()) +
              " m/s)");
  if (initial_source)
    require(initial_source->size() == cells && initial_source->allFinite(), "initial_source", initial_source->size(),
            "one finite source value per box cell (" + std::to_string(cells) + ")");
  field_panel_result r;
  field_panel_diagnostics& d = r.diagnostics;
  Eigen::VectorXd G = Eigen::VectorXd::Zero(cells), phi_vol = Eigen::VectorXd::Zero(cells), g_nl, dirichlet;
  volume_integral_workspace workspace(volume, s_.threads);
  if (initial_source && initial_source->cwiseAbs().maxCoeff() > 0.0) {  // the warm start: G and its φ_vol
    G = *initial_source;
    const auto t0 = clock::now();
    volume.compute_cell_potential(std::span<const double>(G.data(), static_cast<std::size_t>(cells)),
                                  std::span<double>(phi_vol.data(), static_cast<std::size_t>(cells)), workspace);
    d.volume_seconds += detail::seconds_since(t0);
  }
  double smallest_change = std::numeric_limits<double>::infinity();
  Eigen::VectorXd previous_mu;
  std::array<double, 6> previous_loads{};
  d.status = field_panel_status::iteration_budget;
  for (int it = 0; it < s_.max_outer_iterations; ++it) {
    field_panel_iteration h;
    auto t0 = clock::now();
    volume_velocities(G, phi_vol, r.added_velocity_A);
    d.volume_seconds += detail::seconds_since(t0);
    t0 = clock::now();
    r.panels = panels_->solve(onset, r.added_velocity_A);
    d.panel_seconds += detail::seconds_since(t0);
    h.loads = detail::load_coefficients(*panels_, r.panels, s_);
    r.loads = h.loads;
    r.source = G;
    r.volume_potential = phi_vol;
    bool finite = r.panels.doublet.allFinite();
    for (double c : h.loads) finite = finite && std::isfinite(c);
    if (it > 0) {
      for (std::size_t k = 0; k < 6; ++k)
        h.load_change = std::max(h.load_change, std::abs(h.loads[k] - previous_loads[k]) /
                                                    std::max(std::abs(h.loads[k]), s_.load_floor));
      h.potential_change = (r.panels.doublet - previous_mu).lpNorm<Eigen::Infinity>() /
                           std::max(r.panels.doublet.lpNorm<Eigen::Infinity>(), std::numeric_limits<double>::min());
    }
    d.outer_iterations = it + 1;
    if (!finite) {
      d.history.push_back(h);
      d.status = field_panel_status::diverged;
      break;
    }
    if (it > 0) {
      // converged: the loads and μ settled, and the field solve that gave this G met its stop
      if (h.load_change <= s_.load_tolerance && h.potential_change <= s_.potential_tolerance &&
          d.history.back().band.converged) {
        d.history.push_back(h);
        d.status = field_panel_status::converged;
        break;
      }
      // Against the smallest change so far, floored at the load tolerance: loads that are zero
      // by symmetry change by round-off, and 100 × round-off is no divergence (the coupled
      // sphere at M 0.65 was flagged so: 2.7e-7 against 100 × 2.7e-12).
      if (it > 2 && h.load_change > s_.divergence_factor * std::max(smallest_change, s_.load_tolerance)) {
        d.history.push_back(h);
        d.status = field_panel_status::diverged;
        break;
      }
      smallest_change = std::min(smallest_change, h.load_change);
    }
    previous_loads = h.loads;
    previous_mu = r.panels.doublet;
    // The field with the integral representation on its Dirichlet cells and box faces
    t0 = clock::now();
    total_potentials(r.panels, G, phi_vol, band_->dirichlet_points(), dirichlet);
    d.boundary_seconds += detail::seconds_since(t0);
    t0 = clock::now();
    band_->set_dirichlet_potentials(dirichlet);
    h.band = band_->solve();
    band_->nonlinear_sources(g_nl);
    if (s_.fill_band_sources)
      for (const std::vector<int>& list : band_neighbours_) {
        double sum = 0.0;
        for (std::size_t m = 1; m < list.size(); ++m) sum += g_nl[list[m]];
        g_nl[list[0]] = sum / static_cast<double>(list.size() - 1);
      }
    d.band_seconds += detail::seconds_since(t0);
    d.max_local_mach = h.band.max_local_mach;
    d.supersonic_cells = h.band.supersonic_cells;
    if (h.band.diverged || !g_nl.allFinite()) {
      d.history.push_back(h);
      d.status = field_panel_status::diverged;
      break;
    }
    h.source_change = (g_nl - G).lpNorm<Eigen::Infinity>();
    d.history.push_back(h);
    if (h.source_change == 0.0 && h.band.converged) {  // G unchanged (the linear limit): the next solve repeats this one
      d.status = field_panel_status::converged;
      break;
    }
    G += s_.relaxation * (g_nl - G);
    t0 = clock::now();
    volume.compute_cell_potential(std::span<const double>(G.data(), static_cast<std::size_t>(cells)),
                                    std::span<double>(phi_vol.data(), static_cast<std::size_t>(cells)), workspace);
    d.volume_seconds += detail::seconds_since(t0);
  }
  if (band_->has_values()) {
    r.field_potential = band_->cell_potential();
    r.field_density = band_->cell_density();
  }
  return r;
}

STORESEP_DECL field_panel_result field_panel_solver::solve_panels(const panel::onset_flow& onset,
                                                                 const Eigen::VectorXd& source,
                                                                 const Eigen::VectorXd& volume_potential) {
  const Eigen::Index cells = box_->grid().cell_count();
  require(source.size() == cells && source.allFinite(), "source", source.size(),
          "one finite source value per box cell (" + std::to_string(cells) + ")");
  require(volume_potential.size() == cells && volume_potential.allFinite(), "volume_potential",
          volume_potential.size(), "one finite cell potential per box cell (" + std::to_string(cells) + ")");
  field_panel_result r;
  volume_velocities(source, volume_potential, r.added_velocity_A);
  r.panels = panels_->solve(onset, r.added_velocity_A);
  r.loads = detail::load_coefficients(*panels_, r.panels, s_);
  r.source = source;
  r.volume_potential = volume_potential;
  field_panel_iteration h;
  h.loads = r.loads;
  r.diagnostics.history.push_back(h);
  r.diagnostics.outer_iterations = 1;
  bool finite = r.panels.doublet.allFinite();
  for (double c : r.loads) finite = finite && std::isfinite(c);
  r.diagnostics.status = finite ? field_panel_status::converged : field_panel_status::diverged;
  return r;
}

STORESEP_DECL void field_panel_solver::set_unsteady(const band_unsteady_input& input) { band_->set_unsteady(input); }

}  // namespace storesep::aero::full_potential
