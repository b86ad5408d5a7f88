#pragma once
// The definitions of case_file/build_slender_body.hpp (core/config.hpp): included by the header in the header-only
// form, compiled once in src/case_file_slender_body.cpp otherwise.

#include "storesep/io/case_file/build_slender_body.hpp"
#include "storesep/io/case_file/build.hpp"
#include "storesep/aero/panel/panel_flowfield.hpp"
#include "storesep/io/case_file/build_panel.hpp"
#include "storesep/io/case_file/build_full_potential.hpp"

namespace storesep::io::case_file {
STORESEP_DECL geometry::body_of_revolution make_profile(const std::vector<profile_segment_spec>& p) {
  geometry::body_of_revolution b;
  for (const profile_segment_spec& s : p) switch (s.shape) {
      case profile_shape::tangent_ogive_nose: b.tangent_ogive_nose(s.length, s.radius); break;
      case profile_shape::conical_nose: b.conical_nose(s.length, s.radius); break;
      case profile_shape::cylinder: b.cylinder(s.length); break;
      case profile_shape::frustum: b.frustum(s.length, s.radius); break;
      case profile_shape::tangent_ogive_boattail: b.tangent_ogive_boattail(s.length, s.radius); break;
    }
  return b;
}

STORESEP_DECL geometry::store_geometry make_store_geometry(const store_spec& s) {
  const store_geometry_spec& g = *s.geometry;
  geometry::store_geometry out;
  out.body = make_profile(g.body);
  for (const fin_set_spec& f : g.fins) {
    geometry::fin_set fs;
    fs.count = f.count;
    fs.arrangement = f.orientation == fin_orientation::plus ? geometry::fin_arrangement::plus
                                                            : geometry::fin_arrangement::cross;
    fs.planform = {f.root_chord, f.tip_chord, f.semispan, f.leading_edge_sweep};
    fs.root_leading_edge_station = f.root_leading_edge_station;
    out.fins.push_back(fs);
  }
  out.reference_area = s.reference_area;
  out.reference_length = s.reference_length;
  out.validate("store.geometry");
  if (s.radius) {
    const double r = out.body.max_radius();
    require(std::abs(*s.radius - r) <= 0.02 * r, "store.radius", *s.radius,
            "the geometry's maximum body radius " + storesep::detail::to_text(r) + " m (within 2 %)",
            "store.radius and store.geometry.body disagree");
  }
  return out;
}

STORESEP_DECL geometry::airfoil_section make_airfoil(const airfoil_spec& a) {
  geometry::airfoil_section s;
  switch (a.thickness) {
    case thickness_form::naca_64a: s.thickness = geometry::thickness_distribution::naca_64a(); break;
    case thickness_form::naca_four_digit:
      s.thickness = geometry::thickness_distribution::naca_four_digit(a.closed_trailing_edge);
      break;
    case thickness_form::ogive_flat_ogive:
      s.thickness = geometry::thickness_distribution::ogive_flat_ogive(a.nose_fraction, a.tail_fraction);
      break;
  }
  s.camber = a.camber == camber_form::none ? geometry::camber_line::none()
                                           : geometry::camber_line::naca_four_digit(a.max_camber, a.max_camber_position);
  s.thickness_ratio = a.thickness_ratio;
  return s;
}

STORESEP_DECL geometry::panel_spacing make_spacing(spacing_kind k) {
  switch (k) {
    case spacing_kind::uniform: return geometry::panel_spacing::uniform;
    case spacing_kind::cosine: return geometry::panel_spacing::cosine;
    case spacing_kind::half_cosine_tip: return geometry::panel_spacing::half_cosine_tip;
  }
  return geometry::panel_spacing::uniform;
}

STORESEP_DECL aero::aircraft::aircraft_configuration make_aircraft(const aircraft_spec& a) {
  aero::aircraft::aircraft_configuration c;
  for (const surface_spec& s : a.surfaces) {
    geometry::lifting_surface w;
    w.name = s.name;
    w.kind = s.kind == surface_kind_spec::wing ? geometry::surface_kind::wing : geometry::surface_kind::pylon;
    w.mirrored = s.mirrored;
    for (const section_spec& sec : s.sections)
      w.sections.push_back({Eigen::Vector3d(sec.leading_edge_A[0], sec.leading_edge_A[1], sec.leading_edge_A[2]),
                            sec.chord, sec.incidence, make_airfoil(sec.airfoil)});
    w.chordwise_panels = s.chordwise_panels;
    w.spanwise_panels = s.spanwise_panels;
    w.chordwise_spacing = make_spacing(s.chordwise_spacing);
    w.spanwise_spacing = make_spacing(s.spanwise_spacing);
    c.surfaces.push_back(std::move(w));
  }
  for (const aircraft_body_spec& b : a.bodies) {
    geometry::placed_body p;
    p.name = b.name;
    p.kind = b.kind == body_kind_spec::fuselage ? geometry::body_kind::fuselage
             : b.kind == body_kind_spec::rack   ? geometry::body_kind::rack
                                                : geometry::body_kind::store;
    p.shape = make_profile(b.profile);
    p.nose_A = Eigen::Vector3d(b.nose_A[0], b.nose_A[1], b.nose_A[2]);
    p.nose_direction_A = Eigen::Vector3d(b.nose_direction_A[0], b.nose_direction_A[1], b.nose_direction_A[2]);
    p.incidence_doublets = b.incidence_doublets;
    c.bodies.push_back(std::move(p));
  }
  c.reference_area = a.reference_area;
  c.validate("aircraft");
  return c;
}

STORESEP_DECL aero::aircraft::model_options make_aircraft_options(const aircraft_options_spec& o) {
  aero::aircraft::model_options m;
  m.vortex_core_fraction = o.vortex_core_fraction;
  m.thickness_sources = o.thickness_sources;
  m.fuselage_images = o.fuselage_images;
  m.body_sources = o.body_sources == body_source_kind::surface_tangency
                       ? aero::aircraft::body_source_method::surface_tangency
                       : aero::aircraft::body_source_method::slender_body;
  m.body_segments = o.body_segments;
  m.validate("aircraft.options");
  return m;
}

STORESEP_DECL aero::carriage_placement make_carriage_placement(const carriage_spec& c) {
  aero::carriage_placement p;
  if (c.cg_A) p.cg_A = Eigen::Vector3d((*c.cg_A)[0], (*c.cg_A)[1], (*c.cg_A)[2]);
  p.attitude_AB = quaternion_from_euler(c.psi, c.theta, c.phi);
  return p;
}

STORESEP_DECL void check_carriage_clearance(const case_spec& c) {
  if (!c.store.geometry || !c.aircraft || !c.carriage.cg_A) return;
  const geometry::store_geometry g = make_store_geometry(c.store);
  const aero::aircraft::aircraft_configuration a = make_aircraft(*c.aircraft);
  const aero::carriage_placement p = make_carriage_placement(c.carriage);
  const Eigen::Matrix3d R_AB = p.attitude_AB.toRotationMatrix();
  geometry::placed_store_body body{&g.body, p.cg_A + R_AB * Eigen::Vector3d(c.store.cg_from_nose, 0, 0),
                                   R_AB * Eigen::Vector3d(-1, 0, 0)};
  geometry::require_carriage_clearance(body, a.surfaces, "carriage.cg_A");
}

namespace detail {
STORESEP_DECL std::string fixed_text(double v, int digits) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(digits);
  os << v;
  return os.str();
}

}  // namespace detail
STORESEP_DECL aero_build slender_body_model::build(const settings_type&, const case_spec& c,
                                                   const flight_condition<double>& fc) {
  slender_body_build b = build_slender_body(c, fc);
  return {std::move(b.aero), std::move(b.warnings), b.critical_mach, std::move(b.description)};
}

STORESEP_DECL std::optional<std::string> critical_mach_warning(double mach, const aero::aircraft::critical_mach_estimate& e) {
  return aero::aircraft::compressibility_warning(e, mach);  // the library's text, also in run_result::warnings
}

namespace detail {
/// The slender body in a grid tabulating `field` (the lattice's or the panel solution's), refined
/// along the store's path (see build_slender_body.hpp).
template <class Field>
void slender_body_on_grid(slender_body_build& out, Field field, geometry::store_geometry g, const slender_body_spec& s,
                          const case_spec& c, const aero::carriage_placement& carriage,
                          const aero::slender_body_options& o, double V, const std::string& what,
                          const std::string& direct_model, const std::string& model_text) {
  const double length = g.body.length();
  const flowfield_spec& f = s.flowfield;
  const aero::aircraft::grid_box box =
      aero::aircraft::store_path_box(carriage.cg_A, length, f.drop_distance, f.lateral_half_width, f.aft_drift, f.margin);
  using grid_t = aero::aircraft::flowfield_grid<Field>;
  // The node budget is checked on the uniform starting grid BEFORE it is sampled (each node is
  // a direct flowfield evaluation: a 1 cm spacing would run for tens of minutes).
  Eigen::Array3i uniform;
  try {
    uniform = grid_t::uniform_nodes(box, f.spacing);
  } catch (const invalid_input& e) {
    throw invalid_input("aero.flowfield.spacing", storesep::detail::to_text(f.spacing), e.expected(),
                        "raise the spacing (0.1 m is typical) or reduce drop_distance, lateral_half_width, aft_drift, margin");
  }
  const double start_count = uniform.cast<double>().prod();
  if (start_count > f.max_nodes)
    throw invalid_input("aero.flowfield.spacing", storesep::detail::to_text(f.spacing),
                        "a spacing whose uniform starting grid (" + storesep::detail::to_text(start_count) +
                            " nodes) fits aero.flowfield.max_nodes = " + storesep::detail::to_text(f.max_nodes),
                        "raise the spacing or max_nodes");
  grid_t grid(std::move(field), box, f.spacing);
  const std::size_t start_nodes = grid.node_count();
  // The store's load points over the path (store_path_samples.hpp), from the same geometry.
  const aero::slender_body_aero<double, aero::uniform_flowfield> probe(g, s.axial_force_coefficient, carriage,
                                                                       aero::uniform_flowfield(V), o);
  aero::store_path_extent extent{f.drop_distance, f.lateral_half_width, f.aft_drift};
  const auto budget = static_cast<std::size_t>(f.max_nodes);
  if (budget < start_nodes)
    throw invalid_input("aero.flowfield.max_nodes", storesep::detail::to_text(f.max_nodes),
                        "at least the uniform starting grid's " + std::to_string(start_nodes) + " nodes",
                        "raise max_nodes or the spacing");
  const aero::path_refinement pr = aero::refine_along_path(grid, probe, c.store.cg_from_nose, carriage, extent,
                                                           path_poses, f.path_tolerance * V, budget);
  const aero::aircraft::grid_refinement& r = pr.last;
  const aero::aircraft::grid_error& held_out = pr.held_out;
  const Eigen::Array3i n = grid.nodes();
  auto pct = [&](double e) { return detail::fixed_text(100.0 * e / V, 2); };
  const double worst = std::max(r.error.max, held_out.max);
  if (!pr.tolerance_met)
    out.warnings.push_back(
        "the flowfield grid's error at the store's load points along the path is " + pct(worst) +
        " % of V, above aero.flowfield.path_tolerance " + detail::fixed_text(100.0 * f.path_tolerance, 2) + " % (" +
        (r.budget_reached    ? "node budget aero.flowfield.max_nodes " + std::to_string(budget) + " reached"
         : r.tolerance_met ? "at poses between the refinement's samples, after " + std::to_string(pr.rounds) + " rounds"
                           : "refinement stopped at the minimum spacing") +
        "): raise max_nodes, or use flowfield \"" + direct_model + "\" (direct evaluation)");
  out.aero = aero::slender_body_aero<double, grid_t>(std::move(g), s.axial_force_coefficient, carriage,
                                                     std::make_shared<const grid_t>(std::move(grid)), o);
  out.description = "slender body (report 002) in " + what + " through a precomputed grid (" +
                    std::to_string(n.x()) + " x " + std::to_string(n.y()) + " x " + std::to_string(n.z()) + " = " +
                    std::to_string(n.prod()) + " nodes, refined from " + std::to_string(start_nodes) +
                    " at spacing " + detail::fixed_text(f.spacing, 3) + " m in " + std::to_string(r.passes) +
                    " passes, " + std::to_string(pr.rounds) + " rounds; measured error at the store's " +
                    std::to_string(r.error.points) + " load points over " + std::to_string(pr.steering_poses) +
                    " path poses: max " + pct(r.error.max) + " %, RMS " + pct(r.error.rms) +
                    " % of V (the uniform grid: max " + pct(pr.initial.max) + " %, RMS " + pct(pr.initial.rms) +
                    " %), at " + std::to_string(held_out.points) + " points of " + std::to_string(path_poses) +
                    " other poses max " + pct(held_out.max) +
                    " %, RMS " + pct(held_out.rms) + " %; tolerance " + detail::fixed_text(100.0 * f.path_tolerance, 2) +
                    " % (refined to 80 % of it)" + (r.budget_reached ? ", node budget reached" : "") + "; " + model_text + ")";
}
}  // namespace detail

STORESEP_DECL slender_body_build build_slender_body(const case_spec& c, const flight_condition<double>& fc) {
  const slender_body_spec& s = std::get<slender_body_spec>(c.aero);
  const slender_body_options_spec& so = s.options;
  geometry::store_geometry g = make_store_geometry(c.store);
  const aero::carriage_placement carriage = make_carriage_placement(c.carriage);
  aero::slender_body_options o;
  o.gauss_points_per_segment = so.gauss_points_per_segment;
  o.afterbody = so.afterbody == afterbody_kind::none_aft_of_max_area ? aero::store::afterbody_loading::none_aft_of_max_area
                                                                    : aero::store::afterbody_loading::slender_body_to_base;
  o.buoyancy = so.buoyancy;
  o.rotation_terms = so.rotation_terms;
  o.fin_body_interference = so.fin_body_interference;
  o.viscous.enabled = so.viscous_crossflow;
  if (so.crossflow_eta) o.viscous.eta = *so.crossflow_eta;
  o.viscous.jorgensen_cos_half_alpha = so.jorgensen_cos_half_alpha;

  slender_body_build out;
  const auto t0 = std::chrono::steady_clock::now();
  const double V = fc.airspeed, alpha = fc.angle_of_attack, beta = fc.sideslip;
  if (s.flowfield.model == flowfield_kind::uniform) {
    out.aero = aero::slender_body_aero<double, aero::uniform_flowfield>(std::move(g), s.axial_force_coefficient, carriage,
                                                                        aero::uniform_flowfield(V), o);
    out.description = "slender body (report 002) in the freestream alone (flowfield \"uniform\")";
    return out;
  }
  const double mach = fc.mach();
  if (!(mach < 1.0))
    throw invalid_input("flight.mach", storesep::detail::to_text(mach), "a subsonic freestream (M < 1)",
                        "the aircraft flowfield (report 002) is a subsonic method");
  if (s.flowfield.uses_full_potential()) {
    // Report 000's coupled full-potential field (build_full_potential.hpp), directly or through the grid.
    full_potential_build fpb = make_full_potential_flowfield(c, fc);
    for (std::string& w : fpb.warnings) out.warnings.push_back(std::move(w));
    const std::string what = "the aircraft's coupled full-potential flowfield (report 000)";
    if (s.flowfield.model == flowfield_kind::full_potential) {
      out.aero = aero::slender_body_aero<double, aero::full_potential::field_panel_flowfield>(
          std::move(g), s.axial_force_coefficient, carriage, std::move(*fpb.field), o);
      out.description = "slender body (report 002) in " + what + ", evaluated directly (" + fpb.description + ")";
    } else {
      detail::slender_body_on_grid(out, std::move(*fpb.field), std::move(g), s, c, carriage, o, V, what,
                                   "full_potential", fpb.description);
    }
    out.setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out.description += "; set up in " + detail::fixed_text(out.setup_seconds, 3) + " s";
    return out;
  }
  if (s.flowfield.uses_panels()) {
    // The aircraft's 3-D panel solution (aero/panel/panel_flowfield.hpp), directly or through the grid.
    const panel_solver_spec ps = s.flowfield.panel_settings();
    const std::shared_ptr<const aero::panel::panel_method> method = aero::panel::aircraft_panel_method(
        make_aircraft(*c.aircraft), mach, make_paneling_options(ps), make_panel_method_options(ps));
    aero::panel::panel_flowfield field(method, V, alpha, beta);
    for (std::string& w : aero::panel::flowfield_validity_warnings(field, mach)) out.warnings.push_back(std::move(w));
    const std::string panels = std::to_string(method->mesh().panel_count()) + " aircraft panels, factorised at M " +
                               detail::fixed_text(mach, 3) + ", aircraft alpha " +
                               detail::fixed_text(alpha * 180.0 / std::numbers::pi, 2) + " deg";
    if (s.flowfield.model == flowfield_kind::panel) {
      out.aero = aero::slender_body_aero<double, aero::panel::panel_flowfield>(std::move(g), s.axial_force_coefficient,
                                                                                carriage, std::move(field), o);
      out.description = "slender body (report 002) in the aircraft's 3-D panel flowfield, evaluated directly (" + panels + ")";
    } else {
      detail::slender_body_on_grid(out, std::move(field), std::move(g), s, c, carriage, o, V,
                                   "the aircraft's 3-D panel flowfield", "panel", panels);
    }
    out.setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out.description += "; set up in " + detail::fixed_text(out.setup_seconds, 3) + " s";
    return out;
  }
  const aero::aircraft::aircraft_configuration config = make_aircraft(*c.aircraft);
  const aero::aircraft::aircraft_model model(config, mach, make_aircraft_options(c.aircraft->options));
  aero::aircraft::aircraft_flowfield field = model.flowfield(V, alpha, beta);
  const aero::aircraft::critical_mach_estimate e = aero::aircraft::estimate_critical_mach(field);
  out.critical_mach = e.mach_critical;
  if (auto w = critical_mach_warning(mach, e)) out.warnings.push_back(*w);
  const std::string lattice = std::to_string(model.unknowns()) + " lattice unknowns, factorised at M " +
                              detail::fixed_text(mach, 3) + ", aircraft alpha " +
                              detail::fixed_text(alpha * 180.0 / std::numbers::pi, 2) + " deg";
  if (s.flowfield.model == flowfield_kind::vortex_lattice) {
    out.aero = aero::slender_body_aero<double, aero::aircraft::aircraft_flowfield>(
        std::move(g), s.axial_force_coefficient, carriage, std::move(field), o);
    out.description = "slender body (report 002) in the vortex-lattice flowfield, evaluated directly (" + lattice + ")";
  } else {
    detail::slender_body_on_grid(out, std::move(field), std::move(g), s, c, carriage, o, V,
                                 "the vortex-lattice flowfield", "vortex_lattice", lattice);
  }
  out.setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.description += "; set up in " + detail::fixed_text(out.setup_seconds, 3) + " s";
  return out;
}

}  // namespace storesep::io::case_file
