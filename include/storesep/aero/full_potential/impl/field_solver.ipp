#pragma once
/// @file
/// Definitions of `field_solver.hpp` (the compiled-once form: src/aero_full_potential_field_solver.cpp).

#include "storesep/aero/full_potential/field_solver.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace storesep::aero::full_potential {

STORESEP_DECL field_solver::field_solver(const cut_cells& cells, const field_solver_settings& settings)
    : cells_(cells), s_(settings), gas_{0.0, settings.gamma} {
  settings.validate("field_solver");
  const box_grid& g = cells_.grid();
  const int n = g.cell_count();
  require(cells_.fluid_count() > 0, "field_solver.cells", 0, "a box with fluid cells");
  active_.assign(static_cast<std::size_t>(n), -1);
  for (int c = 0; c < n; ++c)
    if (cells_.host(c) == c) {
      active_[static_cast<std::size_t>(c)] = static_cast<int>(cell_of_.size());
      cell_of_.push_back(c);
    }
  for (int c = 0; c < n; ++c)  // a merged sliver shares its host's unknown
    if (cells_.merged(c)) active_[static_cast<std::size_t>(c)] = active_[static_cast<std::size_t>(cells_.host(c))];
  const int na = unknowns();
  cell_faces_.assign(static_cast<std::size_t>(6 * na), -1);
  const Eigen::Vector3d h = g.spacing();
  // Faces with an open aperture, direction by direction; the box faces take the far field.
  for (int d = 0; d < 3; ++d) {
    const int fx = g.count(0) + (d == 0), fy = g.count(1) + (d == 1), fz = g.count(2) + (d == 2);
    for (int k = 0; k < fz; ++k)
      for (int j = 0; j < fy; ++j)
        for (int i = 0; i < fx; ++i) {
          const double a = cells_.aperture(d, i, j, k);
          if (a <= 0.0) continue;
          const int im = i - (d == 0), jm = j - (d == 1), km = k - (d == 2);
          const int lo = g.inside(im, jm, km) ? active_[static_cast<std::size_t>(g.index(im, jm, km))] : -1;
          const int hi = g.inside(i, j, k) ? active_[static_cast<std::size_t>(g.index(i, j, k))] : -1;
          const bool low_box = !g.inside(im, jm, km), high_box = !g.inside(i, j, k);
          if ((!low_box && lo < 0) || (!high_box && hi < 0)) continue;  // beside a solid cell (closed)
          if (lo >= 0 && lo == hi) continue;  // inside a merged control volume
          // A cell's own faces, for its centred velocity and the bias (not a sliver's).
          const bool own_lo = !low_box && !cells_.merged(g.index(im, jm, km));
          const bool own_hi = !high_box && !cells_.merged(g.index(i, j, k));
          if (low_box && g.symmetry(d)) {  // the mirror plane: zero normal velocity, no flux
            if (own_hi) cell_faces_[static_cast<std::size_t>(6 * hi + 2 * d)] = -2;
            continue;
          }
          face f;
          f.lo = lo;
          f.hi = hi;
          f.dir = d;
          f.area = a * g.face_area(d);
          f.distance = (low_box || high_box) ? 0.5 * h[d] : h[d];
          f.centre = g.node(i, j, k);
          f.centre[(d + 1) % 3] += 0.5 * h[(d + 1) % 3];
          f.centre[(d + 2) % 3] += 0.5 * h[(d + 2) % 3];
          const int id = static_cast<int>(faces_.size());
          if (own_lo) cell_faces_[static_cast<std::size_t>(6 * lo + 2 * d + 1)] = id;
          if (own_hi) cell_faces_[static_cast<std::size_t>(6 * hi + 2 * d)] = id;
          faces_.push_back(f);
        }
  }
  for (auto& f : faces_) {
    if (f.lo >= 0) f.upstream_lo = std::max(-1, cell_faces_[static_cast<std::size_t>(6 * f.lo + 2 * f.dir)]);
    if (f.hi >= 0) f.upstream_hi = std::max(-1, cell_faces_[static_cast<std::size_t>(6 * f.hi + 2 * f.dir + 1)]);
  }
  // The operator's pattern, and each face's offsets into its values.
  {
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(4 * faces_.size());
    for (const auto& f : faces_) {
      if (f.lo >= 0) t.emplace_back(f.lo, f.lo, 1.0);
      if (f.hi >= 0) t.emplace_back(f.hi, f.hi, 1.0);
      if (f.lo >= 0 && f.hi >= 0) { t.emplace_back(f.lo, f.hi, 1.0); t.emplace_back(f.hi, f.lo, 1.0); }
    }
    operator_.resize(na, na);
    operator_.setFromTriplets(t.begin(), t.end());
    operator_.makeCompressed();
    const double* base = operator_.valuePtr();
    auto offset = [&](int r, int c) { return static_cast<int>(&operator_.coeffRef(r, c) - base); };
    for (auto& f : faces_) {
      if (f.lo >= 0) f.value_ll = offset(f.lo, f.lo);
      if (f.hi >= 0) f.value_hh = offset(f.hi, f.hi);
      if (f.lo >= 0 && f.hi >= 0) { f.value_lh = offset(f.lo, f.hi); f.value_hl = offset(f.hi, f.lo); }
    }
  }
  // Green's surface for the dipole moment: the faces one cell inside the box (the mirror planes
  // themselves are inside the mirrored surface). As far out as possible, because the nonlinear
  // sources outside the surface are what the measured moment misses: measured on the sphere at
  // h = R/8, the Janzen–Rayleigh slope moved from −3.8 % to −2.3 % between half-widths 2R and
  // 3R with the surface half-way between body and box.
  {
    std::array<int, 3> lo{}, hi{};
    for (int d = 0; d < 3; ++d) {
      const int body_lo = static_cast<int>(std::floor((cells_.body().lower()[d] - g.lower()[d]) / h[d]));
      const int body_hi = static_cast<int>(std::ceil((cells_.body().upper()[d] - g.lower()[d]) / h[d]));
      require((g.symmetry(d) || body_lo >= 2) && body_hi <= g.count(d) - 2, "grid.upper", g.upper().transpose(),
              "a box with at least two cells of fluid beyond the body on every side");
      lo[d] = g.symmetry(d) ? 0 : 1;
      hi[d] = g.count(d) - 1;
      if (g.symmetry(d))
        for (int e = 0; e < 3; ++e) green_multiplicity_[static_cast<std::size_t>(e)] *= (e == d ? 0.0 : 2.0);
    }
    for (int d = 0; d < 3; ++d)
      for (int side = 0; side < 2; ++side) {
        if (side == 0 && g.symmetry(d)) continue;
        const int t1 = (d + 1) % 3, t2 = (d + 2) % 3;
        const int plane = side == 0 ? lo[d] : hi[d];
        for (int b = lo[t2]; b < hi[t2]; ++b)
          for (int a = lo[t1]; a < hi[t1]; ++a) {
            std::array<int, 3> in{}, out{};
            in[static_cast<std::size_t>(d)] = side == 0 ? plane : plane - 1;
            out[static_cast<std::size_t>(d)] = side == 0 ? plane - 1 : plane;
            in[static_cast<std::size_t>(t1)] = out[static_cast<std::size_t>(t1)] = a;
            in[static_cast<std::size_t>(t2)] = out[static_cast<std::size_t>(t2)] = b;
            const int ci = active_[static_cast<std::size_t>(g.index(in[0], in[1], in[2]))];
            const int co = active_[static_cast<std::size_t>(g.index(out[0], out[1], out[2]))];
            require(ci >= 0 && co >= 0, "grid.upper", g.upper().transpose(),
                    "a box with fluid all round the body (the dipole's Green surface cuts the body)");
            green_face gf;
            gf.lo = side == 0 ? co : ci;
            gf.hi = side == 0 ? ci : co;
            gf.dir = d;
            gf.sign = side == 0 ? -1.0 : 1.0;
            gf.area = g.face_area(d);
            gf.centre = 0.5 * (g.centre(in[0], in[1], in[2]) + g.centre(out[0], out[1], out[2]));
            green_.push_back(gf);
          }
      }
  }
  far_.centre = cells_.body().centre();
  if (g.symmetry(1)) far_.centre.y() = 0.0;
  if (g.symmetry(2)) far_.centre.z() = 0.0;
  if (s_.wake) setup_wake();
  if (s_.boundary_potentials) {  // the box faces' fixed Dirichlet values, in one call
    std::vector<std::size_t> box;
    for (std::size_t q = 0; q < faces_.size(); ++q)
      if (faces_[q].lo < 0 || faces_[q].hi < 0) box.push_back(q);
    Eigen::Matrix3Xd points(3, static_cast<Eigen::Index>(box.size()));
    for (std::size_t k = 0; k < box.size(); ++k) points.col(static_cast<Eigen::Index>(k)) = faces_[box[k]].centre;
    Eigen::VectorXd values;
    s_.boundary_potentials(points, values);
    require(values.size() == points.cols(), "field_solver.boundary_potentials", values.size(),
            "one potential per box face (" + std::to_string(points.cols()) + ")");
    for (std::size_t k = 0; k < box.size(); ++k) {
      const double v = values[static_cast<Eigen::Index>(k)];
      require(std::isfinite(v), "field_solver.boundary_potentials", v,
              "a finite potential at every box face (this one at " + storesep::detail::to_text(faces_[box[k]].centre.transpose()) + ")");
      faces_[box[k]].fixed_boundary = v;
    }
  }
  // The freestream start and the reference residual (the flux the body blocks, at M 0).
  phi_.resize(na);
  for (int a = 0; a < na; ++a) {
    const auto [i, j, k] = g.ijk(cell_of_[static_cast<std::size_t>(a)]);
    phi_[a] = g.centre(i, j, k).x();
  }
  evaluate();
  reference_residual_ = residual_.norm();
  require(reference_residual_ > 0.0, "field_solver.cells", 0, "a body that blocks the flow (no cut cells found)");
  gas_.mach = s_.mach;
  far_.beta = std::sqrt(1.0 - s_.mach * s_.mach);
  wake_far_.beta = far_.beta;
}

STORESEP_DECL void field_solver::setup_wake() {
  const wake_sheet& w = *s_.wake;
  const box_grid& g = cells_.grid();
  const Eigen::Vector3d h = g.spacing();
  require(g.symmetry(1) && !g.symmetry(2), "grid.symmetry_y", g.symmetry(1),
          "a half box for a lifting wing (symmetry_y, the plane y = 0; no symmetry_z)");
  const double kz = (w.z - g.lower().z()) / h.z();
  const int kw = static_cast<int>(std::lround(kz));
  require(std::abs(kz - kw) < 1e-9 && kw >= 2 && kw <= g.count(2) - 2, "field_solver.wake.z", w.z,
          "a node plane of the grid (lower.z + k h) with two cells or more on either side");
  require(cells_.merged_count() == 0, "cut_cells.volume_floor", cells_.merged_count(),
          "0 merged slivers with a wake (a merged control volume could straddle the sheet)");
  for (int j = 0; j < g.count(1); ++j) {
    const double y = g.centre(0, j, 0).y();
    if (y >= w.tip) break;
    column_y_.push_back(y);
  }
  require(!column_y_.empty(), "field_solver.wake.tip", w.tip, "at least one cell column inside the span");
  const std::size_t nc = column_y_.size();
  gamma_.assign(nc, 0.0);
  kutta_.assign(nc, 0.0);
  // The sheet's faces: the z faces of node plane kw inside the span that reach aft of the
  // trailing edge (the part of the face ahead of it is inside the wing, so the open aperture of
  // a face holding the trailing edge is all aft of it: the sheet crosses the whole of it).
  face_jump_.assign(faces_.size(), -1);
  const double z_plane = g.node(0, 0, kw).z();
  for (std::size_t q = 0; q < faces_.size(); ++q) {
    const face& f = faces_[q];
    if (f.dir != 2 || f.lo < 0 || f.hi < 0 || std::abs(f.centre.z() - z_plane) > 1e-6 * h.z()) continue;
    const int j = static_cast<int>(std::floor((f.centre.y() - g.lower().y()) / h.y()));
    if (j < static_cast<int>(nc) && f.centre.x() + 0.5 * h.x() > w.trailing_edge(column_y_[static_cast<std::size_t>(j)]))
      face_jump_[q] = j;
  }
  // Kutta (Morino): the cells above and below the sheet's plane in the last chord column (the
  // last whose z face lies wholly ahead of the trailing edge), and the one before; the
  // extrapolation weight takes the potentials' difference linearly to x_te.
  for (std::size_t j = 0; j < nc; ++j) {
    const double xte = w.trailing_edge(column_y_[j]);
    int iw = 0;
    while (iw < g.count(0) && g.centre(iw, static_cast<int>(j), kw).x() + 0.5 * h.x() <= xte) ++iw;
    require(iw >= 2 && iw < g.count(0), "grid.upper.x", g.upper().x(), "a box reaching aft of the trailing edge");
    auto at = [&](int i, int k) { return active_[static_cast<std::size_t>(g.index(i, static_cast<int>(j), k))]; };
    kutta_cells k{at(iw - 1, kw), at(iw - 1, kw - 1), at(iw - 2, kw), at(iw - 2, kw - 1),
                  1.0 + (xte - g.centre(iw - 1, static_cast<int>(j), kw).x()) / h.x()};
    require(k.upper >= 0 && k.lower >= 0 && (!s_.kutta_extrapolated || (k.upper2 >= 0 && k.lower2 >= 0)), "grid.spacing",
            g.settings().spacing, "fluid cells above and below the trailing edge (a finer grid or a thinner trailing edge)");
    kutta_cells_.push_back(k);
    const wake_station st = w.at(column_y_[j]);
    wake_far_.strips.push_back({column_y_[j] - 0.5 * h.y(), column_y_[j] + 0.5 * h.y(),
                                st.x_leading + 0.25 * (st.x_trailing - st.x_leading)});
  }
  wake_far_.z = w.z;
  wake_far_.mirrored = true;
}

STORESEP_DECL double field_solver::wake_potential(const Eigen::Vector3d& p) const {
  return wake_far_.potential(p, gamma_);
}

STORESEP_DECL void field_solver::kutta_residuals() {
  for (std::size_t j = 0; j < gamma_.size(); ++j) {
    const kutta_cells& k = kutta_cells_[j];
    const double w = s_.kutta_extrapolated ? k.weight : 1.0;
    double jump = w * (phi_[k.upper] - phi_[k.lower]);
    if (s_.kutta_extrapolated) jump += (1.0 - w) * (phi_[k.upper2] - phi_[k.lower2]);
    kutta_[j] = gamma_[j] - jump;
  }
}

STORESEP_DECL bool field_solver::same_side(const Eigen::Vector3d& wall, const Eigen::Vector3d& p) const {
  const wake_sheet& w = *s_.wake;
  const wake_station st = w.at(p.y());
  if (p.x() < st.x_leading) return true;  // ahead of the nose: one potential round it
  return (wall.z() >= w.chord_height(wall.x(), wall.y())) == (p.z() >= w.chord_height(p.x(), p.y()));
}

STORESEP_DECL bool field_solver::at_trailing_edge(const cell_wall& wall) const {
  if (gamma_.empty() || wall.vector.norm() == 0.0) return false;
  const Eigen::Vector3d h = cells_.grid().spacing();
  const wake_sheet& w = *s_.wake;
  return std::abs(wall.point.x() - w.trailing_edge(wall.point.y())) < 0.5 * h.x() && std::abs(wall.point.z() - w.z) < 0.5 * h.z() &&
         std::abs(wall.point.y()) < w.tip;
}

STORESEP_DECL double field_solver::circulation_integral() const {
  double sum = 0.0;
  for (double g : gamma_) sum += g;
  return sum * column_width();
}

STORESEP_DECL Eigen::Vector3d field_solver::pressure_force() const {
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (const auto& p : surface()) f += p.pressure_coefficient * p.wall;
  return f;
}

STORESEP_DECL void field_solver::set_conditions(double mach, density_bias bias) {
  s_.mach = mach;
  s_.bias = bias;
  s_.validate("field_solver");
  gas_.mach = mach;
  far_.beta = std::sqrt(1.0 - mach * mach);
  wake_far_.beta = far_.beta;
}

STORESEP_DECL double field_solver::boundary_value(const face& f) const {
  if (s_.boundary_potentials) return f.fixed_boundary;
  const double v = s_.dipole_far_field ? far_.potential(f.centre) : f.centre.x();
  return gamma_.empty() ? v : v + wake_potential(f.centre);
}

STORESEP_DECL void field_solver::evaluate() {
  const int na = unknowns();
  gradient_.resize(faces_.size());
  for (std::size_t q = 0; q < faces_.size(); ++q) {
    const face& f = faces_[q];
    const double lo = f.lo >= 0 ? phi_[f.lo] : boundary_value(f);
    const double hi = f.hi >= 0 ? phi_[f.hi] : boundary_value(f);
    if (face_jump_.empty() || face_jump_[q] < 0) {
      gradient_[q] = (hi - lo) / f.distance;
    } else {  // across the wake sheet: the jump Γ of its column (upper − lower) taken out
      gradient_[q] = (hi - lo - gamma_[static_cast<std::size_t>(face_jump_[q])]) / f.distance;
    }
  }
  velocity_.assign(static_cast<std::size_t>(na), Eigen::Vector3d::Zero());
  mach2_.assign(static_cast<std::size_t>(na), 0.0);
  for (int a = 0; a < na; ++a) {
    Eigen::Vector3d v;
    for (int d = 0; d < 3; ++d) {
      double sum = 0.0;
      int count = 0;
      for (int side = 0; side < 2; ++side) {
        const int q = cell_faces_[static_cast<std::size_t>(6 * a + 2 * d + side)];
        if (q >= 0) { sum += gradient_[static_cast<std::size_t>(q)]; ++count; }
        if (q == -2) ++count;  // symmetry: zero normal velocity
      }
      v[d] = count ? sum / count : 0.0;
    }
    velocity_[static_cast<std::size_t>(a)] = v;
    mach2_[static_cast<std::size_t>(a)] = gas_.local_mach_squared(v.squaredNorm());
  }
  rho_.resize(faces_.size());
  for (std::size_t q = 0; q < faces_.size(); ++q) {
    const face& f = faces_[q];
    double q2 = gradient_[q] * gradient_[q];
    for (int t : {(f.dir + 1) % 3, (f.dir + 2) % 3}) {
      double sum = 0.0;
      int count = 0;
      for (int c : {f.lo, f.hi})
        if (c >= 0) { sum += velocity_[static_cast<std::size_t>(c)][t]; ++count; }
      const double vt = sum / count;
      q2 += vt * vt;
    }
    rho_[q] = gas_.density(q2);
  }
  rho_biased_ = rho_;
  for (std::size_t q = 0; q < faces_.size(); ++q) {
    const face& f = faces_[q];
    const bool forward = gradient_[q] >= 0.0;
    const int up_cell = forward ? f.lo : f.hi, up_face = forward ? f.upstream_lo : f.upstream_hi;
    if (up_cell < 0 || up_face < 0) continue;
    const double nu = s_.bias.weight(mach2_[static_cast<std::size_t>(up_cell)]);
    if (nu > 0.0) rho_biased_[q] = rho_[q] - nu * (rho_[q] - rho_[static_cast<std::size_t>(up_face)]);
  }
  residual_ = Eigen::VectorXd::Zero(na);
  for (std::size_t q = 0; q < faces_.size(); ++q) {
    const face& f = faces_[q];
    const double flux = rho_biased_[q] * f.area * gradient_[q];
    if (f.lo >= 0) residual_[f.lo] += flux;
    if (f.hi >= 0) residual_[f.hi] -= flux;
  }
  if (!gamma_.empty()) kutta_residuals();
}

STORESEP_DECL void field_solver::assemble() {
  double* v = operator_.valuePtr();
  std::fill(v, v + operator_.nonZeros(), 0.0);
  for (std::size_t q = 0; q < faces_.size(); ++q) {
    const face& f = faces_[q];
    const double k = rho_biased_[q] * f.area / f.distance;
    if (f.value_ll >= 0) v[f.value_ll] += k;
    if (f.value_hh >= 0) v[f.value_hh] += k;
    if (f.value_lh >= 0) { v[f.value_lh] -= k; v[f.value_hl] -= k; }
  }
}

STORESEP_DECL Eigen::Vector3d field_solver::measured_moment() const {
  const double beta = far_.beta;
  const Eigen::Vector3d h = cells_.grid().spacing();
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  const box_grid& g = cells_.grid();
  auto centre = [&](int a) {
    const auto [i, j, k] = g.ijk(cell_of_[static_cast<std::size_t>(a)]);
    return g.centre(i, j, k);
  };
  for (const auto& gf : green_) {
    double phi_lo = phi_[gf.lo], phi_hi = phi_[gf.hi];
    if (!gamma_.empty()) {  // a lifting body: the moment of what the wake's far field leaves
      phi_lo -= wake_potential(centre(gf.lo));
      phi_hi -= wake_potential(centre(gf.hi));
    }
    const double phi = 0.5 * (phi_lo + phi_hi) - gf.centre.x();  // perturbation
    double dphi = (phi_hi - phi_lo) / h[gf.dir] - (gf.dir == 0 ? 1.0 : 0.0);
    if (gf.dir == 0) dphi *= beta;                               // ∂/∂ξ = β ∂/∂x
    const double area = gf.dir == 0 ? gf.area : gf.area / beta;  // dS' in stretched coordinates
    const Eigen::Vector3d r = far_.stretched_offset(gf.centre);
    m -= r * (gf.sign * dphi * area);
    m[gf.dir] += phi * gf.sign * area;
  }
  for (int e = 0; e < 3; ++e) m[e] *= green_multiplicity_[static_cast<std::size_t>(e)] / (4.0 * std::numbers::pi);
  return m;
}

// Preconditioned CG written out, not Eigen::ConjugateGradient: that one recomputes its
// preconditioner from each matrix it is given, and this solve keeps the first iteration's
// incomplete Cholesky for every later frozen-density operator (field_solver.hpp).
STORESEP_DECL int field_solver::conjugate_gradient(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance) const {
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

STORESEP_DECL double field_solver::kutta_jump(const Eigen::VectorXd& x, std::size_t j) const {
  const kutta_cells& k = kutta_cells_[j];
  const double w = s_.kutta_extrapolated ? k.weight : 1.0;
  double jump = w * (x[k.upper] - x[k.lower]);
  if (s_.kutta_extrapolated) jump += (1.0 - w) * (x[k.upper2] - x[k.lower2]);
  return jump;
}

// The field's response to a unit jump of each column, W_j = L⁻¹ B_j (B_j = ∂R/∂Γ_j: −k on the
// lower cell, +k on the upper one of each of its sheet faces), and the Schur complement
// S = I − C W of the Kutta rows, computed with the first iteration's density and kept.
STORESEP_DECL void field_solver::factor_jump_response() {
  const auto nc = static_cast<Eigen::Index>(gamma_.size());
  const Eigen::Index na = unknowns();
  std::vector<Eigen::VectorXd> b(static_cast<std::size_t>(nc), Eigen::VectorXd::Zero(na));
  for (std::size_t q = 0; q < faces_.size(); ++q) {
    if (face_jump_[q] < 0) continue;
    const face& f = faces_[q];
    const double k = rho_biased_[q] * f.area / f.distance;
    auto& v = b[static_cast<std::size_t>(face_jump_[q])];
    v[f.lo] -= k;
    v[f.hi] += k;
  }
  // The box faces' Dirichlet values hold Σ Γ_j ω_j (the horseshoes): their part of B, so that the
  // Γ step sees the far field it moves (without it the far field lags a step behind Γ).
  for (std::size_t q = 0; q < faces_.size(); ++q) {
    const face& f = faces_[q];
    if (f.lo >= 0 && f.hi >= 0) continue;
    const double k = rho_biased_[q] * f.area / f.distance;
    const int cell = f.lo >= 0 ? f.lo : f.hi;
    for (std::size_t j = 0; j < static_cast<std::size_t>(nc); ++j)
      b[j][cell] += k * wake_far_.unit_potential(wake_far_.strips[j], f.centre);
  }
  jump_response_.resize(na, nc);
  Eigen::VectorXd x;
  for (Eigen::Index j = 0; j < nc; ++j) {
    linear_iterations_ += conjugate_gradient(b[static_cast<std::size_t>(j)], x, s_.linear_tolerance);
    jump_response_.col(j) = x;
  }
  schur_ = Eigen::MatrixXd::Identity(nc, nc);
  for (Eigen::Index m = 0; m < nc; ++m) {
    const Eigen::VectorXd col = jump_response_.col(m);
    for (Eigen::Index j = 0; j < nc; ++j) schur_(j, m) -= kutta_jump(col, static_cast<std::size_t>(j));
  }
  schur_lu_.compute(schur_);
}

STORESEP_DECL field_diagnostics field_solver::solve() {
  if (s_.newton.enabled) return solve_newton();
  field_diagnostics out;
  if (s_.dipole_far_field) far_.moment = measured_moment();
  evaluate();
  double norm = residual_.norm();
  const double initial = norm;  // the divergence guard's references
  double smallest = norm;
  Eigen::VectorXd step;
  const double kutta_tolerance = 1e3 * s_.residual_drop * cells_.grid().spacing().maxCoeff();
  auto kutta_converged = [&] {
    for (double k : kutta_)
      if (!(std::abs(k) <= kutta_tolerance)) return false;
    return true;
  };
  for (int it = 0; it < s_.max_iterations && std::isfinite(norm); ++it) {
    if (norm <= s_.residual_drop * reference_residual_ && kutta_converged()) { out.converged = true; break; }
    assemble();
    if (it == 0) {
      preconditioner_.compute(operator_);
      require(preconditioner_.info() == Eigen::Success, "field_solver", "incomplete Cholesky failed",
              "a positive definite frozen-density operator");
      if (!gamma_.empty()) factor_jump_response();
    }
    linear_iterations_ += conjugate_gradient(residual_, step, s_.linear_tolerance);
    if (!gamma_.empty()) {  // the Γ step from the Schur complement: S δΓ = C δΦ₀ − K
      const auto nc = static_cast<Eigen::Index>(gamma_.size());
      Eigen::VectorXd rhs(nc);
      for (Eigen::Index j = 0; j < nc; ++j) rhs[j] = kutta_jump(step, static_cast<std::size_t>(j)) - kutta_[static_cast<std::size_t>(j)];
      const Eigen::VectorXd dg = schur_lu_.solve(rhs);
      step.noalias() += jump_response_ * dg;
      for (Eigen::Index j = 0; j < nc; ++j) gamma_[static_cast<std::size_t>(j)] += dg[j];
    }
    phi_ += step;
    const Eigen::Vector3d previous = far_.moment;
    if (s_.dipole_far_field) far_.moment = measured_moment();
    evaluate();
    norm = residual_.norm();
    out.iterations = it + 1;
    smallest = std::min(smallest, norm);
    if (s_.divergence_factor > 0.0 && norm > s_.divergence_factor * smallest && norm > initial) {
      out.diverged = true;
      break;
    }
    if (s_.moment_tolerance > 0.0 && (far_.moment - previous).norm() <= s_.moment_tolerance * far_.moment.norm()) {
      out.converged = std::isfinite(norm);
      break;
    }
  }
  if (!out.converged && norm <= s_.residual_drop * reference_residual_ && kutta_converged()) out.converged = true;
  for (double k : kutta_) out.kutta_residual = std::max(out.kutta_residual, std::abs(k));
  if (!std::isfinite(norm)) out.diverged = true;
  out.linear_iterations = linear_iterations_;
  out.residual_drop = norm / reference_residual_;
  field_figures(out);
  return out;
}

STORESEP_DECL void field_solver::field_figures(field_diagnostics& out) const {
  out.dipole = far_.moment;
  for (std::size_t a = 0; a < mach2_.size(); ++a) {
    const double mach = std::sqrt(mach2_[a]);
    out.max_local_mach = std::max(out.max_local_mach, mach);
    if (cells_.wall_of(cell_of_[a]) < 0) out.max_uncut_mach = std::max(out.max_uncut_mach, mach);
    if (mach > 1.0) ++out.supersonic_cells;
  }
  for (const auto& p : surface()) out.max_surface_mach = std::max(out.max_surface_mach, p.local_mach);
}

// The Newton mode (field_solver.hpp "Newton"): x = (Φ, Γ), R(x) = (the mass residuals, h_x h_y/h_z
// × the Kutta residuals) with the dipole measured from x inside R, Picard's linear step as the
// preconditioner, core/newton_krylov.hpp for the rest.
STORESEP_DECL field_diagnostics field_solver::solve_newton() {
  int picard = 0;
  if (s_.newton.picard_iterations > 0) {  // Picard first, with the settings' own stop
    const int budget = s_.max_iterations;
    s_.newton.enabled = false;
    s_.max_iterations = s_.newton.picard_iterations;
    const field_diagnostics first = solve();
    s_.newton.enabled = true;
    s_.max_iterations = budget;
    picard = first.iterations;
    if (first.diverged) return first;
  }
  field_diagnostics out;
  const auto na = static_cast<Eigen::Index>(unknowns());
  const auto nc = static_cast<Eigen::Index>(gamma_.size());
  const Eigen::Vector3d h = cells_.grid().spacing();
  const double kutta_weight = h.x() * h.y() / h.z();  // a full z face's a A/d: a mass row's scale per unit Φ
  const double kutta_tolerance = 1e3 * s_.residual_drop * h.maxCoeff();
  const double mass_target = s_.residual_drop * reference_residual_;
  Eigen::VectorXd x(na + nc);
  x.head(na) = phi_;
  for (Eigen::Index j = 0; j < nc; ++j) x[na + j] = gamma_[static_cast<std::size_t>(j)];
  auto residual = [&](const Eigen::VectorXd& v) {
    phi_ = v.head(na);
    for (Eigen::Index j = 0; j < nc; ++j) gamma_[static_cast<std::size_t>(j)] = v[na + j];
    if (s_.dipole_far_field) far_.moment = measured_moment();
    evaluate();
    Eigen::VectorXd r(na + nc);
    r.head(na) = residual_;
    for (Eigen::Index j = 0; j < nc; ++j) r[na + j] = kutta_weight * kutta_[static_cast<std::size_t>(j)];
    return r;
  };
  // z ≈ J⁻¹ v with Picard's J_P = [−L, B; −C, I]: y = −L⁻¹ v_Φ, S z_Γ = v_Γ + C y, z_Φ = y + W z_Γ.
  auto precondition = [&](const Eigen::VectorXd& v) {
    Eigen::VectorXd y;
    linear_iterations_ += conjugate_gradient(v.head(na), y, s_.newton.preconditioner_tolerance);
    y = -y;
    Eigen::VectorXd z(na + nc);
    if (nc > 0) {
      Eigen::VectorXd rhs(nc);
      for (Eigen::Index j = 0; j < nc; ++j) rhs[j] = v[na + j] / kutta_weight + kutta_jump(y, static_cast<std::size_t>(j));
      const Eigen::VectorXd dg = schur_lu_.solve(rhs);
      y.noalias() += jump_response_ * dg;
      z.tail(nc) = dg;
    }
    z.head(na) = y;
    return z;
  };
  bool first = true;
  newton_krylov_hooks hooks;
  hooks.update = [&](const Eigen::VectorXd&, const Eigen::VectorXd&) {  // the density of x (the last R)
    assemble();
    if (!first) return;
    first = false;
    preconditioner_.compute(operator_);
    require(preconditioner_.info() == Eigen::Success, "field_solver", "incomplete Cholesky failed",
            "a positive definite frozen-density operator");
    if (nc > 0) factor_jump_response();
  };
  hooks.converged = [&](const Eigen::VectorXd&, const Eigen::VectorXd& r) {
    if (!(r.head(na).norm() <= mass_target)) return false;
    for (Eigen::Index j = 0; j < nc; ++j)
      if (!(std::abs(r[na + j]) <= kutta_weight * kutta_tolerance)) return false;
    return true;
  };
  newton_krylov_settings krylov = s_.newton.krylov;
  krylov.tolerance = 0.0;  // the stop is the predicate's
  const newton_krylov_result result = newton_krylov(residual, precondition, x, krylov, hooks);
  // The last call of R was at x: the solver's state is x's.
  const double norm = residual_.norm();
  out.iterations = picard + result.iterations;
  out.krylov_iterations = result.linear_iterations;
  out.residual_evaluations = result.residual_evaluations;
  out.newton_status = to_string(result.status);
  out.converged = result.converged();
  out.diverged = result.status == newton_krylov_status::non_finite || !std::isfinite(norm);
  for (double k : kutta_) out.kutta_residual = std::max(out.kutta_residual, std::abs(k));
  out.linear_iterations = linear_iterations_;
  out.residual_drop = norm / reference_residual_;
  field_figures(out);
  return out;
}

STORESEP_DECL std::vector<surface_sample> field_solver::surface() const {
  const box_grid& g = cells_.grid();
  const Eigen::Vector3d h = g.spacing();
  const double scale = h.maxCoeff();
  std::vector<surface_sample> out;
  out.reserve(cells_.walls().size());
  std::vector<Eigen::Vector3d> points;
  std::vector<double> values;
  for (const auto& wall : cells_.walls()) {
    // Plain ints, not a structured binding: the lambda below captures them (clang 14 refuses
    // a captured binding).
    const auto cell_ijk = g.ijk(wall.cell);
    const int ci = cell_ijk[0], cj = cell_ijk[1], ck = cell_ijk[2];
    // A lifting section's sharp trailing edge: the projected point sits on the edge (within a
    // cell of it), where the body's normal is ill-defined; the tangent plane there is the cell's
    // own wall (−W).
    const Eigen::Vector3d n = at_trailing_edge(wall) ? Eigen::Vector3d(-wall.vector.normalized()) : wall.normal;
    int axis = 0;
    n.cwiseAbs().minCoeff(&axis);
    const Eigen::Vector3d t1 = n.cross(Eigen::Vector3d::Unit(axis)).normalized(), t2 = n.cross(t1);
    auto gather = [&](int reach) {
      points.clear();
      values.clear();
      for (int dk = -reach; dk <= reach; ++dk)
        for (int dj = -reach; dj <= reach; ++dj)
          for (int di = -reach; di <= reach; ++di) {
            int i = ci + di, j = cj + dj, k = ck + dk;
            double sy = 1.0, sz = 1.0;  // mirror images across the symmetry planes
            if (j < 0 && g.symmetry(1)) { j = -1 - j; sy = -1.0; }
            if (k < 0 && g.symmetry(2)) { k = -1 - k; sz = -1.0; }
            if (!g.inside(i, j, k) || cells_.host(g.index(i, j, k)) != g.index(i, j, k)) continue;
            const int a = active_[static_cast<std::size_t>(g.index(i, j, k))];
            Eigen::Vector3d p = g.centre(i, j, k);
            p.y() *= sy;
            p.z() *= sz;
            if (!gamma_.empty() && !same_side(wall.point, p)) continue;  // across a lifting section
            points.push_back(p);
            values.push_back(phi_[a]);
          }
    };
    gather(1);
    if (points.size() < 14) gather(2);
    const int rows = static_cast<int>(points.size());
    Eigen::MatrixXd A(rows, 9);
    Eigen::VectorXd b(rows);
    for (int r = 0; r < rows; ++r) {
      const Eigen::Vector3d e = (points[static_cast<std::size_t>(r)] - wall.point) / scale;
      const double w = 1.0 / (1.0 + e.squaredNorm());
      A.row(r) << 1.0, t1.dot(e), t2.dot(e), e.x() * e.x(), e.y() * e.y(), e.z() * e.z(), e.x() * e.y(),
          e.x() * e.z(), e.y() * e.z();
      A.row(r) *= w;
      b[r] = w * values[static_cast<std::size_t>(r)];
    }
    Eigen::VectorXd c;
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
    // One-sided stencils at a lifting section's edges (the wing tip's trailing-edge corner) can
    // be near-degenerate for the quadratic: judge its rank with a relative 1e-6 there.
    if (!gamma_.empty()) qr.setThreshold(1e-6);
    if (rows >= 9 && qr.rank() == 9) {
      c = qr.solve(b);
    } else {  // too few neighbours for the quadratic: the linear fit
      c = Eigen::VectorXd::Zero(9);
      c.head(3) = A.leftCols(3).colPivHouseholderQr().solve(b);
    }
    surface_sample s;
    s.point = wall.point;
    s.normal = n;
    s.wall = wall.vector;
    s.velocity = (c[1] * t1 + c[2] * t2) / scale;
    const double q2 = s.velocity.squaredNorm();
    s.speed = std::sqrt(q2);
    s.pressure_coefficient = gas_.pressure_coefficient(q2);
    s.local_mach = std::sqrt(gas_.local_mach_squared(q2));
    out.push_back(s);
  }
  return out;
}

STORESEP_DECL mass_balance field_solver::mass_flux(const std::array<int, 3>& lo, const std::array<int, 3>& hi) const {
  const box_grid& g = cells_.grid();
  auto in = [&](int a) {
    if (a < 0) return false;
    const auto ijk = g.ijk(cell_of_[static_cast<std::size_t>(a)]);
    for (int d = 0; d < 3; ++d)
      if (ijk[static_cast<std::size_t>(d)] < lo[static_cast<std::size_t>(d)] ||
          ijk[static_cast<std::size_t>(d)] >= hi[static_cast<std::size_t>(d)])
        return false;
    return true;
  };
  mass_balance out;
  for (std::size_t q = 0; q < faces_.size(); ++q) {
    const face& f = faces_[q];
    const bool a = in(f.lo), b = in(f.hi);
    if (a == b) continue;
    const double flux = rho_biased_[q] * f.area * gradient_[q];  // from lo to hi
    const double outflow = a ? flux : -flux;
    out.net += outflow;
    out.inflow += std::max(0.0, -outflow);
  }
  return out;
}

}  // namespace storesep::aero::full_potential
