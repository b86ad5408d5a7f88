#pragma once
/// @file
/// Definitions of `band_field.hpp` (the compiled-once form: src/aero_full_potential_band_field.cpp).

#include "storesep/aero/full_potential/band_field.hpp"
#include "storesep/core/parallel_for.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace storesep::aero::full_potential {

namespace band_detail {

/// Squared distance from p to the triangle (a, b, c): the closest point by Voronoi regions
/// (Ericson, "Real-Time Collision Detection", 2005, §5.1.5); a degenerate (zero-area) triangle
/// by its three edges.
inline double segment_distance_squared(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).squaredNorm();
}

inline double triangle_distance_squared(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                        const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a;
  if (ab.cross(ac).squaredNorm() == 0.0)
    return std::min({segment_distance_squared(p, a, b), segment_distance_squared(p, b, c), segment_distance_squared(p, c, a)});
  const Eigen::Vector3d ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return ap.squaredNorm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return bp.squaredNorm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return (a + (d1 / (d1 - d3)) * ab - p).squaredNorm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return cp.squaredNorm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return (a + (d2 / (d2 - d6)) * ac - p).squaredNorm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
    return (b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b) - p).squaredNorm();
  const double denom = 1.0 / (va + vb + vc);
  return (a + ab * (vb * denom) + ac * (vc * denom) - p).squaredNorm();
}

}  // namespace band_detail

STORESEP_DECL band_field::band_field(const box_grid& grid, const std::vector<triangle>& surfaces,
                                     const band_field_settings& settings)
    : grid_(grid), s_(settings), gas_{settings.mach, settings.gamma} {
  settings.validate("band_field");
  beta_ = std::sqrt(1.0 - s_.mach * s_.mach);
  require(std::abs(grid.stretch() - beta_) <= 1e-12, "grid.stretch_mach", grid.settings().stretch_mach,
          "the flow's Mach number " + storesep::detail::to_text(s_.mach) +
              " (band_field: L_PG is the Laplacian in the grid's stretched coordinates)");
  require(!grid.symmetry(1), "grid.symmetry_y", true, "false (band_field: symmetry planes are not built)");
  require(!grid.symmetry(2), "grid.symmetry_z", true, "false (band_field: symmetry planes are not built)");
  const double cells = static_cast<double>(grid.count(0)) * grid.count(1) * grid.count(2);
  require(cells <= 2e7, "grid.spacing", grid.settings().spacing,
          "a box of at most 2e7 cells (this one has " + storesep::detail::to_text(cells) + ")");
  const Eigen::Vector3d h = grid.spacing(), origin = grid.lower();
  const double reach = s_.band_width * h.maxCoeff();
  // Each triangle's padded bounding box as cell-index ranges (clamped to the box), and the budget.
  std::vector<std::array<int, 6>> ranges(surfaces.size());
  double tests = 0.0;
  for (std::size_t t = 0; t < surfaces.size(); ++t) {
    for (int v = 0; v < 3; ++v)
      require(surfaces[t][static_cast<std::size_t>(v)].allFinite(), "band_field.surfaces[" + std::to_string(t) + "]",
              surfaces[t][static_cast<std::size_t>(v)].transpose(), "finite vertices [m]");
    Eigen::Vector3d lo = surfaces[t][0].cwiseMin(surfaces[t][1]).cwiseMin(surfaces[t][2]).array() - reach;
    Eigen::Vector3d hi = surfaces[t][0].cwiseMax(surfaces[t][1]).cwiseMax(surfaces[t][2]).array() + reach;
    double count = 1.0;
    for (int d = 0; d < 3; ++d) {
      // Centres origin + (i + ½) h_d within [lo, hi].
      const double a = std::ceil((lo[d] - origin[d]) / h[d] - 0.5), b = std::floor((hi[d] - origin[d]) / h[d] - 0.5);
      const double first = std::max(a, 0.0), last = std::min(b, grid.count(d) - 1.0);
      const bool hit = last >= first;  // (cast only then: a far triangle's indices overflow int)
      ranges[t][static_cast<std::size_t>(d)] = hit ? static_cast<int>(first) : 0;
      ranges[t][static_cast<std::size_t>(d + 3)] = hit ? static_cast<int>(last) : -1;
      count *= hit ? last - first + 1.0 : 0.0;
    }
    tests += count;
  }
  require(tests <= s_.classification_budget, "band_field.classification_budget", s_.classification_budget,
          "at least the " + storesep::detail::to_text(tests) + " cell–triangle distance tests of these surfaces (a coarser grid, or fewer or smaller triangles)");

  // The band: every cell centre within band_width h of a triangle.
  const int n = grid.cell_count();
  std::vector<unsigned char> band(static_cast<std::size_t>(n), 0);
  const double reach2 = reach * reach;
  for (std::size_t t = 0; t < surfaces.size(); ++t) {
    const auto& r = ranges[t];
    for (int k = r[2]; k <= r[5]; ++k)
      for (int j = r[1]; j <= r[4]; ++j)
        for (int i = r[0]; i <= r[3]; ++i) {
          const int c = grid.index(i, j, k);
          if (band[static_cast<std::size_t>(c)]) continue;
          if (band_detail::triangle_distance_squared(grid.centre(i, j, k), surfaces[t][0], surfaces[t][1], surfaces[t][2]) <= reach2)
            band[static_cast<std::size_t>(c)] = 1;
        }
  }
  band_count_ = static_cast<int>(std::count(band.begin(), band.end(), 1));
  // The unknowns: the flood fill from the box's boundary cells through non-band cells.
  kind_.assign(static_cast<std::size_t>(n), band_cell_kind::interior);
  std::vector<int> stack;
  auto visit = [&](int i, int j, int k) {
    if (!grid.inside(i, j, k)) return;
    const int c = grid.index(i, j, k);
    if (band[static_cast<std::size_t>(c)] || kind_[static_cast<std::size_t>(c)] == band_cell_kind::unknown) return;
    kind_[static_cast<std::size_t>(c)] = band_cell_kind::unknown;
    stack.push_back(c);
  };
  for (int k = 0; k < grid.count(2); ++k)
    for (int j = 0; j < grid.count(1); ++j)
      for (int i = 0; i < grid.count(0); ++i)
        if (i == 0 || j == 0 || k == 0 || i == grid.count(0) - 1 || j == grid.count(1) - 1 || k == grid.count(2) - 1) visit(i, j, k);
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    const auto [i, j, k] = grid.ijk(c);
    visit(i - 1, j, k);
    visit(i + 1, j, k);
    visit(i, j - 1, k);
    visit(i, j + 1, k);
    visit(i, j, k - 1);
    visit(i, j, k + 1);
  }
  unknown_of_.assign(static_cast<std::size_t>(n), -1);
  for (int c = 0; c < n; ++c)
    if (kind_[static_cast<std::size_t>(c)] == band_cell_kind::unknown) {
      unknown_of_[static_cast<std::size_t>(c)] = static_cast<int>(unknown_cells_.size());
      unknown_cells_.push_back(c);
    }
  require(!unknown_cells_.empty(), "band_field.surfaces", surfaces.size(),
          "surfaces that leave unknown cells in the box (the band covers every cell reached from the box boundary)");
  // The Dirichlet cells: band cells next to an unknown one (increasing cell index).
  std::vector<int> dirichlet_of(static_cast<std::size_t>(n), -1);
  for (int c = 0; c < n; ++c) {
    if (!band[static_cast<std::size_t>(c)]) continue;
    const auto [i, j, k] = grid.ijk(c);
    const std::array<std::array<int, 3>, 6> nb{{{i - 1, j, k}, {i + 1, j, k}, {i, j - 1, k}, {i, j + 1, k}, {i, j, k - 1}, {i, j, k + 1}}};
    for (const auto& m : nb)
      if (grid.inside(m[0], m[1], m[2]) && unknown_of_[static_cast<std::size_t>(grid.index(m[0], m[1], m[2]))] >= 0) {
        kind_[static_cast<std::size_t>(c)] = band_cell_kind::dirichlet;
        dirichlet_of[static_cast<std::size_t>(c)] = static_cast<int>(dirichlet_cells_.size());
        dirichlet_cells_.push_back(c);
        break;
      }
  }
  // Faces of the unknown cells, direction by direction (face (d, i, j, k) is the low face of
  // cell (i, j, k)); the box faces' values follow the Dirichlet cells' in this order.
  const int nu = unknown_count();
  cell_faces_.assign(static_cast<std::size_t>(6 * nu), -1);
  std::vector<Eigen::Vector3d> box_points;
  const int nd = dirichlet_count();
  for (int d = 0; d < 3; ++d) {
    const int fx = grid.count(0) + (d == 0), fy = grid.count(1) + (d == 1), fz = grid.count(2) + (d == 2);
    for (int k = 0; k < fz; ++k)
      for (int j = 0; j < fy; ++j)
        for (int i = 0; i < fx; ++i) {
          const int im = i - (d == 0), jm = j - (d == 1), km = k - (d == 2);
          const bool low_box = !grid.inside(im, jm, km), high_box = !grid.inside(i, j, k);
          const int cl = low_box ? -1 : grid.index(im, jm, km), ch = high_box ? -1 : grid.index(i, j, k);
          const int lo = cl >= 0 ? unknown_of_[static_cast<std::size_t>(cl)] : -1;
          const int hi = ch >= 0 ? unknown_of_[static_cast<std::size_t>(ch)] : -1;
          if (lo < 0 && hi < 0) continue;
          face f;
          f.lo = lo;
          f.hi = hi;
          f.cell_lo = cl;
          f.cell_hi = ch;
          f.dir = d;
          f.area = grid.face_area(d);
          f.distance = (low_box || high_box) ? 0.5 * h[d] : h[d];
          f.kappa = d == 0 ? beta_ * beta_ : 1.0;
          if (low_box || high_box) {
            Eigen::Vector3d centre = grid.node(i, j, k);
            centre[(d + 1) % 3] += 0.5 * h[(d + 1) % 3];
            centre[(d + 2) % 3] += 0.5 * h[(d + 2) % 3];
            f.value = nd + static_cast<int>(box_points.size());
            box_points.push_back(centre);
          } else if (lo < 0 || hi < 0) {
            f.value = dirichlet_of[static_cast<std::size_t>(lo < 0 ? cl : ch)];
          }
          const int id = static_cast<int>(faces_.size());
          if (lo >= 0) cell_faces_[static_cast<std::size_t>(6 * lo + 2 * d + 1)] = id;
          if (hi >= 0) cell_faces_[static_cast<std::size_t>(6 * hi + 2 * d)] = id;
          faces_.push_back(f);
        }
  }
  for (auto& f : faces_) {
    if (f.lo >= 0) f.upstream_lo = cell_faces_[static_cast<std::size_t>(6 * f.lo + 2 * f.dir)];
    if (f.hi >= 0) f.upstream_hi = cell_faces_[static_cast<std::size_t>(6 * f.hi + 2 * f.dir + 1)];
  }
  points_.resize(3, static_cast<Eigen::Index>(nd + static_cast<int>(box_points.size())));
  for (int q = 0; q < nd; ++q) {
    const auto [i, j, k] = grid.ijk(dirichlet_cells_[static_cast<std::size_t>(q)]);
    points_.col(q) = grid.centre(i, j, k);
  }
  for (std::size_t q = 0; q < box_points.size(); ++q) points_.col(nd + static_cast<Eigen::Index>(q)) = box_points[q];
  // The frozen-density operator's pattern, and each face's offsets into its values.
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(4 * faces_.size());
  for (const auto& f : faces_) {
    if (f.lo >= 0) t.emplace_back(f.lo, f.lo, 1.0);
    if (f.hi >= 0) t.emplace_back(f.hi, f.hi, 1.0);
    if (f.lo >= 0 && f.hi >= 0) {
      t.emplace_back(f.lo, f.hi, 1.0);
      t.emplace_back(f.hi, f.lo, 1.0);
    }
  }
  operator_.resize(nu, nu);
  operator_.setFromTriplets(t.begin(), t.end());
  operator_.makeCompressed();
  const double* base = operator_.valuePtr();
  auto offset = [&](int r, int c) { return static_cast<int>(&operator_.coeffRef(r, c) - base); };
  for (auto& f : faces_) {
    if (f.lo >= 0) f.value_ll = offset(f.lo, f.lo);
    if (f.hi >= 0) f.value_hh = offset(f.hi, f.hi);
    if (f.lo >= 0 && f.hi >= 0) {
      f.value_lh = offset(f.lo, f.hi);
      f.value_hl = offset(f.hi, f.lo);
    }
  }
}

STORESEP_DECL void band_field::require_values(const char* what) const {
  require(has_values_, std::string("band_field.") + what, "called before set_dirichlet_potentials",
          "the Dirichlet potentials set first");
}

STORESEP_DECL void band_field::set_dirichlet_potentials(const Eigen::VectorXd& phi) {
  require(phi.size() == points_.cols(), "band_field.dirichlet_potentials", phi.size(),
          "one potential per dirichlet_points() column (" + std::to_string(points_.cols()) + ")");
  for (Eigen::Index q = 0; q < phi.size(); ++q)
    require(std::isfinite(phi[q]), "band_field.dirichlet_potentials[" + std::to_string(q) + "]", phi[q],
            "a finite potential (at " + storesep::detail::to_text(points_.col(q).transpose()) + ")");
  values_ = phi;
  const int nu = unknown_count();
  Eigen::VectorXd freestream(nu);
  for (int a = 0; a < nu; ++a) {
    const auto [i, j, k] = grid_.ijk(unknown_cells_[static_cast<std::size_t>(a)]);
    freestream[a] = grid_.centre(i, j, k).x();
  }
  // The stop's scale: the residual of Φ = x with these values, plus 1e-4 of one x face's
  // freestream flux (so that undisturbed values, Φ = x, stop at round-off).
  const Eigen::VectorXd kept = has_values_ ? phi_ : freestream;
  phi_ = freestream;
  evaluate();
  reference_residual_ = residual_.norm() + 1e-4 * grid_.face_area(0);
  phi_ = kept;
  has_values_ = true;
  evaluate();
}

STORESEP_DECL void band_field::set_unknown_potentials(const Eigen::VectorXd& cell_potential) {
  require_values("set_unknown_potentials");
  require(cell_potential.size() == grid_.cell_count(), "band_field.unknown_potentials", cell_potential.size(),
          "one potential per box cell (" + std::to_string(grid_.cell_count()) + ")");
  for (int a = 0; a < unknown_count(); ++a) {
    const double v = cell_potential[unknown_cells_[static_cast<std::size_t>(a)]];
    require(std::isfinite(v), "band_field.unknown_potentials", v, "finite potentials at the unknown cells");
    phi_[a] = v;
  }
  evaluate();
}

// field_solver::evaluate's face gradient, centred velocity, face density and Holst bias, with
// every face's far side an unknown or a Dirichlet value (field_solver.hpp, R000 eqs. 13–14).
STORESEP_DECL void band_field::evaluate() {
  // Every loop writes only its own entries (faces or cells; the residual gathers each cell's six
  // faces), so the result is the same bit for bit for any `threads` (core/parallel_for.hpp).
  const int nu = unknown_count();
  const auto nf = static_cast<std::ptrdiff_t>(faces_.size());
  const int threads = s_.threads;
  constexpr std::ptrdiff_t chunk = 4096;
  gradient_.resize(faces_.size());
  velocity_.resize(static_cast<std::size_t>(nu));
  mach2_.resize(static_cast<std::size_t>(nu));
  rho_.resize(faces_.size());
  rho_biased_.resize(faces_.size());
  residual_.resize(nu);
  parallel_for(nf, threads, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
    for (std::ptrdiff_t i = begin; i < end; ++i) {
      const auto q = static_cast<std::size_t>(i);
      const face& f = faces_[q];
      const double lo = f.lo >= 0 ? phi_[f.lo] : values_[f.value];
      const double hi = f.hi >= 0 ? phi_[f.hi] : values_[f.value];
      gradient_[q] = (hi - lo) / f.distance;
    }
  }, chunk);
  parallel_for(nu, threads, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
    for (std::ptrdiff_t i = begin; i < end; ++i) {
      const auto a = static_cast<std::size_t>(i);
      Eigen::Vector3d v;
      for (std::size_t d = 0; d < 3; ++d)
        v[static_cast<Eigen::Index>(d)] = 0.5 * (gradient_[static_cast<std::size_t>(cell_faces_[6 * a + 2 * d])] +
                                                 gradient_[static_cast<std::size_t>(cell_faces_[6 * a + 2 * d + 1])]);
      velocity_[a] = v;
      mach2_[a] = gas_.local_mach_squared(v.squaredNorm());
    }
  }, chunk);
  const bool unsteady = unsteady_ && s_.nonlinear;
  if (unsteady) {  // Φ_t (BDF1) and the cell density of eq. 2 (the file comment, "Unsteady")
    phi_t_.assign(static_cast<std::size_t>(nu), 0.0);
    cell_rho_.assign(static_cast<std::size_t>(nu), 0.0);
    for (int a = 0; a < nu; ++a) {
      const std::size_t u = static_cast<std::size_t>(a);
      if (std::isfinite(previous_phi_[a])) phi_t_[u] = (phi_[a] - previous_phi_[a]) / time_step_;
      const double q2 = velocity_[u].squaredNorm() + 2.0 * phi_t_[u];
      cell_rho_[u] = gas_.density(q2);
      mach2_[u] = s_.mach * s_.mach * velocity_[u].squaredNorm() / gas_.sound_speed_squared(q2);
    }
  }
  if (!s_.nonlinear) {  // the linear limit: the operator is L_PG
    for (std::size_t q = 0; q < faces_.size(); ++q) rho_[q] = faces_[q].kappa;
    rho_biased_ = rho_;
  } else {
    parallel_for(nf, threads, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
      for (std::ptrdiff_t i = begin; i < end; ++i) {
        const auto q = static_cast<std::size_t>(i);
        const face& f = faces_[q];
        double q2 = gradient_[q] * gradient_[q];
        for (int t : {(f.dir + 1) % 3, (f.dir + 2) % 3}) {
          double sum = 0.0;
          int count = 0;
          for (int c : {f.lo, f.hi})
            if (c >= 0) {
              sum += velocity_[static_cast<std::size_t>(c)][t];
              ++count;
            }
          const double vt = sum / count;
          q2 += vt * vt;
        }
        if (unsteady) {  // the face's Φ_t: the mean of its unknown cells'
          double sum = 0.0;
          int count = 0;
          for (int c : {f.lo, f.hi})
            if (c >= 0) {
              sum += phi_t_[static_cast<std::size_t>(c)];
              ++count;
            }
          q2 += 2.0 * sum / count;
        }
        rho_[q] = gas_.density(q2);
      }
    }, chunk);
    parallel_for(nf, threads, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
      for (std::ptrdiff_t i = begin; i < end; ++i) {
        const auto q = static_cast<std::size_t>(i);
        const face& f = faces_[q];
        rho_biased_[q] = rho_[q];
        const bool forward = gradient_[q] >= 0.0;
        const int up_cell = forward ? f.lo : f.hi, up_face = forward ? f.upstream_lo : f.upstream_hi;
        if (up_cell < 0 || up_face < 0) continue;
        const double nu_bias = s_.bias.weight(mach2_[static_cast<std::size_t>(up_cell)]);
        if (nu_bias > 0.0) rho_biased_[q] = rho_[q] - nu_bias * (rho_[q] - rho_[static_cast<std::size_t>(up_face)]);
      }
    }, chunk);
  }
  // Net outflow per unknown: + the flux through its high face, − through its low face, per direction.
  parallel_for(nu, threads, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
    for (std::ptrdiff_t i = begin; i < end; ++i) {
      const auto a = static_cast<std::size_t>(i);
      double r = 0.0;
      for (std::size_t d = 0; d < 3; ++d) {
        const auto low = static_cast<std::size_t>(cell_faces_[6 * a + 2 * d]),
                   high = static_cast<std::size_t>(cell_faces_[6 * a + 2 * d + 1]);
        r -= rho_biased_[low] * faces_[low].area * gradient_[low];
        r += rho_biased_[high] * faces_[high].area * gradient_[high];
      }
      residual_[static_cast<Eigen::Index>(a)] = r;
    }
  }, chunk);
  if (unsteady) {  // + V ∂ρ/∂τ (eq. 13)
    const double volume = grid_.cell_volume();
    for (int a = 0; a < nu; ++a)
      if (std::isfinite(previous_rho_[a]))
        residual_[a] += volume * (cell_rho_[static_cast<std::size_t>(a)] - previous_rho_[a]) / time_step_;
  }
}

STORESEP_DECL void band_field::set_unsteady(const band_unsteady_input& input) {
  const Eigen::Index cells = grid_.cell_count();
  require(std::isfinite(input.time_step) && input.time_step > 0.0, "band_field.unsteady.time_step", input.time_step,
          "a positive, finite step V∞ Δt [m]");
  require(input.previous_potential.size() == cells, "band_field.unsteady.previous_potential",
          input.previous_potential.size(), "one value per box cell (" + std::to_string(cells) + ", NaN: none)");
  require(input.previous_density.size() == cells, "band_field.unsteady.previous_density",
          input.previous_density.size(), "one value per box cell (" + std::to_string(cells) + ", NaN: none)");
  const int nu = unknown_count();
  previous_phi_.resize(nu);
  previous_rho_.resize(nu);
  for (int a = 0; a < nu; ++a) {
    const int c = unknown_cells_[static_cast<std::size_t>(a)];
    previous_phi_[a] = input.previous_potential[c];
    previous_rho_[a] = input.previous_density[c];
    require(!std::isinf(previous_phi_[a]) && !std::isinf(previous_rho_[a]) &&
                (std::isnan(previous_rho_[a]) || previous_rho_[a] > 0.0),
            "band_field.unsteady.previous_density", previous_rho_[a],
            "a positive density or NaN (none) at each unknown cell, and a finite or NaN potential");
  }
  time_step_ = input.time_step;
  unsteady_ = true;
  if (has_values_) evaluate();
}

STORESEP_DECL Eigen::VectorXd band_field::cell_density() const {
  require_values("cell_density");
  Eigen::VectorXd out = Eigen::VectorXd::Constant(grid_.cell_count(), std::numeric_limits<double>::quiet_NaN());
  for (int a = 0; a < unknown_count(); ++a) {
    const std::size_t u = static_cast<std::size_t>(a);
    double rho = 1.0;
    if (s_.nonlinear) rho = unsteady_ ? cell_rho_[u] : gas_.density(velocity_[u].squaredNorm());
    out[unknown_cells_[u]] = rho;
  }
  return out;
}

STORESEP_DECL void band_field::assemble() {
  double* v = operator_.valuePtr();
  std::fill(v, v + operator_.nonZeros(), 0.0);
  for (std::size_t q = 0; q < faces_.size(); ++q) {
    const face& f = faces_[q];
    const double k = rho_biased_[q] * f.area / f.distance;
    if (f.value_ll >= 0) v[f.value_ll] += k;
    if (f.value_hh >= 0) v[f.value_hh] += k;
    if (f.value_lh >= 0) {
      v[f.value_lh] -= k;
      v[f.value_hl] -= k;
    }
  }
  if (unsteady_ && s_.nonlinear) {  // −∂R/∂Φ of V ∂ρ/∂τ: V M² ρ/(a² Δτ²) (the file comment)
    const double volume = grid_.cell_volume();
    for (int a = 0; a < unknown_count(); ++a) {
      const std::size_t u = static_cast<std::size_t>(a);
      if (!std::isfinite(previous_phi_[a]) || !std::isfinite(previous_rho_[a])) continue;
      const double q2 = velocity_[u].squaredNorm() + 2.0 * phi_t_[u];
      const face& f = faces_[static_cast<std::size_t>(cell_faces_[6 * u])];  // the low x face: a is its hi
      v[f.value_hh] += volume * s_.mach * s_.mach * cell_rho_[u] / (gas_.sound_speed_squared(q2) * time_step_ * time_step_);
    }
  }
}

// Preconditioned CG written out (field_solver::conjugate_gradient's loop): the solve keeps its
// first iteration's incomplete Cholesky for the later frozen-density operators.
STORESEP_DECL int band_field::conjugate_gradient(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance) const {
  x = Eigen::VectorXd::Zero(b.size());
  const double target = tolerance * b.norm();
  if (target == 0.0) return 0;
  Eigen::VectorXd r = b, z = preconditioner_.solve(r), p = z, ap(b.size());
  double rz = r.dot(z);
  for (int it = 1; it <= s_.max_linear_iterations; ++it) {
    ap.noalias() = operator_ * p;
    const double alpha = rz / p.dot(ap);
    x += alpha * p;
    r -= alpha * ap;
    if (r.norm() <= target) return it;
    z = preconditioner_.solve(r);
    const double rz_next = r.dot(z);
    p = z + (rz_next / rz) * p;
    rz = rz_next;
  }
  return s_.max_linear_iterations;
}

STORESEP_DECL band_field_diagnostics band_field::solve() {
  require_values("solve");
  if (s_.newton.enabled) return solve_newton();
  band_field_diagnostics out;
  const double norm = picard(s_.max_iterations, out);
  out.converged = norm <= s_.residual_drop * reference_residual_;
  out.diverged = !(norm <= 1e6 * reference_residual_);
  out.residual_drop = norm / reference_residual_;
  field_figures(out);
  return out;
}

STORESEP_DECL double band_field::picard(int budget, band_field_diagnostics& out) {
  evaluate();
  double norm = residual_.norm();
  const double stop = s_.residual_drop * reference_residual_;
  Eigen::VectorXd step;
  for (int it = 0; it < budget && std::isfinite(norm); ++it) {
    if (norm <= stop) break;
    assemble();
    if (it == 0) {
      preconditioner_.compute(operator_);
      require(preconditioner_.info() == Eigen::Success, "band_field", "incomplete Cholesky failed",
              "a positive definite frozen-density operator");
    }
    out.linear_iterations += conjugate_gradient(residual_, step, s_.linear_tolerance);
    phi_ += step;
    evaluate();
    norm = residual_.norm();
    out.iterations = it + 1;
    if (!(norm <= 1e6 * reference_residual_)) break;
  }
  return norm;
}

STORESEP_DECL void band_field::field_figures(band_field_diagnostics& out) const {
  for (double m2 : mach2_) {
    const double mach = std::sqrt(m2);
    out.max_local_mach = std::max(out.max_local_mach, mach);
    if (mach > 1.0) ++out.supersonic_cells;
  }
}

// The Newton mode (band_field.hpp "Newton"): x = Φ of the unknowns, R(x) = evaluate()'s mass
// residuals (Picard's equations), the preconditioner one Picard linear step, z = −L⁻¹ v (L the
// frozen-density operator at the current iterate: R ≈ −L δΦ), core/newton_krylov.hpp for the rest.
STORESEP_DECL band_field_diagnostics band_field::solve_newton() {
  band_field_diagnostics out;
  const double stop = s_.residual_drop * reference_residual_;
  if (s_.newton.picard_iterations > 0) {  // Picard first, with the settings' own stop
    const double norm = picard(s_.newton.picard_iterations, out);
    if (!(norm <= 1e6 * reference_residual_)) {
      out.diverged = true;
      out.residual_drop = norm / reference_residual_;
      field_figures(out);
      return out;
    }
  }
  auto residual = [&](const Eigen::VectorXd& v) {
    phi_ = v;
    evaluate();
    return residual_;
  };
  auto precondition = [&](const Eigen::VectorXd& v) {
    Eigen::VectorXd z;
    out.linear_iterations += conjugate_gradient(v, z, s_.newton.preconditioner_tolerance);
    return Eigen::VectorXd(-z);
  };
  bool first = true;
  newton_krylov_hooks hooks;
  hooks.update = [&](const Eigen::VectorXd&, const Eigen::VectorXd&) {  // the density of x (the last R)
    assemble();
    if (!first) return;
    first = false;
    preconditioner_.compute(operator_);
    require(preconditioner_.info() == Eigen::Success, "band_field", "incomplete Cholesky failed",
            "a positive definite frozen-density operator");
  };
  hooks.converged = [&](const Eigen::VectorXd&, const Eigen::VectorXd& r) { return r.norm() <= stop; };
  newton_krylov_settings krylov = s_.newton.krylov;
  krylov.tolerance = 0.0;  // the stop is the predicate's
  Eigen::VectorXd x = phi_;
  const newton_krylov_result result = newton_krylov(residual, precondition, x, krylov, hooks);
  // The last call of R was at x: the field's state is x's.
  const double norm = residual_.norm();
  out.newton_steps = result.iterations;
  out.krylov_iterations = result.linear_iterations;
  out.residual_evaluations = result.residual_evaluations;
  out.newton_status = to_string(result.status);
  out.converged = result.converged();
  out.diverged = result.status == newton_krylov_status::non_finite || !(norm <= 1e6 * reference_residual_);
  out.residual_drop = norm / reference_residual_;
  field_figures(out);
  return out;
}

STORESEP_DECL void band_field::nonlinear_sources(Eigen::VectorXd& g) const {
  require_values("nonlinear_sources");
  g = Eigen::VectorXd::Zero(grid_.cell_count());
  const double volume = grid_.cell_volume();
  for (std::size_t q = 0; q < faces_.size(); ++q) {
    const face& f = faces_[q];
    const double flux = (f.kappa - rho_biased_[q]) * f.area * gradient_[q] / volume;
    if (f.lo >= 0) g[f.cell_lo] += flux;
    if (f.hi >= 0) g[f.cell_hi] -= flux;
  }
  if (unsteady_ && s_.nonlinear)  // − ∂ρ/∂τ (G_transient, report 000)
    for (int a = 0; a < unknown_count(); ++a)
      if (std::isfinite(previous_rho_[a]))
        g[unknown_cells_[static_cast<std::size_t>(a)]] -=
            (cell_rho_[static_cast<std::size_t>(a)] - previous_rho_[a]) / time_step_;
}

STORESEP_DECL void band_field::linear_operator(Eigen::VectorXd& l) const {
  require_values("linear_operator");
  l = Eigen::VectorXd::Zero(grid_.cell_count());
  const double volume = grid_.cell_volume();
  for (std::size_t q = 0; q < faces_.size(); ++q) {
    const face& f = faces_[q];
    const double flux = f.kappa * f.area * gradient_[q] / volume;
    if (f.lo >= 0) l[f.cell_lo] += flux;
    if (f.hi >= 0) l[f.cell_hi] -= flux;
  }
}

STORESEP_DECL void band_field::field_operator(Eigen::VectorXd& l) const {
  require_values("field_operator");
  l = Eigen::VectorXd::Zero(grid_.cell_count());
  const double volume = grid_.cell_volume();
  for (std::size_t q = 0; q < faces_.size(); ++q) {
    const face& f = faces_[q];
    const double flux = rho_biased_[q] * f.area * gradient_[q] / volume;
    if (f.lo >= 0) l[f.cell_lo] += flux;
    if (f.hi >= 0) l[f.cell_hi] -= flux;
  }
  if (unsteady_ && s_.nonlinear)  // + ∂ρ/∂τ
    for (int a = 0; a < unknown_count(); ++a)
      if (std::isfinite(previous_rho_[a]))
        l[unknown_cells_[static_cast<std::size_t>(a)]] +=
            (cell_rho_[static_cast<std::size_t>(a)] - previous_rho_[a]) / time_step_;
}

STORESEP_DECL Eigen::VectorXd band_field::cell_potential() const {
  require_values("cell_potential");
  Eigen::VectorXd out = Eigen::VectorXd::Constant(grid_.cell_count(), std::numeric_limits<double>::quiet_NaN());
  for (int a = 0; a < unknown_count(); ++a) out[unknown_cells_[static_cast<std::size_t>(a)]] = phi_[a];
  for (int q = 0; q < dirichlet_count(); ++q) out[dirichlet_cells_[static_cast<std::size_t>(q)]] = values_[q];
  return out;
}

STORESEP_DECL Eigen::Vector3d band_field::velocity(int cell) const {
  require_values("velocity");
  const int a = unknown_of_[static_cast<std::size_t>(cell)];
  if (a < 0) return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  return velocity_[static_cast<std::size_t>(a)];
}

STORESEP_DECL band_mass_balance band_field::mass_flux(const std::array<int, 3>& lo, const std::array<int, 3>& hi) const {
  require_values("mass_flux");
  auto in = [&](int cell) {
    if (cell < 0) return false;
    const auto ijk = grid_.ijk(cell);
    for (std::size_t d = 0; d < 3; ++d)
      if (ijk[d] < lo[d] || ijk[d] >= hi[d]) return false;
    return true;
  };
  band_mass_balance out;
  for (std::size_t q = 0; q < faces_.size(); ++q) {
    const face& f = faces_[q];
    const bool a = in(f.cell_lo), b = in(f.cell_hi);
    if (a == b) continue;
    const double flux = rho_biased_[q] * f.area * gradient_[q];  // from lo to hi
    const double outflow = a ? flux : -flux;
    out.net += outflow;
    out.inflow += std::max(0.0, -outflow);
  }
  return out;
}

STORESEP_DECL double band_field::dirichlet_outflow() const {
  require_values("dirichlet_outflow");
  double net = 0.0;
  for (std::size_t q = 0; q < faces_.size(); ++q) {
    const face& f = faces_[q];
    const double flux = rho_biased_[q] * f.area * gradient_[q];
    if (f.lo < 0 && f.cell_lo >= 0) net += flux;   // a Dirichlet cell below
    if (f.hi < 0 && f.cell_hi >= 0) net -= flux;   // a Dirichlet cell above
  }
  return net;
}

}  // namespace storesep::aero::full_potential
