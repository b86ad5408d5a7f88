#pragma once
/// @file
/// Aero model "slender_body" of a case file: report 002's slender-body store loads
/// (aero/slender_body_aero.hpp) on the store's geometry (`store.geometry`), in the freestream
/// or the parent aircraft's flowfield (`aircraft`, `carriage.cg_A`): the vortex lattice, its grid,
/// or the aircraft's 3-D panel solution (`"model": "panel"`, or a grid with `"source": "panel"`,
/// `"panel"` holding the solver's settings, aero/panel.hpp). `"CA"` is the one
/// aerodynamic input; `"options"` and `"flowfield"` are nested objects with their own listings.
/// Built by build_slender_body.hpp.

#include <cmath>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>

#include "storesep/io/case_file/aero/panel.hpp"
#include "storesep/io/case_file/aero/shared.hpp"

namespace storesep::io::case_file {

/// Where the slender-body model takes the aircraft's perturbation velocity from.
enum class flowfield_kind { uniform, vortex_lattice, grid, panel };

/// The flowfield a grid tabulates (`"source"`): report 002's vortex lattice, or the aircraft's
/// 3-D panel solution (aero/panel/panel_flowfield.hpp).
enum class flowfield_source { vortex_lattice, panel };

struct flowfield_spec {
  flowfield_kind model = flowfield_kind::grid;
  // grid: node spacing and the box around the store's path (`store_path_box`) [m]
  double spacing = 0.1;
  double drop_distance = 1.0, lateral_half_width = 0.3, aft_drift = 0.5, margin = 0.1;
  // grid refinement: the measured error at the store's load points along the path at most
  // path_tolerance × V∞, within max_nodes nodes (flowfield_grid.hpp, store_path_samples.hpp)
  double path_tolerance = 0.01;
  double max_nodes = 1.5e6;
  // "panel", and a grid with "source": "panel": the panel solver's settings (absent: defaults)
  flowfield_source source = flowfield_source::vortex_lattice;
  std::optional<panel_solver_spec> panel{};
  bool operator==(const flowfield_spec&) const = default;

  /// The panel solver's settings of a panel flowfield (its defaults when not given).
  panel_solver_spec panel_settings() const { return panel.value_or(panel_solver_spec{}); }
  /// The flowfield is the aircraft's panel solution (directly or through the grid).
  bool uses_panels() const {
    return model == flowfield_kind::panel || (model == flowfield_kind::grid && source == flowfield_source::panel);
  }

  template <class Archive>
  void serialize(Archive& a) {
    using schema::dimension, schema::positive, schema::non_negative;
    a.choice("model", model,
             {{"uniform", flowfield_kind::uniform},
              {"vortex_lattice", flowfield_kind::vortex_lattice},
              {"grid", flowfield_kind::grid},
              {"panel", flowfield_kind::panel}});
    if (model == flowfield_kind::panel) {
      a.maybe_object("panel", panel, "an object of panel-solver settings {\"paneling\", \"far_field_factor\", ...}");
      return;
    }
    if (model != flowfield_kind::grid) return;  // the grid keys are for the grid alone
    a.optional("spacing", spacing, dimension::length, positive, "a grid node spacing > 0");
    a.optional("drop_distance", drop_distance, dimension::length, positive, "a drop distance > 0");
    a.optional("lateral_half_width", lateral_half_width, dimension::length, non_negative, "a half-width >= 0");
    a.optional("aft_drift", aft_drift, dimension::length, non_negative, "an aft drift >= 0");
    a.optional("margin", margin, dimension::length, non_negative, "a margin >= 0");
    a.optional("path_tolerance", path_tolerance, dimension::dimensionless,
               [](double v) { return std::isfinite(v) && v >= 1e-5 && v <= 0.5; },
               "the grid's largest allowed error at the store's load points along the path, "
               "as a fraction of V (e.g. 0.01 = 1 %), in [1e-5, 0.5]");
    a.optional("max_nodes", max_nodes, dimension::dimensionless,
               [](double v) { return std::isfinite(v) && v >= 8 && v <= 2e7 && std::floor(v) == v; },
               "a whole node budget for the grid's refinement, 8 to 2e7");
    // Written only when not the lattice, so that a lattice grid's written spec is as before.
    if (Archive::reading || source != flowfield_source::vortex_lattice)
      a.choice("source", source, {{"vortex_lattice", flowfield_source::vortex_lattice}, {"panel", flowfield_source::panel}});
    if (source == flowfield_source::panel)
      a.maybe_object("panel", panel, "an object of panel-solver settings {\"paneling\", \"far_field_factor\", ...}");
  }
};

namespace detail {
class schema_writer;  // detail/schema_archives.hpp
}

/// `"flowfield"`: optional, its unknown keys refused "for this flowfield model", a bad model
/// name answered with what each one means (impl/parse_slender_body.ipp); written by its listing.
struct flowfield_codec {
  STORESEP_DECL static void read(object_reader& r, std::string_view key, flowfield_spec& v);
  template <class Json, class Writer = detail::schema_writer>
  static void write(Json& j, std::string_view key, const flowfield_spec& v) {
    j[std::string(key)] = Writer::written(v);
  }
};

/// `"gauss_points_per_segment"`: a whole number from 1 to 16 (impl/parse_slender_body.ipp).
struct gauss_points_codec {
  STORESEP_DECL static void read(object_reader& r, std::string_view key, int& v);
  template <class Json>
  static void write(Json& j, std::string_view key, const int& v) {
    j[std::string(key)] = v;
  }
};

enum class afterbody_kind { none_aft_of_max_area, slender_body_to_base };

/// `"options"` of the slender-body model (aero/slender_body_aero.hpp slender_body_options).
struct slender_body_options_spec {
  bool viscous_crossflow = true;
  std::optional<double> crossflow_eta;  ///< η; absent: Jorgensen's Fig. 4 value
  bool jorgensen_cos_half_alpha = true;
  bool buoyancy = true, rotation_terms = true, fin_body_interference = true;
  int gauss_points_per_segment = 6;
  afterbody_kind afterbody = afterbody_kind::none_aft_of_max_area;
  bool operator==(const slender_body_options_spec&) const = default;

  template <class Archive>
  void serialize(Archive& a) {
    a.flag("viscous_crossflow", viscous_crossflow);
    a.maybe("crossflow_eta", crossflow_eta, schema::dimension::dimensionless,
            [](double v) { return std::isfinite(v) && v > 0.0 && v <= 1.0; }, "0 < eta <= 1");
    a.flag("jorgensen_cos_half_alpha", jorgensen_cos_half_alpha);
    a.flag("buoyancy", buoyancy);
    a.flag("rotation_terms", rotation_terms);
    a.flag("fin_body_interference", fin_body_interference);
    a.custom("gauss_points_per_segment", gauss_points_per_segment, gauss_points_codec{});
    a.choice("afterbody", afterbody,
             {{"none_aft_of_max_area", afterbody_kind::none_aft_of_max_area},
              {"slender_body_to_base", afterbody_kind::slender_body_to_base}});
  }
};

/// Report 002's slender-body store loads: CA is the one input.
struct slender_body_spec {
  double axial_force_coefficient = 0;  ///< CA
  slender_body_options_spec options{};
  flowfield_spec flowfield{};
  std::optional<damping_spec> damping;  ///< only with options.rotation_terms false
  bool operator==(const slender_body_spec&) const = default;

  template <class Archive>
  void serialize(Archive& a) {
    a.required("CA", axial_force_coefficient, schema::dimension::dimensionless, schema::finite,
               "the axial-force coefficient CA (report 002's one aerodynamic input), finite");
    a.optional_object("options", options, "an object of slender-body options");
    a.custom("flowfield", flowfield, flowfield_codec{});
    list_damping(a, damping);
  }
};

struct slender_body_model {
  using settings_type = slender_body_spec;
  STORESEP_DECL static aero_build build(const settings_type& s, const case_spec& c, const flight_condition<double>& fc);
  /// The store's geometry; the aircraft and the carriage CG for an aircraft flowfield; no
  /// damping on top of the model's rotation terms.
  STORESEP_DECL static void check(const settings_type& s, const case_spec& c);
  /// ", CA ..." on the summary line.
  STORESEP_DECL static void describe(std::ostream& out, const settings_type& s);
};

}  // namespace storesep::io::case_file
