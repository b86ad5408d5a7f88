#pragma once
// The definitions of case_file/build_full_potential.hpp (core/config.hpp): included by the header
// in the header-only form, compiled once in src/case_file_full_potential.cpp otherwise.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <span>
#include <sstream>
#include <string>

#include "storesep/aero/aircraft/flowfield_grid.hpp"
#include "storesep/aero/full_potential/field_panel_solver.hpp"
#include "storesep/aero/full_potential/volume_source_field.hpp"
#include "storesep/aero/panel/panel_flowfield.hpp"
#include "storesep/aero/panel/paneling.hpp"
#include "storesep/core/parallel_for.hpp"
#include "storesep/io/case_file/build.hpp"
#include "storesep/io/case_file/build_full_potential.hpp"
#include "storesep/io/case_file/build_panel.hpp"
#include "storesep/io/case_file/build_slender_body.hpp"

namespace storesep::io::case_file {
namespace detail {
STORESEP_DECL std::string fp_fixed(double v, int digits) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(digits);
  os << v;
  return os.str();
}
STORESEP_DECL std::string fp_scientific(double v) {
  std::ostringstream os;
  os.precision(2);
  os << std::scientific << v;
  return os.str();
}
}  // namespace detail

STORESEP_DECL full_potential_box make_full_potential_box(const case_spec& c, const flight_condition<double>& fc) {
  const slender_body_spec& s = std::get<slender_body_spec>(c.aero);
  const flowfield_spec& f = s.flowfield;
  return make_full_potential_box(c, fc, f.full_potential_settings(), f.panel_settings(), f.drop_distance,
                                 f.lateral_half_width, f.aft_drift, f.margin, "aero.flowfield.full_potential");
}

STORESEP_DECL full_potential_box make_full_potential_box(const case_spec& c, const flight_condition<double>& fc,
                                                         const full_potential_spec& fs, const panel_solver_spec& ps,
                                                         double drop_distance, double lateral_half_width,
                                                         double aft_drift, double path_margin,
                                                         const std::string& block) {
  namespace fp = aero::full_potential;
  const double mach = fc.mach();
  require(mach < 1.0, "flight.mach", mach, "a subsonic freestream (M < 1)",
          "the coupled full-potential field is solved in Goethert-stretched coordinates (M < 1)");
  const aero::carriage_placement carriage = make_carriage_placement(c.carriage);
  full_potential_box out;
  out.placement = fp::solver_placement::for_flight(fc.angle_of_attack, fc.sideslip, carriage.cg_A);
  const Eigen::Matrix3d& R = out.placement.axes_A;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = Eigen::Vector3d::Constant(-INFINITY);
  auto add = [&](const Eigen::Vector3d& p_A) {
    const Eigen::Vector3d p_S = R.transpose() * (p_A - out.placement.origin_A);
    lo = lo.cwiseMin(p_S);
    hi = hi.cwiseMax(p_S);
  };
  auto add_corners = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    for (int k = 0; k < 8; ++k) add(Eigen::Vector3d(k & 1 ? b.x() : a.x(), k & 2 ? b.y() : a.y(), k & 4 ? b.z() : a.z()));
  };
  double pad = 0.0;
  if (fs.box) {
    // A box given as corners: each upper coordinate above the lower one (a swapped or flat box
    // would otherwise be read as its mirror, or refused as a cell-count fault of "spacing").
    const Eigen::Vector3d lo_A(fs.box->lower_A[0], fs.box->lower_A[1], fs.box->lower_A[2]);
    const Eigen::Vector3d hi_A(fs.box->upper_A[0], fs.box->upper_A[1], fs.box->upper_A[2]);
    require(all_finite(lo_A), block + ".box.lower_A", lo_A.transpose(), "finite corner coordinates [m]");
    require(all_finite(hi_A), block + ".box.upper_A", hi_A.transpose(), "finite corner coordinates [m]");
    require((hi_A - lo_A).minCoeff() > 0.0, block + ".box.upper_A", hi_A.transpose(),
            "each coordinate above lower_A's (" + storesep::detail::to_text(lo_A.transpose()) +
                " m): the far corner of a box of positive extent");
    add_corners(Eigen::Vector3d(fs.box->lower_A[0], fs.box->lower_A[1], fs.box->lower_A[2]),
                Eigen::Vector3d(fs.box->upper_A[0], fs.box->upper_A[1], fs.box->upper_A[2]));
  } else {
    // The aircraft's panels (paneled only: no factorisation) and the store path's box.
    const aero::panel::surface_mesh mesh =
        aero::panel::mesh_aircraft(make_aircraft(*c.aircraft), make_paneling_options(ps));
    for (const Eigen::Vector3d& v : mesh.vertices) add(v);
    const aero::aircraft::grid_box path = aero::aircraft::store_path_box(
        carriage.cg_A, make_store_geometry(c.store).body.length(), drop_distance, lateral_half_width, aft_drift,
        path_margin);
    add_corners(path.lower_A, path.upper_A);
    pad = fs.margin;
  }
  lo.array() -= pad;
  hi.array() += pad;
  const double beta = std::sqrt(1.0 - mach * mach);
  fp::box_grid_settings& g = out.grid;
  g.spacing = fs.spacing;
  g.stretch_mach = mach;
  g.lower = Eigen::Vector3d(lo.x() / beta, lo.y(), lo.z());  // stretched: ξ = x_S/β (box_grid.hpp)
  g.upper = Eigen::Vector3d(hi.x() / beta, hi.y(), hi.z());
  const std::string key = block + ".spacing";
  out.cells = 1.0;
  Eigen::Vector3d n;
  for (int d = 0; d < 3; ++d) {
    n[d] = std::max(0.0, std::ceil((g.upper[d] - g.lower[d]) / g.spacing - 1e-9));  // box_grid's count (no "-0")
    out.cells *= n[d];
  }
  auto text = [](double v) { return storesep::detail::to_text(v); };
  const std::string shape = text(n.x()) + " x " + text(n.y()) + " x " + text(n.z()) + " = " + text(out.cells) + " cells";
  if (out.cells > fs.max_cells)
    throw invalid_input(key, text(fs.spacing),
                        "a cell edge whose box fits " + block + ".max_cells = " + text(fs.max_cells) +
                            " (this box needs " + shape + ", about " +
                            (0.6e-6 * out.cells < 1e6 ? detail::fp_fixed(0.6e-6 * out.cells, 1)
                                                      : detail::fp_scientific(0.6e-6 * out.cells)) +
                            " GB)",
                        "raise the spacing or max_cells, or give a smaller \"box\" (or, for the default box, a "
                        "shorter store path or margin)");
  try {
    g.validate("grid");
  } catch (const invalid_input&) {
    throw invalid_input(key, text(fs.spacing), "a cell edge giving 4 to 2048 cells along each axis (" + shape + ")");
  }
  return out;
}

STORESEP_DECL full_potential_build make_full_potential_flowfield(const case_spec& c, const flight_condition<double>& fc) {
  namespace fp = aero::full_potential;
  const auto t0 = std::chrono::steady_clock::now();
  const slender_body_spec& s = std::get<slender_body_spec>(c.aero);
  const flowfield_spec& f = s.flowfield;
  const full_potential_spec fs = f.full_potential_settings();
  const full_potential_box box = make_full_potential_box(c, fc);  // the budget, before any work
  const double V = fc.airspeed, alpha = fc.angle_of_attack, sideslip = fc.sideslip, mach = fc.mach();
  const panel_solver_spec ps = f.panel_settings();
  const aero::aircraft::aircraft_configuration config = make_aircraft(*c.aircraft);
  const std::shared_ptr<const aero::panel::panel_method> method =
      aero::panel::aircraft_panel_method(config, mach, make_paneling_options(ps), make_panel_method_options(ps));
  fp::field_panel_settings set;
  set.airspeed = V;
  set.relaxation = fs.relaxation;
  set.load_tolerance = fs.load_tolerance;
  set.max_outer_iterations = fs.max_outer_iterations;
  set.band.bias = {fs.bias.coefficient, fs.bias.switching_mach};
  set.band.nonlinear = fs.nonlinear;
  set.band.newton.enabled = fs.band_newton;
  set.band.newton.picard_iterations = fs.band_picard_steps;
  set.moment_reference_A = box.placement.origin_A;
  set.reference_area = config.effective_reference_area();
  set.reference_length = std::sqrt(set.reference_area);
  const int threads = resolve_thread_count(ps.threads);
  set.threads = threads;
  fp::field_panel_solver solver(*method, box.placement, box.grid, set);
  fp::field_panel_result r = solver.solve();
  const fp::field_panel_diagnostics& d = r.diagnostics;

  full_potential_build out;
  out.outer_iterations = d.outer_iterations;
  out.max_local_mach = d.max_local_mach;
  out.supersonic_cells = d.supersonic_cells;
  out.cells = box.cells;
  out.panels = static_cast<int>(method->mesh().panel_count());
  out.converged = d.status == fp::field_panel_status::converged;
  out.last_load_change = d.history.empty() ? 0.0 : d.history.back().load_change;
  const std::string status = d.status == fp::field_panel_status::converged       ? "converged"
                             : d.status == fp::field_panel_status::iteration_budget ? "iteration budget reached"
                                                                                    : "diverged";
  auto e3 = [](double v) {
    std::ostringstream os;
    os.precision(2);
    os << std::scientific << v;
    return os.str();
  };
  const fp::box_grid grid(box.grid);
  const std::string figures =
      std::to_string(out.panels) + " aircraft panels, " + std::to_string(grid.count(0)) + " x " +
      std::to_string(grid.count(1)) + " x " + std::to_string(grid.count(2)) + " = " + std::to_string(grid.cell_count()) +
      " cells of h " + detail::fp_fixed(fs.spacing, 3) + " m (stretched), M " + detail::fp_fixed(mach, 3) + ", " +
      std::to_string(d.outer_iterations) + " outer iterations (" + status + ", last load change " +
      e3(out.last_load_change) + ", tolerance " + e3(fs.load_tolerance) + ", relaxation " +
      detail::fp_fixed(fs.relaxation, 2) + ", bias C " + detail::fp_fixed(fs.bias.coefficient, 2) + " M_c " +
      detail::fp_fixed(fs.bias.switching_mach, 2) + (fs.nonlinear ? "" : ", linear field") +
      (fs.band_newton ? ", band Newton after " + std::to_string(fs.band_picard_steps) + " Picard steps" : "") + "), max local Mach " +
      detail::fp_fixed(d.max_local_mach, 3) + ", " + std::to_string(d.supersonic_cells) + " supersonic cells";
  if (d.status == fp::field_panel_status::diverged)
    throw invalid_input("aero.flowfield.full_potential", "a coupling that diverged (" + figures + ")",
                        "a converged field-panel coupling",
                        "lower relaxation, raise bias.coefficient or lower bias.switching_mach, or refine spacing");
  if (d.status == fp::field_panel_status::iteration_budget && fs.unconverged == full_potential_unconverged::error)
    throw invalid_input("aero.flowfield.full_potential.max_outer_iterations", std::to_string(fs.max_outer_iterations),
                        "enough outer iterations for the coupling to reach load_tolerance " + e3(fs.load_tolerance) +
                            " (" + figures + ")",
                        "raise max_outer_iterations, lower relaxation or raise the bias; or set \"unconverged\": "
                        "\"warn\" to run on the last iterate with a warning");
  const double beta = std::sqrt(1.0 - mach * mach);
  fp::volume_source_field volume(solver.volume(), std::span<const double>(r.source.data(), r.source.size()),
                                 std::span<const double>(r.volume_potential.data(), r.volume_potential.size()), beta);
  out.field.emplace(aero::panel::panel_flowfield(method, std::move(r.panels), V, alpha, sideslip), std::move(volume),
                    box.placement, fp::field_panel_validity{d.max_local_mach, out.converged}, threads);
  for (std::string& w : fp::flowfield_validity_warnings(*out.field, mach)) out.warnings.push_back(std::move(w));
  out.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.description = figures + ", solved in " + detail::fp_fixed(out.solve_seconds, 2) + " s (panels " +
                    detail::fp_fixed(d.panel_seconds, 2) + ", field " + detail::fp_fixed(d.band_seconds, 2) +
                    ", volume integral " + detail::fp_fixed(d.volume_seconds, 2) + ", Dirichlet values " +
                    detail::fp_fixed(d.boundary_seconds, 2) + " s)";
  return out;
}

}  // namespace storesep::io::case_file

namespace storesep::io::case_file {

STORESEP_DECL std::shared_ptr<const aero::full_potential::full_potential_aero> make_full_potential_aero(
    const case_spec& c, const flight_condition<double>& fc) {
  namespace fp = aero::full_potential;
  const full_potential_aero_spec& s = std::get<full_potential_aero_spec>(c.aero);
  require(!s.solver.pressure_kutta, "aero.pressure_kutta", "true",
          "false with aero model \"full_potential\" (the moving-store solver has Morino's Kutta condition only)");
  const full_potential_spec fs = s.full_potential_settings();
  // The box before any work (step 1 of build_full_potential.hpp): its cells against max_cells.
  const full_potential_box box = make_full_potential_box(c, fc, fs, s.solver, s.drop_distance, s.lateral_half_width,
                                                         s.aft_drift, 0.0, "aero.full_potential");
  {
    // The store is paneled inside the coupled solve: cells larger than the store resolve none of
    // its flow (a 30 km cell ran, its carriage max local Mach the freestream's: the panel model's
    // loads under the full-potential name).
    const double L = make_store_geometry(c.store).body.length();
    require(fs.spacing <= L, "aero.full_potential.spacing", fs.spacing,
            "a cell edge h [m] at most the store's length " + storesep::detail::to_text(L) +
                " m (coarser cells resolve nothing of the store's flow)");
  }
  if (fs.box) {
    // The store is paneled inside the coupled solve: a given box must hold it at carriage (its
    // axis from nose to base), or the field's nonlinear sources miss the store's own flow and the
    // loads are the panel model's under another name (the default box always holds it).
    const aero::carriage_placement cp = make_carriage_placement(c.carriage);
    const double L = make_store_geometry(c.store).body.length();
    const Eigen::Vector3d axis_A = cp.attitude_AB * Eigen::Vector3d::UnitX();
    const Eigen::Vector3d lo_A(fs.box->lower_A[0], fs.box->lower_A[1], fs.box->lower_A[2]);
    const Eigen::Vector3d hi_A(fs.box->upper_A[0], fs.box->upper_A[1], fs.box->upper_A[2]);
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(cp.cg_A + c.store.cg_from_nose * axis_A),
                                     Eigen::Vector3d(cp.cg_A - (L - c.store.cg_from_nose) * axis_A)})
      if (!((p - lo_A).minCoeff() >= 0.0 && (hi_A - p).minCoeff() >= 0.0))
        throw invalid_input("aero.full_potential.box", "lower_A " + storesep::detail::to_text(lo_A.transpose()) +
                                                           ", upper_A " + storesep::detail::to_text(hi_A.transpose()) + " m",
                            "a box holding the store at carriage (its nose and base at " +
                                storesep::detail::to_text((cp.cg_A + c.store.cg_from_nose * axis_A).transpose()) + " and " +
                                storesep::detail::to_text((cp.cg_A - (L - c.store.cg_from_nose) * axis_A).transpose()) +
                                " m in aircraft axes)",
                            "leave \"box\" out for the default (the aircraft's panels and the store's path)");
  }
  fp::full_potential_aero_options o;
  o.paneling = make_paneling_options(s.solver);
  o.solver = make_panel_method_options(s.solver);
  o.cp = s.cp == panel_cp_rule::linear ? aero::panel::pressure_rule::linear : aero::panel::pressure_rule::isentropic;
  o.field.relaxation = fs.relaxation;
  o.field.load_tolerance = fs.load_tolerance;
  o.field.max_outer_iterations = fs.max_outer_iterations;
  o.field.band.bias = {fs.bias.coefficient, fs.bias.switching_mach};
  o.field.band.nonlinear = fs.nonlinear;
  o.field.band.newton.enabled = fs.band_newton;
  o.field.band.newton.picard_iterations = fs.band_picard_steps;
  o.field.threads = resolve_thread_count(s.solver.threads);
  o.unconverged = fs.unconverged == full_potential_unconverged::warn ? fp::unconverged_policy::warn
                                                                      : fp::unconverged_policy::error;
  return std::make_shared<const fp::full_potential_aero>(make_store_geometry(c.store), c.store.cg_from_nose,
                                                         s.axial_force_coefficient, make_carriage_placement(c.carriage),
                                                         make_aircraft(*c.aircraft), fc, box.grid, o);
}

STORESEP_DECL aero_build full_potential_model::build(const settings_type& s, const case_spec& c,
                                                     const flight_condition<double>& fc) {
  namespace fp = aero::full_potential;
  const auto t0 = std::chrono::steady_clock::now();
  const std::shared_ptr<const fp::full_potential_aero> m = make_full_potential_aero(c, fc);
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const fp::field_panel_diagnostics& d = m->carriage_diagnostics();
  const aero::panel::aircraft_store_system& sys = m->system();
  aero_build b;
  b.description = "coupled full potential (report 000): store (" + std::to_string(sys.store_panels()) +
                  " panels) and aircraft (" + std::to_string(sys.aircraft_panels()) + " panels) with the field's " +
                  std::to_string(m->box().grid().cell_count()) + " cells at every pose, M " + detail::fp_fixed(fc.mach(), 3) +
                  ", " + (s.cp == panel_cp_rule::linear ? "linear" : "isentropic") + " Cp, CA " +
                  detail::fp_fixed(s.axial_force_coefficient, 4) + "; carriage solve " +
                  std::to_string(d.outer_iterations) + " outer iterations, max local Mach " +
                  detail::fp_fixed(d.max_local_mach, 3) + ", with the factorisation " + detail::fp_fixed(dt, 2) +
                  " s; every query warm-started from the carriage G";
  const rigid_body_state<double> carriage = make_carriage_placement(c.carriage).carriage_state(fc);
  const mass_properties<double> mp(1.0, Eigen::Matrix3d::Identity(), Eigen::Vector3d(-c.store.cg_from_nose, 0, 0));
  const run_context<double> ctx{fc, mp, carriage};
  for (std::string& w : m->validity_warnings(ctx)) b.warnings.push_back(std::move(w));
  b.aero = *m;
  return b;
}

}  // namespace storesep::io::case_file
