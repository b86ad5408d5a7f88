#pragma once
/// @file
/// The paneled configuration: flat quadrilateral (and triangular) panels of constant source and
/// doublet strength, grouped in components (wing, pylon, fuselage, rack, store body, fins).
/// Design brief `full_potential.md` §5 stage 1; report 000 "Numerical Procedure" (flat panels,
/// constant μ).
///
/// Conventions
///  - Vertices in the axes of the mesh (aircraft axes A for the aircraft; store body axes B with
///    the origin at the CG for a store mesh, placed in A by `placed`), metres.
///  - A panel lists its vertices counter-clockwise seen from the fluid, so that
///    n = (v₂ − v₀) × (v₃ − v₁) / |…| points INTO THE FLUID (out of a closed body). A triangle
///    has `vertices[3] == -1` and n = (v₁ − v₀) × (v₂ − v₀) / |…|.
///  - A `closed` component bounds a volume of its own, or does so together with its host (an
///    attached component: a pylon under the wing, a thick fin on the store body, whose root is
///    left open and lies on the host's surface). A `thin` component is an open doublet sheet
///    (a thin fin or pylon); its normal gives its "upper" side.
///  - Every lifting component lists its trailing edge, one segment per wake strip: the wake
///    doublet of the strip is μ_upper − μ_lower (closed) or μ_sheet (thin): Morino's Kutta
///    condition.
///  - `neighbours[i][k]` is the panel across edge k (from vertex k to vertex k+1) of panel i, or
///    −1 across a free edge or a trailing-edge cut (μ jumps there: the surface gradient of μ must
///    not difference across it).

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace storesep::aero::panel {

/// How a component's panels are solved (design brief §5 stage 1).
enum class surface_type {
  closed,  ///< thick: sources σ = −V·n and doublets μ = φ, internal Dirichlet (report 000 eq. 6)
  thin,    ///< open sheet: doublets μ = Δφ only, flow tangency at the panel centroids
};

/// What a component is (sets its default paneling and which block it belongs to).
enum class component_role { wing, pylon, fuselage, rack, store_body, fin, other };

/// One wake strip's attachment to a trailing edge.
struct trailing_edge_segment {
  int upper = -1;     ///< panel on the upper (normal-side) surface at the edge; a thin sheet's edge panel
  int lower = -1;     ///< panel on the lower surface at the edge; −1 on a thin sheet
  int vertex_a = -1;  ///< the edge's end vertices, ordered so that the wake panel
  int vertex_b = -1;  ///< (a, b, b − L x̂, a − L x̂) has its normal on the upper side
};

struct component {
  std::string name;
  component_role role = component_role::other;
  surface_type type = surface_type::closed;
  bool on_store = false;  ///< moves with the store (the store block of the moving-store solver)
  int first_panel = 0, panel_count = 0;
  int first_vertex = 0, vertex_count = 0;
  int host = -1;  ///< the component whose surface closes this one's open root, or −1
  std::vector<trailing_edge_segment> trailing_edge;
};

struct surface_mesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 4>> panels;      ///< vertex indices; [3] = −1 for a triangle
  std::vector<std::array<int, 4>> neighbours;  ///< panel across edge k, −1 for none
  std::vector<component> components;

  std::size_t panel_count() const { return panels.size(); }
  /// Index of the component that owns panel i.
  int component_of(int panel) const {
    for (std::size_t c = 0; c < components.size(); ++c)
      if (panel >= components[c].first_panel && panel < components[c].first_panel + components[c].panel_count)
        return static_cast<int>(c);
    return -1;
  }
};

}  // namespace storesep::aero::panel
