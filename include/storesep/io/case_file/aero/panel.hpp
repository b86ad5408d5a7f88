#pragma once
/// @file
/// Aero model "panel" of a case file: the store's loads from the 3-D panel method
/// (aero/panel/panel_aero.hpp): store and aircraft (`aircraft`, `carriage.cg_A`) paneled and
/// solved together at every pose, the surface pressure integrated over the store's panels about
/// the CG, plus the axial force from `"CA"` (report 002's one axial-force input, as
/// "slender_body"). The panel solver's own settings (`panel_solver_spec`: paneling, far-field
/// factor, pressure Kutta condition, threads) are shared with the slender-body flowfield
/// `"model": "panel"` (aero/slender_body.hpp). Built by impl/build_panel.ipp.
///
/// JSON:
///   "aero": {"model": "panel", "CA": 0.3,
///            "paneling": {"body": {"axial": 40, "circumferential": 24},
///                         "surface": {"chordwise": 12, "spanwise": 0},
///                         "fins": {"thick": false, "thickness_ratio": 0.06, "chordwise": 6, "spanwise": 4}},
///            "far_field_factor": 5, "pressure_kutta": false, "cp": "isentropic", "threads": 0}
/// every key but "CA" optional (the defaults of aero/panel/paneling.hpp and panel_method.hpp).

#include <cmath>
#include <iosfwd>
#include <string>
#include <string_view>

#include "storesep/io/case_file/aero/shared.hpp"

namespace storesep::io::case_file {

/// Reads a whole number in [lo, hi] at `key` (absent: `v` unchanged); the message names the key,
/// the value and the range (impl/build_panel.ipp).
STORESEP_DECL void read_bounded_count(object_reader& r, std::string_view key, int lo, int hi, int& v);

/// A whole number in [Lo, Hi] (the panel counts and the thread count).
template <int Lo, int Hi>
struct bounded_count_codec {
  static void read(object_reader& r, std::string_view key, int& v) { read_bounded_count(r, key, Lo, Hi, v); }
  template <class Json>
  static void write(Json& j, std::string_view key, const int& v) {
    j[std::string(key)] = v;
  }
  static std::string text(const int& v) { return std::to_string(v); }
};

/// `"paneling.body"`: panels along and around a body of revolution (aero/panel/paneling.hpp body_paneling).
struct panel_body_paneling_spec {
  int axial = 40;
  int circumferential = 24;
  bool operator==(const panel_body_paneling_spec&) const = default;
  template <class Archive>
  void serialize(Archive& a) {
    a.custom("axial", axial, bounded_count_codec<4, 2000>{});
    a.custom("circumferential", circumferential, bounded_count_codec<4, 720>{});
  }
};

/// `"paneling.surface"`: panels of a lifting surface (surface_paneling; spanwise 0: the
/// surface's own `spanwise_panels`).
struct panel_surface_paneling_spec {
  int chordwise = 12;  ///< per side, cosine-spaced
  int spanwise = 0;
  bool operator==(const panel_surface_paneling_spec&) const = default;
  template <class Archive>
  void serialize(Archive& a) {
    a.custom("chordwise", chordwise, bounded_count_codec<2, 200>{});
    a.custom("spanwise", spanwise, bounded_count_codec<0, 1000>{});
  }
};

/// `"paneling.fins"`: the store's fins, thin sheets or thick (closed) plates (fin_paneling).
struct panel_fin_paneling_spec {
  bool thick = false;
  double thickness_ratio = 0.06;
  int chordwise = 6;
  int spanwise = 4;
  bool operator==(const panel_fin_paneling_spec&) const = default;
  template <class Archive>
  void serialize(Archive& a) {
    a.flag("thick", thick);
    a.optional("thickness_ratio", thickness_ratio, schema::dimension::dimensionless,
               [](double v) { return std::isfinite(v) && v > 0.0 && v <= 0.2; },
               "a thick fin's thickness ratio t/c (NACA 00xx) in (0, 0.2]");
    a.custom("chordwise", chordwise, bounded_count_codec<2, 200>{});
    a.custom("spanwise", spanwise, bounded_count_codec<1, 1000>{});
  }
};

struct panel_paneling_spec {
  panel_body_paneling_spec body{};
  panel_surface_paneling_spec surface{};
  panel_fin_paneling_spec fins{};
  bool operator==(const panel_paneling_spec&) const = default;
  template <class Archive>
  void serialize(Archive& a) {
    a.optional_object("body", body, "an object {\"axial\", \"circumferential\"} of body panel counts");
    a.optional_object("surface", surface, "an object {\"chordwise\", \"spanwise\"} of lifting-surface panel counts");
    a.optional_object("fins", fins, "an object {\"thick\", \"thickness_ratio\", \"chordwise\", \"spanwise\"}");
  }
};

/// The panel solver's settings (aero/panel/panel_method.hpp panel_method_options, paneling.hpp
/// paneling_options), listed in the aero model "panel" and in the slender-body flowfield "panel".
struct panel_solver_spec {
  panel_paneling_spec paneling{};
  double far_field_factor = 5.0;  ///< influence.hpp default_far_field_factor
  bool pressure_kutta = false;
  int threads = 0;  ///< 0: all cores (results bit-identical for any count)
  int max_panels = 8000;  ///< the dense system's guard (panel_method_options::max_panels)
  bool operator==(const panel_solver_spec&) const = default;
  template <class Archive>
  void serialize(Archive& a) {
    a.optional_object("paneling", paneling, "an object {\"body\", \"surface\", \"fins\"} of panel counts");
    a.optional("far_field_factor", far_field_factor, schema::dimension::dimensionless,
               [](double v) { return std::isfinite(v) && v >= 1.0 && v <= 1000.0; },
               "the multipole switch distance in panel diameters, 1 to 1000 (influence.hpp)");
    a.flag("pressure_kutta", pressure_kutta);
    a.custom("threads", threads, bounded_count_codec<0, 1024>{});
    a.custom("max_panels", max_panels, bounded_count_codec<1, 40000>{});
  }
};

/// How the store's surface pressure is computed from the panel velocities.
enum class panel_cp_rule { isentropic, linear };

/// Aero model "panel": CA is the one input besides the solver's settings.
struct panel_aero_spec {
  double axial_force_coefficient = 0;  ///< CA
  panel_solver_spec solver{};
  panel_cp_rule cp = panel_cp_rule::isentropic;
  bool operator==(const panel_aero_spec&) const = default;

  template <class Archive>
  void serialize(Archive& a) {
    a.required("CA", axial_force_coefficient, schema::dimension::dimensionless, schema::finite,
               "the axial-force coefficient CA (the one aerodynamic input, as report 002), finite");
    solver.serialize(a);  // the solver's keys at the model's own level
    a.choice("cp", cp, {{"isentropic", panel_cp_rule::isentropic}, {"linear", panel_cp_rule::linear}});
  }
};

struct panel_model {
  using settings_type = panel_aero_spec;
  STORESEP_DECL static aero_build build(const settings_type& s, const case_spec& c, const flight_condition<double>& fc);
  /// The store's geometry, the aircraft and the carriage CG.
  STORESEP_DECL static void check(const settings_type& s, const case_spec& c);
  /// ", CA ..." on the summary line.
  STORESEP_DECL static void describe(std::ostream& out, const settings_type& s);
};

}  // namespace storesep::io::case_file
