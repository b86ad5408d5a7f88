#pragma once
// storesep_run --vtk DIR: the paneled configuration of a case with the 3-D panel method (aero model
// "panel", or the slender-body flowfield "panel" / a grid with "source": "panel") at carriage, as a
// surface file ParaView opens (io/output/vtk_surface.hpp): DIR/panel_carriage.vtk with the cell
// fields Cp (isentropic when M > 0; thin sheets: ΔCp), Cp_linear, mu, sigma and velocity (the air
// relative to the surface, A axes [m/s]), and the wake strips (a, b, b − L x̂, a − L x̂) behind every
// trailing-edge segment, their doublet as mu. Aero model "panel": the aircraft and the store solved
// together at the carriage pose; the panel flowfield: the aircraft alone (the slender-body store is
// not paneled).

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "storesep/aero/flowfield/aircraft_axes.hpp"
#include "storesep/aero/panel/panel_flowfield.hpp"
#include "storesep/io/case_file/build.hpp"
#include "storesep/io/case_file/build_panel.hpp"
#include "storesep/io/case_file/build_slender_body.hpp"
#include "storesep/io/output/vtk_surface.hpp"

namespace storesep::examples {

/// Whether the case uses the panel method (the store-load model or the aircraft's flowfield).
inline bool uses_panel_method(const io::case_file::case_spec& c) {
  if (std::holds_alternative<io::case_file::panel_aero_spec>(c.aero)) return true;
  const auto* sb = std::get_if<io::case_file::slender_body_spec>(&c.aero);
  return sb && sb->flowfield.uses_panels();
}

/// The wake strips of a mesh's trailing edges, length L along −x (physical frame).
inline std::vector<io::output::vtk_quad> wake_quads(const aero::panel::surface_mesh& m, double L) {
  std::vector<io::output::vtk_quad> out;
  const Eigen::Vector3d aft(-L, 0, 0);
  for (const aero::panel::component& c : m.components)
    for (const aero::panel::trailing_edge_segment& t : c.trailing_edge) {
      const Eigen::Vector3d a = m.vertices[static_cast<std::size_t>(t.vertex_a)];
      const Eigen::Vector3d b = m.vertices[static_cast<std::size_t>(t.vertex_b)];
      out.push_back({a, b, b + aft, a + aft});
    }
  return out;
}

/// Writes DIR/panel_carriage.vtk (see the file comment); returns the file written.
/// @throws invalid_input for a case without the panel method, or as the model's build does.
inline std::filesystem::path write_panel_vtk(const io::case_file::case_spec& c, const std::filesystem::path& dir) {
  using namespace io::case_file;
  namespace panel = aero::panel;
  if (!uses_panel_method(c))
    throw invalid_input("--vtk", "aero model \"" + std::string(aero_model_name(c.aero)) + "\"",
                        "a case with the 3-D panel method: aero model \"panel\", or aero model \"slender_body\" with "
                        "flowfield \"panel\" (or a grid with \"source\": \"panel\")");
  const flight_condition<double> fc = build_flight(c.flight);
  panel::surface_mesh mesh;
  panel::panel_solution s;
  double wake = 0;
  if (std::holds_alternative<panel_aero_spec>(c.aero)) {
    const auto model = make_panel_aero(c, fc);
    const panel::store_pose pose = model->carriage_pose(fc.angle_of_attack, fc.sideslip);
    panel::onset_flow onset;
    onset.freestream_A = aero::freestream_in_aircraft_axes(fc.airspeed, fc.angle_of_attack, fc.sideslip);
    onset.store_cg_A = pose.cg_A;
    s = model->system().solve(pose, onset);
    mesh = model->system().merged_mesh(pose);
    wake = model->system().wake_length();
  } else {
    const panel_solver_spec ps = std::get<slender_body_spec>(c.aero).flowfield.panel_settings();
    const auto method = panel::aircraft_panel_method(make_aircraft(*c.aircraft), fc.mach(), make_paneling_options(ps),
                                                     make_panel_method_options(ps));
    const panel::panel_flowfield f(method, fc.airspeed, fc.angle_of_attack, fc.sideslip);
    s = f.solution();
    mesh = method->mesh();
    wake = method->options().wake_length > 0 ? method->options().wake_length : panel::detail::default_wake_length(mesh);
  }
  const std::vector<io::output::vtk_quad> wakes = wake_quads(mesh, wake);
  const std::size_t n = mesh.panel_count(), nw = wakes.size();
  auto scalar = [&](const char* name, const Eigen::VectorXd& v, const Eigen::VectorXd* on_wakes = nullptr) {
    io::output::vtk_cell_field f{name, 1, std::vector<double>(v.data(), v.data() + v.size())};
    if (on_wakes) f.values.insert(f.values.end(), on_wakes->data(), on_wakes->data() + on_wakes->size());
    return f;
  };
  std::vector<io::output::vtk_cell_field> fields{scalar("Cp", s.pressure_coefficient),
                                                 scalar("Cp_linear", s.pressure_coefficient_linear),
                                                 scalar("mu", s.doublet, &s.wake_doublet), scalar("sigma", s.source)};
  io::output::vtk_cell_field v{"velocity", 3, {}};
  v.values.reserve(3 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) v.values.push_back(s.surface_velocity(k, static_cast<Eigen::Index>(i)));
  fields.push_back(std::move(v));
  (void)nw;
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "panel_carriage.vtk";
  io::output::write_vtk_surface(file, mesh, fields, wakes);
  return file;
}

}  // namespace storesep::examples
