#pragma once
/// @file
/// Definitions of `full_potential_flowfield.hpp` (the compiled-once form:
/// src/aero_full_potential_flowfield.cpp).

#include "storesep/aero/full_potential/full_potential_flowfield.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "storesep/core/parallel_for.hpp"

namespace storesep::aero::full_potential {

STORESEP_DECL full_potential_flowfield::full_potential_flowfield(const field_solver& solver,
                                                                 const field_diagnostics& solved,
                                                                 const solver_placement& placement, double airspeed,
                                                                 const full_potential_flowfield_options& options) {
  require(solved.converged && std::isfinite(solved.residual_drop), "flowfield.solver.converged", solved.residual_drop,
          "a converged field_solver::solve() (the value: its final residual drop)",
          "solve() again, with more iterations or Mach continuation");
  require(solved.dipole == solver.far_field().moment, "flowfield.solver.dipole", solved.dipole.transpose(),
          "the diagnostics of this solver's last solve() (its far-field moment " +
              storesep::detail::to_text(solver.far_field().moment.transpose()) + ")");
  require(std::isfinite(airspeed) && airspeed > 0.0, "flight.airspeed", airspeed, "an airspeed > 0 m/s");
  placement.validate("flowfield.placement");
  options.validate("flowfield.options");
  const cut_cells& cells = solver.cells();
  const box_grid& g = cells.grid();
  auto d = std::make_shared<data>(data{g, cells.body(), solver.far_field(), solved, placement, options, airspeed,
                                       solver.settings().mach, {}, {}, {}});
  const std::array<int, 3> n{g.count(0), g.count(1), g.count(2)};
  const std::array<int, 3> N{n[0] + 2, n[1] + 2, n[2] + 2};
  d->nodes = N;
  const std::size_t total = static_cast<std::size_t>(N[0]) * static_cast<std::size_t>(N[1]) * static_cast<std::size_t>(N[2]);
  const auto node = [&](int i, int j, int k) {  // i, j, k ∈ [−1, n]: cell indices
    return static_cast<std::size_t>((i + 1) + N[0] * ((j + 1) + N[1] * (k + 1)));
  };
  // The image inside the box of a ghost beyond a symmetry face (the mirror of the first layer).
  const auto mirrored = [&](std::array<int, 3> c, Eigen::Vector3d& sign) {
    sign = Eigen::Vector3d::Ones();
    for (int a = 1; a < 3; ++a)
      if (c[static_cast<std::size_t>(a)] < 0 && g.symmetry(a)) {
        c[static_cast<std::size_t>(a)] = 0;
        sign[a] = -1.0;
      }
    return c;
  };
  // Φ on the lattice: the cells' own unknowns, the far field (or the mirror) on the ghosts.
  std::vector<double> phi(total, 0.0);
  std::vector<unsigned char> valued(total, 0);
  const Eigen::VectorXd& potential = solver.potential();
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const int c = g.index(i, j, k);
        if (cells.host(c) != c) continue;  // solid, or a merged sliver (its host's value is elsewhere)
        phi[node(i, j, k)] = potential[solver.active(c)];
        valued[node(i, j, k)] = 1;
      }
  const auto is_ghost = [&](int i, int j, int k) { return !g.inside(i, j, k); };
  for (int k = -1; k <= n[2]; ++k)
    for (int j = -1; j <= n[1]; ++j)
      for (int i = -1; i <= n[0]; ++i) {
        if (!is_ghost(i, j, k)) continue;
        Eigen::Vector3d sign;
        const auto m = mirrored({i, j, k}, sign);
        if (g.inside(m[0], m[1], m[2])) {
          phi[node(i, j, k)] = phi[node(m[0], m[1], m[2])];
          valued[node(i, j, k)] = valued[node(m[0], m[1], m[2])];
        } else {
          phi[node(i, j, k)] = d->far.potential(g.centre(m[0], m[1], m[2]));
          valued[node(i, j, k)] = 1;
        }
      }
  // Node velocities of the fluid cells: central differences, one-sided beside a node without a value.
  d->velocity.assign(total, Eigen::Vector3d::Zero());
  d->extended.assign(total, 1);
  const Eigen::Vector3d h = g.spacing();
  const std::array<std::size_t, 3> stride{1, static_cast<std::size_t>(N[0]), static_cast<std::size_t>(N[0]) * static_cast<std::size_t>(N[1])};
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const std::size_t p = node(i, j, k);
        if (!valued[p]) continue;
        Eigen::Vector3d v;
        bool complete = true;
        for (int a = 0; a < 3; ++a) {
          const std::size_t lo = p - stride[static_cast<std::size_t>(a)], hi = p + stride[static_cast<std::size_t>(a)];
          // A neighbour counts through an open face only (as the solver couples them): never
          // across a closed wall, e.g. a thin body's other side.
          const bool use_lo = valued[lo] && cells.aperture(a, i, j, k) > 0.0;
          const bool use_hi = valued[hi] && cells.aperture(a, i + (a == 0), j + (a == 1), k + (a == 2)) > 0.0;
          if (use_lo && use_hi) v[a] = (phi[hi] - phi[lo]) / (2.0 * h[a]);
          else if (use_hi) v[a] = (phi[hi] - phi[p]) / h[a];
          else if (use_lo) v[a] = (phi[p] - phi[lo]) / h[a];
          else complete = false;
        }
        if (!complete) continue;  // no neighbour along an axis: extended like a solid cell
        v.x() -= 1.0;             // the perturbation (U∞ = 1 along +x)
        d->velocity[p] = v;
        d->extended[p] = 0;
      }
  // Extension into solid cells and slivers: Jacobi passes of face-neighbour means, layer by layer.
  std::vector<std::size_t> pending;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        if (d->extended[node(i, j, k)]) pending.push_back(node(i, j, k));
  std::vector<unsigned char> known(total, 0);
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) known[node(i, j, k)] = d->extended[node(i, j, k)] ? 0 : 1;
  while (!pending.empty()) {
    std::vector<std::pair<std::size_t, Eigen::Vector3d>> filled;
    std::vector<std::size_t> left;
    for (std::size_t p : pending) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      int count = 0;
      const int pi = static_cast<int>(p % stride[1]) - 1, pj = static_cast<int>((p / stride[1]) % static_cast<std::size_t>(N[1])) - 1,
                pk = static_cast<int>(p / stride[2]) - 1;
      const std::array<int, 3> c{pi, pj, pk};
      for (int a = 0; a < 3; ++a)
        for (int s : {-1, 1}) {
          std::array<int, 3> q = c;
          q[static_cast<std::size_t>(a)] += s;
          if (!g.inside(q[0], q[1], q[2])) continue;
          const std::size_t o = node(q[0], q[1], q[2]);
          if (known[o]) { sum += d->velocity[o]; ++count; }
        }
      if (count) filled.emplace_back(p, sum / count);
      else left.push_back(p);
    }
    require(!filled.empty(), "flowfield.solver.cells", left.size(), "fluid cells next to every solid region");
    for (const auto& [p, v] : filled) {
      d->velocity[p] = v;
      known[p] = 1;
    }
    pending.swap(left);
  }
  // Ghost velocities: the mirror image, or the far field's.
  for (int k = -1; k <= n[2]; ++k)
    for (int j = -1; j <= n[1]; ++j)
      for (int i = -1; i <= n[0]; ++i) {
        if (!is_ghost(i, j, k)) continue;
        Eigen::Vector3d sign;
        const auto m = mirrored({i, j, k}, sign);
        const std::size_t p = node(i, j, k);
        if (g.inside(m[0], m[1], m[2])) {
          d->velocity[p] = sign.cwiseProduct(d->velocity[node(m[0], m[1], m[2])]);
          d->extended[p] = d->extended[node(m[0], m[1], m[2])];
        } else {
          d->velocity[p] = sign.cwiseProduct(far_field_perturbation(d->far, g.centre(m[0], m[1], m[2])));
          d->extended[p] = 0;
        }
      }
  d_ = std::move(d);
}

STORESEP_DECL bool full_potential_flowfield::in_box(const Eigen::Vector3d& p_S) const {
  const box_grid& g = d_->grid;
  Eigen::Vector3d q = p_S;
  for (int a = 1; a < 3; ++a)
    if (g.symmetry(a)) q[a] = std::abs(q[a]);
  return (q.array() >= g.lower().array()).all() && (q.array() <= g.upper().array()).all();
}

namespace detail {
inline Eigen::Vector3d interpolated_perturbation(const box_grid& g, const std::array<int, 3>& N,
                                                 const std::vector<Eigen::Vector3d>& velocity,
                                                 const std::vector<unsigned char>& extended, const implicit_body& body,
                                                 const dipole_far_field& far, double interior_depth,
                                                 const Eigen::Vector3d& p_S, const Eigen::Vector3d* p_A) {
  Eigen::Vector3d q = p_S, sign = Eigen::Vector3d::Ones();
  for (int a = 1; a < 3; ++a)
    if (g.symmetry(a) && q[a] < 0.0) {
      q[a] = -q[a];
      sign[a] = -1.0;
    }
  const Eigen::Vector3d lower = g.lower(), upper = g.upper();
  if (!((q.array() >= lower.array()).all() && (q.array() <= upper.array()).all()))
    return sign.cwiseProduct(far_field_perturbation(far, q));
  const Eigen::Vector3d h = g.spacing();
  std::array<int, 3> c{};
  Eigen::Vector3d f;
  for (int a = 0; a < 3; ++a) {
    const double s = (q[a] - lower[a]) / h[a] + 0.5;  // lattice coordinate (node 0: the low ghost)
    c[static_cast<std::size_t>(a)] = std::clamp(static_cast<int>(std::floor(s)), 0, N[static_cast<std::size_t>(a)] - 2);
    f[a] = std::clamp(s - c[static_cast<std::size_t>(a)], 0.0, 1.0);
  }
  const std::size_t sy = static_cast<std::size_t>(N[0]), sz = sy * static_cast<std::size_t>(N[1]);
  const std::size_t base = static_cast<std::size_t>(c[0]) + sy * static_cast<std::size_t>(c[1]) + sz * static_cast<std::size_t>(c[2]);
  bool touches_extended = false;
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (int corner = 0; corner < 8; ++corner) {
    const int bx = corner & 1, by = (corner >> 1) & 1, bz = (corner >> 2) & 1;
    const std::size_t o = base + static_cast<std::size_t>(bx) + sy * static_cast<std::size_t>(by) + sz * static_cast<std::size_t>(bz);
    const double w = (bx ? f.x() : 1.0 - f.x()) * (by ? f.y() : 1.0 - f.y()) * (bz ? f.z() : 1.0 - f.z());
    v += w * velocity[o];
    touches_extended = touches_extended || extended[o];
  }
  if (touches_extended && std::isfinite(interior_depth)) {
    const double level = body.level(q), limit = -interior_depth * h.maxCoeff();
    if (!(level >= limit)) {
      std::ostringstream where;
      where.precision(17);
      if (p_A) where << p_A->transpose() << " m (A axes; ";
      where << p_S.transpose() << " m in the solver's frame";
      if (p_A) where << ")";
      require(false, "flowfield.point", where.str(),
              "a point in the fluid or within " + storesep::detail::to_text(interior_depth) + " cells of the body '" +
                  body.name() + "' (its level there: " + storesep::detail::to_text(level) + " m)",
              "a point deep inside a body of the aircraft: check the store's placement, or raise "
              "flowfield.options.interior_depth");
    }
  }
  return sign.cwiseProduct(v);
}
}  // namespace detail

STORESEP_DECL Eigen::Vector3d full_potential_flowfield::solver_frame_perturbation(const Eigen::Vector3d& p_S) const {
  require(p_S.allFinite(), "flowfield.point", p_S.transpose(), "finite coordinates [m]");
  const data& d = *d_;
  return detail::interpolated_perturbation(d.grid, d.nodes, d.velocity, d.extended, d.body, d.far,
                                           d.options.interior_depth, p_S, nullptr);
}

STORESEP_DECL Eigen::Vector3d full_potential_flowfield::perturbation_velocity(const Eigen::Vector3d& p_A) const {
  require(p_A.allFinite(), "flowfield.point", p_A.transpose(), "finite coordinates [m] (A axes)");
  const data& d = *d_;
  const Eigen::Matrix3d& R = d.placement.axes_A;
  const Eigen::Vector3d p_S = R.transpose() * (p_A - d.placement.origin_A);
  return d.airspeed * (R * detail::interpolated_perturbation(d.grid, d.nodes, d.velocity, d.extended, d.body, d.far,
                                                             d.options.interior_depth, p_S, &p_A));
}

STORESEP_DECL void full_potential_flowfield::perturbation_velocities(const Eigen::Matrix3Xd& points_A,
                                                                     Eigen::Matrix3Xd& out_A) const {
  out_A.resize(3, points_A.cols());
  parallel_for(
      points_A.cols(), d_->options.threads,
      [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
        for (std::ptrdiff_t c = begin; c < end; ++c) out_A.col(c) = perturbation_velocity(points_A.col(c));
      },
      256);
}

STORESEP_DECL std::vector<std::string> flowfield_validity_warnings(const full_potential_flowfield& f, double mach) {
  std::vector<std::string> out;
  if (std::abs(mach - f.mach()) > 1e-3) {
    std::ostringstream os;
    os << "the full-potential flowfield was solved at M " << f.mach() << " and is used at M " << mach
       << ": its compressibility (the Goethert stretch, the density) is that of M " << f.mach();
    out.push_back(os.str());
  }
  const field_diagnostics& d = f.diagnostics();
  const double local = std::max(d.max_uncut_mach, d.max_surface_mach);
  if (local > 1.3) {
    std::ostringstream os;
    os << "the full-potential flowfield reaches local Mach " << local
       << " (above 1.3): the isentropic shock is too strong and too far aft there (report 000; brief P4)";
    out.push_back(os.str());
  }
  return out;
}

}  // namespace storesep::aero::full_potential
