#pragma once
/// @file
/// Aero model "slender_body" of a case file: report 002's slender-body store loads
/// (aero/slender_body_aero.hpp) on the store's geometry (`store.geometry`), in the freestream
/// or the parent aircraft's flowfield (`aircraft`, `carriage.cg_A`): the vortex lattice, its grid,
/// or the aircraft's 3-D panel solution (`"model": "panel"`, or a grid with `"source": "panel"`,
/// `"panel"` holding the solver's settings, aero/panel.hpp), or report 000's coupled
/// full-potential flowfield of the aircraft (`"model": "full_potential"`, or a grid with
/// `"source": "full_potential"`; its settings in `"full_potential"`, `full_potential_spec`
/// below; the panels' in `"panel"`). `"CA"` is the one
/// aerodynamic input; `"options"` and `"flowfield"` are nested objects with their own listings.
/// Built by build_slender_body.hpp.

#include <array>
#include <cmath>
#include <iosfwd>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include "storesep/io/case_file/aero/panel.hpp"
#include "storesep/io/case_file/aero/shared.hpp"

namespace storesep::io::case_file {

/// Where the slender-body model takes the aircraft's perturbation velocity from.
enum class flowfield_kind { uniform, vortex_lattice, grid, panel, full_potential };

/// The flowfield a grid tabulates (`"source"`): report 002's vortex lattice, the aircraft's
/// 3-D panel solution (aero/panel/panel_flowfield.hpp), or the coupled full-potential field
/// (aero/full_potential/field_panel_flowfield.hpp).
enum class flowfield_source { vortex_lattice, panel, full_potential };

/// `"full_potential.box"`: the field box's corners in aircraft axes A [length]; both required.
struct full_potential_box_spec {
  static constexpr double unset = std::numeric_limits<double>::quiet_NaN();
  std::array<double, 3> lower_A{unset, unset, unset}, upper_A{unset, unset, unset};
  bool operator==(const full_potential_box_spec& o) const {
    auto same = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
      for (int i = 0; i < 3; ++i)
        if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i])))) return false;
      return true;
    };
    return same(lower_A, o.lower_A) && same(upper_A, o.upper_A);
  }
  template <class Archive>
  void serialize(Archive& a) {
    a.triple("lower_A", lower_A, schema::dimension::length);
    a.triple("upper_A", upper_A, schema::dimension::length);
  }
};

/// `"full_potential.bias"`: Holst's upwind density bias (aero/full_potential/isentropic_density.hpp).
struct full_potential_bias_spec {
  double coefficient = 1.0;      ///< C
  double switching_mach = 0.95;  ///< M_c: the bias acts above this local Mach number
  bool operator==(const full_potential_bias_spec&) const = default;
  template <class Archive>
  void serialize(Archive& a) {
    using schema::dimension;
    a.optional("coefficient", coefficient, dimension::dimensionless,
               [](double v) { return std::isfinite(v) && v >= 0.0 && v <= 4.0; },
               "the bias coefficient C in [0, 4] (1: Holst's)");
    a.optional("switching_mach", switching_mach, dimension::dimensionless,
               [](double v) { return std::isfinite(v) && v >= 0.5 && v <= 1.5; },
               "the switching local Mach number M_c in [0.5, 1.5]");
  }
};

/// What a coupling that stops at its iteration budget does: refuse the run, or run on its last
/// iterate with the warning (a diverged coupling is always refused).
enum class full_potential_unconverged { error, warn };

/// `"flowfield": {"model": "full_potential", "full_potential": {...}}` (or a grid with
/// `"source": "full_potential"`): report 000's coupled method, the aircraft's panels plus the
/// field's nonlinear volume sources (aero/full_potential/field_panel_solver.hpp), solved once at
/// the flight condition. Built by impl/build_full_potential.ipp. JSON, every key optional:
///   "full_potential": {"box": {"lower_A": [x, y, z], "upper_A": [x, y, z]},   (absent: below)
///                      "margin": 1.0, "spacing": 0.25, "max_cells": 1e6,
///                      "bias": {"coefficient": 1, "switching_mach": 0.95}, "nonlinear": true,
///                      "band_newton": false, "band_picard_steps": 3, "relaxation": 0.6, "max_outer_iterations": 30, "load_tolerance": 1e-4,
///                      "unconverged": "error"}
/// The default box: the bounding box, in the solver frame S (x along the freestream), of the
/// aircraft's panels and of the store path's box (the grid's `store_path_box` keys), padded by
/// `margin` on every side; an explicit box: the bounding box in S of its 8 corners.
struct full_potential_spec {
  std::optional<full_potential_box_spec> box{};
  double margin = 1.0;     ///< [m] padding of the default box (physical, every side)
  double spacing = 0.25;   ///< h, the cell edge in stretched coordinates (physical βh × h × h) [m]
  double max_cells = 1e6;  ///< refused above (the band field needs about 0.6 kB a cell)
  full_potential_bias_spec bias{};
  bool nonlinear = true;   ///< false: the field's operator is linear (G ≡ 0: the panels' flowfield)
  /// The band field's solves by Newton–Krylov after 3 Picard steps (band_field.hpp "Newton"),
  /// instead of Picard alone; both converge to the same discrete field.
  bool band_newton = false;
  /// With band_newton: the Picard steps before the Newton steps of each band solve (0 to 10).
  /// At M 0.95 on the WL/AD wing with h 0.75 m and below, 3 Picard steps from the freestream
  /// run away at the upstream box face (local Mach 88 after 3), 1 does not
  /// (generic_store_release_fp.json's note).
  int band_picard_steps = 3;
  double relaxation = 0.6;          ///< ω of G ← G + ω (G_nl − G)
  int max_outer_iterations = 30;
  double load_tolerance = 1e-4;     ///< relative change of every aircraft load coefficient
  full_potential_unconverged unconverged = full_potential_unconverged::error;
  bool operator==(const full_potential_spec&) const = default;

  template <class Archive>
  void serialize(Archive& a) {
    using schema::dimension;
    a.maybe_object("box", box, "an object {\"lower_A\": [x, y, z], \"upper_A\": [x, y, z]} in aircraft axes");
    a.optional("margin", margin, dimension::length, [](double v) { return std::isfinite(v) && v >= 0.0 && v <= 100.0; },
               "a margin >= 0 and <= 100 m around the default box");
    a.optional("spacing", spacing, dimension::length, schema::positive, "a cell edge h > 0");
    a.optional("max_cells", max_cells, dimension::dimensionless,
               [](double v) { return std::isfinite(v) && v >= 64 && v <= 2e7 && std::floor(v) == v; },
               "a whole cell budget, 64 to 2e7 (about 0.6 kB a cell)");
    a.optional_object("bias", bias, "an object {\"coefficient\", \"switching_mach\"}");
    a.flag("nonlinear", nonlinear);
    a.flag("band_newton", band_newton);
    a.custom("band_picard_steps", band_picard_steps, bounded_count_codec<0, 10>{});
    a.optional("relaxation", relaxation, dimension::dimensionless,
               [](double v) { return std::isfinite(v) && v > 0.0 && v <= 1.0; },
               "an under-relaxation factor omega in (0, 1]");
    a.custom("max_outer_iterations", max_outer_iterations, bounded_count_codec<1, 500>{});
    a.optional("load_tolerance", load_tolerance, dimension::dimensionless,
               [](double v) { return std::isfinite(v) && v >= 1e-8 && v <= 0.1; },
               "a relative load tolerance in [1e-8, 0.1]");
    a.choice("unconverged", unconverged,
             {{"error", full_potential_unconverged::error}, {"warn", full_potential_unconverged::warn}});
  }
};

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
  // "full_potential", and a grid with "source": "full_potential" (absent: defaults)
  std::optional<full_potential_spec> full_potential{};
  bool operator==(const flowfield_spec&) const = default;

  /// The panel solver's settings of a panel flowfield (its defaults when not given).
  panel_solver_spec panel_settings() const { return panel.value_or(panel_solver_spec{}); }
  /// The flowfield is the aircraft's panel solution (directly or through the grid).
  bool uses_panels() const {
    return model == flowfield_kind::panel || (model == flowfield_kind::grid && source == flowfield_source::panel);
  }
  /// The flowfield is the coupled full-potential field (directly or through the grid).
  bool uses_full_potential() const {
    return model == flowfield_kind::full_potential ||
           (model == flowfield_kind::grid && source == flowfield_source::full_potential);
  }
  /// The full-potential settings (their defaults when not given).
  full_potential_spec full_potential_settings() const { return full_potential.value_or(full_potential_spec{}); }

  template <class Archive>
  void serialize(Archive& a) {
    using schema::dimension, schema::positive, schema::non_negative;
    a.choice("model", model,
             {{"uniform", flowfield_kind::uniform},
              {"vortex_lattice", flowfield_kind::vortex_lattice},
              {"grid", flowfield_kind::grid},
              {"panel", flowfield_kind::panel},
              {"full_potential", flowfield_kind::full_potential}});
    if (model == flowfield_kind::panel || model == flowfield_kind::full_potential) {
      a.maybe_object("panel", panel, "an object of panel-solver settings {\"paneling\", \"far_field_factor\", ...}");
      if (model == flowfield_kind::full_potential) list_full_potential(a);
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
      a.choice("source", source,
               {{"vortex_lattice", flowfield_source::vortex_lattice},
                {"panel", flowfield_source::panel},
                {"full_potential", flowfield_source::full_potential}});
    if (source == flowfield_source::panel || source == flowfield_source::full_potential)
      a.maybe_object("panel", panel, "an object of panel-solver settings {\"paneling\", \"far_field_factor\", ...}");
    if (source == flowfield_source::full_potential) list_full_potential(a);
  }

 private:
  template <class Archive>
  void list_full_potential(Archive& a) {
    a.maybe_object("full_potential", full_potential,
                   "an object of full-potential settings {\"box\", \"spacing\", \"bias\", \"relaxation\", ...}");
  }

 public:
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
