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
}

STORESEP_DECL void field_solver::set_conditions(double mach, density_bias bias) {
  s_.mach = mach;
  s_.bias = bias;
  s_.validate("field_solver");
  gas_.mach = mach;
  far_.beta = std::sqrt(1.0 - mach * mach);
}

STORESEP_DECL double field_solver::boundary_value(const face& f) const {
  return s_.dipole_far_field ? far_.potential(f.centre) : f.centre.x();
}

STORESEP_DECL void field_solver::evaluate() {
  const int na = unknowns();
  gradient_.resize(faces_.size());
  for (std::size_t q = 0; q < faces_.size(); ++q) {
    const face& f = faces_[q];
    const double lo = f.lo >= 0 ? phi_[f.lo] : boundary_value(f);
    const double hi = f.hi >= 0 ? phi_[f.hi] : boundary_value(f);
    gradient_[q] = (hi - lo) / f.distance;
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
  for (const auto& gf : green_) {
    const double phi = 0.5 * (phi_[gf.lo] + phi_[gf.hi]) - gf.centre.x();  // perturbation
    double dphi = (phi_[gf.hi] - phi_[gf.lo]) / h[gf.dir] - (gf.dir == 0 ? 1.0 : 0.0);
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
STORESEP_DECL int field_solver::conjugate_gradient(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  x = Eigen::VectorXd::Zero(b.size());
  const double target = s_.linear_tolerance * b.norm();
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

STORESEP_DECL field_diagnostics field_solver::solve() {
  field_diagnostics out;
  if (s_.dipole_far_field) far_.moment = measured_moment();
  evaluate();
  double norm = residual_.norm();
  const double initial = norm;  // the divergence guard's references
  double smallest = norm;
  Eigen::VectorXd step;
  for (int it = 0; it < s_.max_iterations && std::isfinite(norm); ++it) {
    if (norm <= s_.residual_drop * reference_residual_) { out.converged = true; break; }
    assemble();
    if (it == 0) {
      preconditioner_.compute(operator_);
      require(preconditioner_.info() == Eigen::Success, "field_solver", "incomplete Cholesky failed",
              "a positive definite frozen-density operator");
    }
    linear_iterations_ += conjugate_gradient(residual_, step);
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
  if (!out.converged && norm <= s_.residual_drop * reference_residual_) out.converged = true;
  if (!std::isfinite(norm)) out.diverged = true;
  out.linear_iterations = linear_iterations_;
  out.residual_drop = norm / reference_residual_;
  out.dipole = far_.moment;
  for (std::size_t a = 0; a < mach2_.size(); ++a) {
    const double mach = std::sqrt(mach2_[a]);
    out.max_local_mach = std::max(out.max_local_mach, mach);
    if (cells_.wall_of(cell_of_[a]) < 0) out.max_uncut_mach = std::max(out.max_uncut_mach, mach);
    if (mach > 1.0) ++out.supersonic_cells;
  }
  for (const auto& p : surface()) out.max_surface_mach = std::max(out.max_surface_mach, p.local_mach);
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
    const auto [ci, cj, ck] = g.ijk(wall.cell);
    const Eigen::Vector3d n = wall.normal;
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
