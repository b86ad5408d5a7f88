#pragma once
/// @file
/// Definitions of `full_potential_aero.hpp` (the compiled-once form:
/// src/aero_full_potential_full_potential_aero.cpp).

#include <cmath>
#include <span>
#include <sstream>

#include "storesep/aero/flowfield/aircraft_axes.hpp"
#include "storesep/aero/full_potential/full_potential_aero.hpp"
#include "storesep/aero/panel/detail/solution.hpp"
#include "storesep/aero/panel/paneling.hpp"

namespace storesep::aero::full_potential {

STORESEP_DECL void full_potential_aero_options::validate(const std::string& path) const {
  paneling.validate(path + ".paneling");
  solver.validate(path);
  iteration.validate(path + ".iteration");
  field.validate(path + ".full_potential");
  require(query_max_outer_iterations >= 0 && query_max_outer_iterations <= 1000,
          path + ".full_potential.query_max_outer_iterations", query_max_outer_iterations,
          "0 (the carriage solve's budget) to 1000 outer iterations");
  require(std::isfinite(time_step) && time_step >= 0.0, path + ".full_potential.time_step", time_step,
          "a finite aero step >= 0 s (0: the field advances at every accepted step)");
}

namespace detail {
namespace {
const char* status_text(field_panel_status s) {
  return s == field_panel_status::converged          ? "converged"
         : s == field_panel_status::iteration_budget ? "iteration budget reached"
                                                     : "diverged";
}
std::string loop_figures(const field_panel_diagnostics& d) {
  std::ostringstream os;
  os.precision(3);
  os << status_text(d.status) << " after " << d.outer_iterations << " outer iterations, last load change "
     << (d.history.empty() ? 0.0 : d.history.back().load_change) << ", max local Mach " << d.max_local_mach;
  return os.str();
}
}  // namespace
}  // namespace detail

STORESEP_DECL std::string full_potential_aero_error::compose(field_panel_status status, double t, int outer_iterations,
                                                            double load_change, const std::string& where) {
  std::ostringstream os;
  os.precision(10);
  os << "full-potential aero: the coupled field-panel loop " << detail::status_text(status) << " at t = " << t
     << " s (" << outer_iterations << " outer iterations, last load change " << load_change << "; " << where
     << "): lower relaxation, raise max_outer_iterations or the bias, or refine the box; or set \"unconverged\": "
        "\"warn\" to run on the last iterate (an iteration budget only)";
  return os.str();
}

STORESEP_DECL full_potential_aero::full_potential_aero(geometry::store_geometry geometry, double cg_from_nose,
                                                       double axial_force_coefficient, carriage_placement carriage,
                                                       const aircraft::aircraft_configuration& aircraft,
                                                       const flight_condition<double>& flight,
                                                       const box_grid_settings& grid, full_potential_aero_options options)
    : CA_(axial_force_coefficient), cg_from_nose_(cg_from_nose), carriage_(carriage), options_(std::move(options)) {
  geometry.validate("aero.geometry");
  require(std::isfinite(CA_), "aero.CA", CA_, "a finite axial-force coefficient CA");
  require(std::isfinite(cg_from_nose) && cg_from_nose > 0.0 && cg_from_nose < geometry.body.length(),
          "store.cg_from_nose", cg_from_nose, "a CG station strictly inside the body");
  carriage_.validate("aero.carriage");
  mach_ = flight.mach();
  require(std::isfinite(mach_) && mach_ >= 0.0 && mach_ < 1.0, "flight.mach", mach_,
          "a subsonic freestream (0 <= M < 1)", "the coupled field is solved in Goethert-stretched coordinates");
  airspeed_ = flight.airspeed;
  require(std::isfinite(airspeed_) && airspeed_ > 0.0, "flight.airspeed", airspeed_,
          "a positive airspeed [m/s] (the field's freestream)");
  alpha_ = flight.angle_of_attack;
  sideslip_ = flight.sideslip;
  require(std::isfinite(alpha_) && std::isfinite(sideslip_), "flight.angle_of_attack", alpha_,
          "finite incidence and sideslip [rad]");
  options_.validate("aero");
  reference_area_ = geometry.reference_area;
  reference_length_ = geometry.reference_length;
  field_ = options_.field;
  field_.airspeed = airspeed_;
  field_.store_only = true;
  field_.reference_area = reference_area_;
  field_.reference_length = reference_length_;
  field_.moment_reference_A = carriage_.cg_A;
  placement_ = solver_placement::for_flight(alpha_, sideslip_, carriage_.cg_A);
  // The box (validated against the flight's Mach: box_grid, stretch_mach) before the factorisation.
  box_ = std::make_shared<const field_panel_box>(grid, mach_, field_.volume);

  panel::surface_mesh store_B = panel::mesh_store(geometry, cg_from_nose, options_.paneling);
  circumferential_used_ = panel::store_circumferential_panels(geometry, options_.paneling);
  system_ = std::make_shared<const panel::aircraft_store_system>(
      panel::mesh_aircraft(aircraft, options_.paneling), std::move(store_B), mach_, options_.solver, options_.iteration,
      carriage_pose());
  for (const panel::component& c : system_->store_mesh().components)
    if (c.role == panel::component_role::fin && (c.type == panel::surface_type::closed || c.host < 0))
      free_root_fins_ = true;
  loads_ = std::make_shared<const panel::detail::store_panel_geometry>(system_->store_mesh());
  thin_store_panel_.assign(static_cast<std::size_t>(loads_->panels), false);
  for (const panel::component& c : system_->store_mesh().components)
    if (c.type != panel::surface_type::closed)
      for (int k = c.first_panel; k < c.first_panel + c.panel_count; ++k) thin_store_panel_[static_cast<std::size_t>(k)] = true;

  // The carriage solve (cold): its G is every query's warm start (the file comment's decision).
  panel::onset_flow onset;
  onset.freestream_A = freestream_in_aircraft_axes(airspeed_, alpha_, sideslip_);
  onset.store_cg_A = carriage_.cg_A;
  panel::aircraft_store_system::workspace scratch;
  field_panel_result r = solve_pose(carriage_pose(), onset, nullptr, scratch);
  const field_panel_diagnostics& d = r.diagnostics;
  if (d.status == field_panel_status::diverged)
    throw invalid_input("aero.full_potential", "a carriage coupling that diverged (" + detail::loop_figures(d) + ")",
                        "a converged field-panel coupling at carriage",
                        "lower relaxation, raise bias.coefficient or lower bias.switching_mach, or refine spacing");
  if (d.status == field_panel_status::iteration_budget && options_.unconverged == unconverged_policy::error)
    throw invalid_input("aero.full_potential.max_outer_iterations", std::to_string(field_.max_outer_iterations),
                        "enough outer iterations for the carriage coupling to reach load_tolerance (" +
                            detail::loop_figures(d) + ")",
                        "raise max_outer_iterations, lower relaxation or raise the bias; or set \"unconverged\": "
                        "\"warn\" to run on the last iterate with a warning");
  auto c = std::make_shared<carriage_solution>();
  c->volume_potential = std::move(r.volume_potential);
  c->field_potential = std::move(r.field_potential);
  c->field_density = std::move(r.field_density);
  c->mu = r.panels.doublet.segment(system_->aircraft_panels(), loads_->panels);
  c->source = std::move(r.source);
  c->diagnostics = std::move(r.diagnostics);
  c->loads = r.loads;
  solution_ = std::move(c);
  reset_state(std::numeric_limits<double>::quiet_NaN());
}

STORESEP_DECL void full_potential_aero::reset_state(double t) {
  state_ = time_accurate_state{};
  state_.t = t;
  if (!options_.time_accurate) return;
  state_.source = solution_->source;
  state_.volume_potential = solution_->volume_potential;
  state_.field_potential = solution_->field_potential;
  state_.field_density = solution_->field_density;
  state_.mu = solution_->mu;
  state_.mu_rate = Eigen::VectorXd::Zero(solution_->mu.size());
}

STORESEP_DECL field_panel_result full_potential_aero::solve_frozen(const panel::store_pose& pose,
                                                                   const panel::onset_flow& onset,
                                                                   const Eigen::VectorXd& source,
                                                                   const Eigen::VectorXd& volume_potential,
                                                                   panel::aircraft_store_system::workspace& scratch) const {
  const store_system_panels panels(*system_, pose, scratch);
  field_panel_settings s = field_;
  s.moment_reference_A = pose.cg_A;
  field_panel_solver solver(panels, placement_, box_, s);
  return solver.solve_panels(onset, source, volume_potential);
}

namespace detail {
namespace {
/// The store panel's Cp with the unsteady term of the Bernoulli equation in the store frame:
/// the quasi-steady bracket (|V_rel|² − |V|²)/V∞² (panel_aero.hpp step 3, which already holds
/// −v_s·∇φ of ∂φ/∂t|_A = dμ/dt|_B − v_s·∇φ) less 2 (dμ/dt|_B)/V∞² (report 000 eq. 2). The
/// isentropic Cp is inverted for its bracket (exact where the bracket is above the vacuum limit).
double unsteady_cp(double cp, double mach, double term, panel::pressure_rule rule) {
  if (rule == panel::pressure_rule::linear || mach == 0.0) return cp - term;
  const double g = 1.4, m2 = mach * mach;
  const double base = std::max(1.0 + 0.5 * g * m2 * cp, 0.0);
  const double bracket = (std::pow(base, (g - 1.0) / g) - 1.0) * 2.0 / ((g - 1.0) * m2);
  return panel::detail::isentropic_pressure(mach, bracket - term);
}
}  // namespace
}  // namespace detail

STORESEP_DECL field_panel_result full_potential_aero::solve_pose(const panel::store_pose& pose,
                                                                 const panel::onset_flow& onset,
                                                                 const Eigen::VectorXd* initial_source,
                                                                 panel::aircraft_store_system::workspace& scratch,
                                                                 int max_outer_iterations,
                                                                 const band_unsteady_input* unsteady) const {
  const store_system_panels panels(*system_, pose, scratch);
  field_panel_settings s = field_;
  s.moment_reference_A = pose.cg_A;  // the store's loads about its CG (the loop's stopping test)
  if (max_outer_iterations > 0) s.max_outer_iterations = max_outer_iterations;
  field_panel_solver solver(panels, placement_, box_, s);  // the band for this pose
  if (unsteady) solver.set_unsteady(*unsteady);
  return solver.solve(onset, initial_source);
}

STORESEP_DECL void full_potential_aero::store_pressure(const panel::panel_solution& s, Eigen::VectorXd& cp) const {
  const Eigen::Index first = system_->aircraft_panels();
  const Eigen::VectorXd& all =
      options_.cp == panel::pressure_rule::linear ? s.pressure_coefficient_linear : s.pressure_coefficient;
  cp = all.segment(first, loads_->panels);
}

STORESEP_DECL void full_potential_aero::check_status(const field_panel_diagnostics& d, double t,
                                                     const std::string& where) const {
  if (d.status == field_panel_status::converged) return;
  const double change = d.history.empty() ? 0.0 : d.history.back().load_change;
  if (d.status == field_panel_status::iteration_budget && options_.unconverged == unconverged_policy::warn) {
    ++counters_->unconverged;
    return;
  }
  throw full_potential_aero_error(d.status, t, d.outer_iterations, change, where);
}

STORESEP_DECL body_wrench<double> full_potential_aero::wrench(const load_query<double>& q, workspace& ws) const {
  if (!(q.airflow.airspeed > 0.0) || !(q.flight.airspeed > 0.0)) return {};
  require(std::abs(q.flight.airspeed - airspeed_) <= 1e-9 * airspeed_, "flight.airspeed", q.flight.airspeed,
          "the airspeed the full-potential field was solved for, " + storesep::detail::to_text(airspeed_) + " m/s");
  require(q.flight.angle_of_attack == alpha_ && q.flight.sideslip == sideslip_, "flight.angle_of_attack",
          q.flight.angle_of_attack,
          "the incidence and sideslip the full-potential field was solved for (" + storesep::detail::to_text(alpha_) +
              ", " + storesep::detail::to_text(sideslip_) + " rad)");
  const panel::detail::store_query_frame f = panel::detail::query_frame(carriage_, q);  // steps 1–2
  ++counters_->queries;
  if (options_.time_accurate) {  // the field frozen at the last accepted step (the file comment)
    const field_panel_result r = solve_frozen(f.pose, f.onset, state_.source, state_.volume_potential, ws.system);
    ws.last = full_potential_query_report{};
    ws.last.status = r.diagnostics.status;
    ws.last.outer_iterations = r.diagnostics.outer_iterations;
    if (r.diagnostics.status != field_panel_status::converged) {
      std::ostringstream where;
      where.precision(6);
      where << "store CG at " << f.pose.cg_A.transpose() << " m in A, the frozen field's panel solve";
      check_status(r.diagnostics, q.t, where.str());
    }
    store_pressure(r.panels, ws.cp);
    const double v2 = airspeed_ * airspeed_;
    for (Eigen::Index k = 0; k < ws.cp.size(); ++k)
      if (!thin_store_panel_[static_cast<std::size_t>(k)])
        ws.cp[k] = detail::unsteady_cp(ws.cp[k], mach_, 2.0 * state_.mu_rate[k] / v2, options_.cp);
    return loads_->wrench(ws.cp, q.flight.dynamic_pressure(), q.airflow.q_bar, reference_area_, CA_);
  }
  const field_panel_result r =
      solve_pose(f.pose, f.onset, &solution_->source, ws.system, options_.query_max_outer_iterations);
  const field_panel_diagnostics& d = r.diagnostics;
  ws.last.status = d.status;
  ws.last.outer_iterations = d.outer_iterations;
  ws.last.load_change = d.history.empty() ? 0.0 : d.history.back().load_change;
  ws.last.max_local_mach = d.max_local_mach;
  if (d.status != field_panel_status::converged) {
    std::ostringstream where;
    where.precision(6);
    where << "store CG at " << f.pose.cg_A.transpose() << " m in A";
    check_status(d, q.t, where.str());
  }
  store_pressure(r.panels, ws.cp);
  return loads_->wrench(ws.cp, q.flight.dynamic_pressure(), q.airflow.q_bar, reference_area_, CA_);
}

STORESEP_DECL void full_potential_aero::on_step_accepted(double t, const rigid_body_state<double>& x) {
  if (!options_.time_accurate) return;
  require(std::isfinite(state_.t) && flight_ && store_, "aero.time_accurate", "an accepted step before initialise",
          "the time-accurate full-potential model used in a run (initialise called first)");
  const double dt = t - state_.t;
  if (!(dt > 1e-12)) return;  // no time has passed: the committed field stands
  if (dt < options_.time_step * (1.0 - 1e-6)) return;  // the next aero step is not due
  const store_airflow<double> air = compute_airflow(x, *flight_);
  const load_query<double> q{t, x, air, *flight_, *store_, 0, std::span<const rigid_body_state<double>>(&x, 1)};
  if (!(q.airflow.airspeed > 0.0)) return;
  const panel::detail::store_query_frame f = panel::detail::query_frame(carriage_, q);
  band_unsteady_input in;
  in.time_step = airspeed_ * dt;  // Δτ = V∞ Δt (the field's freestream units)
  in.previous_potential = state_.field_potential;
  in.previous_density = state_.field_density;
  field_panel_result r =
      solve_pose(f.pose, f.onset, &state_.source, commit_scratch_, options_.query_max_outer_iterations, &in);
  if (r.diagnostics.status != field_panel_status::converged) {
    std::ostringstream where;
    where.precision(6);
    where << "store CG at " << f.pose.cg_A.transpose() << " m in A, the time-accurate step of " << dt << " s";
    check_status(r.diagnostics, t, where.str());
  }
  Eigen::VectorXd mu = r.panels.doublet.segment(system_->aircraft_panels(), loads_->panels);
  state_.mu_rate = (mu - state_.mu) / dt;  // dμ/dt|_B, BDF1: a store panel is the same body point
  state_.mu = std::move(mu);
  state_.source = std::move(r.source);
  state_.volume_potential = std::move(r.volume_potential);
  if (r.field_potential.size() > 0) {
    state_.field_potential = std::move(r.field_potential);
    state_.field_density = std::move(r.field_density);
  }
  state_.t = t;
  ++state_.steps;
}

STORESEP_DECL void full_potential_aero::serialize_state(io::restart_archive& ar) {
  if (!options_.time_accurate) return;  // history-free: nothing to carry
  ar.value("fp_aero.time", state_.t);
  ar.value("fp_aero.steps", state_.steps);
  const Eigen::Index cells = box_->grid().cell_count(), panels = loads_->panels;
  if (ar.reading()) {
    state_.source.resize(cells);
    state_.volume_potential.resize(cells);
    state_.field_potential.resize(cells);
    state_.field_density.resize(cells);
    state_.mu.resize(panels);
    state_.mu_rate.resize(panels);
  }
  ar.vector("fp_aero.source", state_.source);
  ar.vector("fp_aero.volume_potential", state_.volume_potential);
  ar.vector("fp_aero.field_potential", state_.field_potential);
  ar.vector("fp_aero.field_density", state_.field_density);
  ar.vector("fp_aero.mu", state_.mu);
  ar.vector("fp_aero.mu_rate", state_.mu_rate);
}

STORESEP_DECL void full_potential_aero::initialise(const run_context<double>& ctx) {
  const double M = ctx.flight.mach();
  require(std::abs(M - mach_) <= 1e-9, "flight.mach", M,
          "the Mach number the full-potential model was solved at, " + storesep::detail::to_text(mach_));
  require(std::abs(ctx.flight.airspeed - airspeed_) <= 1e-9 * airspeed_, "flight.airspeed", ctx.flight.airspeed,
          "the airspeed the full-potential field was solved for, " + storesep::detail::to_text(airspeed_) + " m/s");
  require(ctx.flight.angle_of_attack == alpha_ && ctx.flight.sideslip == sideslip_, "flight.angle_of_attack",
          ctx.flight.angle_of_attack,
          "the incidence and sideslip the full-potential field was solved for (" + storesep::detail::to_text(alpha_) +
              ", " + storesep::detail::to_text(sideslip_) + " rad)");
  const Eigen::Vector3d cg = ctx.store.cg_from_reference_B();  // (−x_cg, 0, 0) from the nose tip
  require(std::abs(-cg.x() - cg_from_nose_) <= 1e-9 * std::max(1.0, cg_from_nose_) && cg.y() == 0.0 && cg.z() == 0.0,
          "store.cg_from_nose", -cg.x(),
          "the CG station the store was paneled about, " + storesep::detail::to_text(cg_from_nose_) + " m, on the axis");
  flight_.emplace(ctx.flight);
  store_.emplace(ctx.store);
  reset_state(ctx.start_time);
}

STORESEP_DECL std::vector<std::string> full_potential_aero::validity_warnings(const run_context<double>& ctx) const {
  std::vector<std::string> out;
  {
    const rigid_body_state<double> c = carriage_.carriage_state(ctx.flight);
    const double d = (ctx.carriage.p_WB_W - c.p_WB_W).norm();
    const double angle = ctx.carriage.q_WB.angularDistance(c.q_WB);
    if (d > 1e-6 || angle > 1e-6) {
      std::ostringstream os;
      os.precision(6);
      os << "the run starts " << d << " m and " << angle
         << " rad away from the carriage pose of aero.carriage: the full-potential model places the store relative "
            "to the carriage, so this is a different problem; start from the carriage state";
      out.push_back(os.str());
    }
  }
  if (free_root_fins_) out.push_back(panel::panel_aero::fin_root_warning);
  const int asked = options_.paneling.body.circumferential;
  if (circumferential_used_ != asked)
    out.push_back("paneling.body.circumferential: " + std::to_string(asked) + " asked, " +
                  std::to_string(circumferential_used_) + " used (meridians through the fin angles)");
  const field_panel_diagnostics& d = solution_->diagnostics;
  if (d.status != field_panel_status::converged)
    out.push_back("full-potential model: the carriage coupling did not converge (" + detail::loop_figures(d) +
                  "); queries start from its last iterate");
  if (d.max_local_mach >= 1.0 || d.supersonic_cells > 0) {
    std::ostringstream os;
    os.precision(3);
    os << "full-potential model: the carriage field has a supersonic pocket (max local Mach " << d.max_local_mach
       << ", " << d.supersonic_cells << " supersonic cells): shocks are captured only as well as the band's bias and "
          "the box's cells resolve them";
    out.push_back(os.str());
  }
  if (options_.unconverged == unconverged_policy::warn) out.push_back(warn_policy_warning);
  return out;
}

}  // namespace storesep::aero::full_potential
