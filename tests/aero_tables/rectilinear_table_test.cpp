// The N-dimensional rectilinear table behind every tabulated aero model (report 003 B.4: linear
// interpolation of tabulated coefficients; grid surveys of report 000/003): exact at the nodes,
// exact for multilinear data, second order for smooth data, slopes of the interpolant, dual
// numbers through the lookup, the out-of-range policy, and the input checks.
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <cmath>
#include <random>

#include "query_fixture.hpp"
#include "support/validation_figure.hpp"
#include "storesep/aero/tables/rectilinear_table.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::aero;

namespace {
constexpr double eps = 2.220446049250313e-16;

std::vector<table_axis> three_axes(out_of_range p = out_of_range::error) {
  return {table_axis("dz", {0.0, 0.3, 0.5, 1.2, 2.0}, p),
          table_axis("theta", {-0.2, -0.05, 0.0, 0.1, 0.25, 0.4}, p),
          table_axis("mach", {0.6, 0.8, 0.95}, p)};
}

/// f = a + b x + c y + d z + e xy + g xz + h yz + k xyz: linear in each variable separately.
double multilinear(double x, double y, double z) {
  return 0.7 - 1.3 * x + 2.1 * y + 0.4 * z + 0.9 * x * y - 1.7 * x * z + 0.6 * y * z + 2.3 * x * y * z;
}
}  // namespace

TEST_CASE("A rectilinear table returns the tabulated value at every node (report 003 B.4 interpolation)",
          "[aero][tables]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto axes = three_axes();
  std::vector<double> values(5 * 6 * 3 * 6);
  for (double& v : values) v = u(rng);
  const rectilinear_table<6> table("table", axes, values);
  for (std::size_t i = 0; i < 5; ++i)
    for (std::size_t j = 0; j < 6; ++j)
      for (std::size_t k = 0; k < 3; ++k) {
        const std::array<double, 3> p{axes[0].nodes()[i], axes[1].nodes()[j], axes[2].nodes()[k]};
        const Eigen::Matrix<double, 6, 1> v = table.value(p);
        const std::size_t node = (i * 6 + j) * 3 + k;
        for (int c = 0; c < 6; ++c) {
          // Interior nodes have weight 0 (bit-exact); a last node is reached with weight 1 as
          // lo + (hi - lo), one subtraction and one addition: at most 2 roundings of |v| <= 2.
          INFO("node " << i << " " << j << " " << k << " component " << c);
          CHECK(std::abs(v(c) - values[node * 6 + c]) <= 4.0 * eps);
        }
      }
}

TEST_CASE("A multilinear function is reproduced exactly everywhere inside the grid (report 003 B.4)",
          "[aero][tables]") {
  const auto t = rectilinear_table<1>::sample("f", three_axes(), [](std::span<const double> p) {
    return multilinear(p[0], p[1], p[2]);
  });
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(0.0, 2.0), uy(-0.2, 0.4), uz(0.6, 0.95);
  double worst = 0.0;
  for (int n = 0; n < 2000; ++n) {
    const double x = ux(rng), y = uy(rng), z = uz(rng);
    worst = std::max(worst, std::abs(t.value({x, y, z}) - multilinear(x, y, z)));
  }
  // Exact in exact arithmetic; in doubles 7 lerps of numbers |f| < 10, each a few roundings:
  // 1e-14 is ~50 eps |f|. An interpolation error (a wrong weight or corner) would be O(0.1).
  INFO("largest deviation " << worst);
  CHECK(worst <= 1e-14);
}

TEST_CASE("A smooth function is interpolated with an error that falls at second order in the spacing",
          "[aero][tables]") {
  auto f = [](double x, double y) { return std::sin(2.0 * x) * std::cos(1.5 * y) + 0.3 * x * x * y; };
  auto error_at = [&](int cells) {
    std::vector<double> xs, ys;
    for (int i = 0; i <= cells; ++i) xs.push_back(1.0 * i / cells);
    for (int i = 0; i <= cells; ++i) ys.push_back(-0.5 + 1.0 * i / cells);
    const auto t = rectilinear_table<1>::sample(
        "f", {table_axis("x", xs), table_axis("y", ys)},
        [&](std::span<const double> p) { return f(p[0], p[1]); });
    double worst = 0.0;
    for (int i = 0; i <= 97; ++i)
      for (int j = 0; j <= 89; ++j) {
        const double x = i / 97.0, y = -0.5 + j / 89.0;
        worst = std::max(worst, std::abs(t.value({x, y}) - f(x, y)));
      }
    return worst;
  };
  const double e8 = error_at(8), e16 = error_at(16), e32 = error_at(32);
  // Bound: |e| <= (hx^2 max|f_xx| + hy^2 max|f_yy|)/8 with |f_xx| <= 4 + 0.3, |f_yy| <= 2.25.
  const double h = 1.0 / 8;
  CHECK(e8 <= h * h * (4.3 + 2.25) / 8.0);
  // Second order: halving h divides the error by 4 (the sampled maximum is not exactly at the
  // worst point, hence the band 3.5..4.5).
  INFO("errors " << e8 << " " << e16 << " " << e32);
  {
    const char* group = "Table interpolation (report 003 B.4)";
    const char* src = "exact function; bound (hx^2 max|f_xx| + hy^2 max|f_yy|) / 8";
    const int cells[] = {8, 16, 32};
    const double errors[] = {e8, e16, e32};
    for (int i = 0; i < 3; ++i) {
      const double hi = 1.0 / cells[i];
      test::validation_figure(group, "bilinear interpolation error, " + std::to_string(cells[i]) + " cells", errors[i],
                              0.0, hi * hi * (4.3 + 2.25) / 8.0, "", src,
                              test::figure_series{"bilinear interpolation error vs spacing", "h", hi});
    }
    test::validation_figure(group, "error ratio on halving (8 -> 16 cells)", e8 / e16, 4.0, 0.5, "", "second order");
    test::validation_figure(group, "error ratio on halving (16 -> 32 cells)", e16 / e32, 4.0, 0.5, "", "second order");
  }
  CHECK(e8 / e16 == Approx(4.0).margin(0.5));
  CHECK(e16 / e32 == Approx(4.0).margin(0.5));
}

TEST_CASE("The gradient of a table is the exact slope of its multilinear interpolant",
          "[aero][tables]") {
  const auto t = rectilinear_table<1>::sample("f", three_axes(), [](std::span<const double> p) {
    return multilinear(p[0], p[1], p[2]);
  });
  const double x = 0.77, y = 0.13, z = 0.71;
  const Eigen::VectorXd g = t.gradient({x, y, z});
  // The interpolant equals f inside the grid, so its slopes are f's partial derivatives.
  const double fx = -1.3 + 0.9 * y - 1.7 * z + 2.3 * y * z;
  const double fy = 2.1 + 0.9 * x + 0.6 * z + 2.3 * x * z;
  const double fz = 0.4 - 1.7 * x + 0.6 * y + 2.3 * x * y;
  REQUIRE(g.size() == 3);
  // Round-off of the slope reduction: differences of values |f| < 10 divided by spacings
  // >= 0.05: ~ 10 * 8 eps / 0.05, below 1e-12.
  CHECK(g(0) == Approx(fx).margin(1e-12));
  CHECK(g(1) == Approx(fy).margin(1e-12));
  CHECK(g(2) == Approx(fz).margin(1e-12));
}

TEST_CASE("Dual numbers carry the interpolant's derivative through a table lookup (STYLE section 4)",
          "[aero][tables][autodiff]") {
  using AD = Eigen::AutoDiffScalar<Eigen::Vector3d>;
  const auto t = rectilinear_table<1>::sample("f", three_axes(), [](std::span<const double> p) {
    return std::sin(p[0]) * std::exp(p[1]) + p[2] * p[2];
  });
  const double x = 1.4, y = 0.05, z = 0.9;
  const std::array<AD, 3> p{AD(x, 3, 0), AD(y, 3, 1), AD(z, 3, 2)};
  const AD v = t.value(p);
  const Eigen::VectorXd g = t.gradient(std::array<double, 3>{x, y, z});
  CHECK(v.value() == Approx(t.value({x, y, z})).epsilon(0).margin(0));
  // Same arithmetic on the value part; the derivative is w' = 1/h per axis times the same
  // differences: equal to the analytic slope up to a few roundings.
  for (int d = 0; d < 3; ++d) CHECK(v.derivatives()(d) == Approx(g(d)).margin(1e-13));
}

TEST_CASE("A first-axis-fastest value array gives the same table as its last-axis-fastest transpose",
          "[aero][tables]") {
  const std::vector<table_axis> axes{table_axis("a", {0.0, 1.0, 3.0}), table_axis("b", {0.0, 2.0})};
  // Node (i, j) holds 10 i + j.
  const std::vector<double> c_order{0, 1, 10, 11, 20, 21};   // j fastest
  const std::vector<double> f_order{0, 10, 20, 1, 11, 21};   // i fastest
  const rectilinear_table<1> tc("c", axes, c_order, axis_order::last_axis_fastest);
  const rectilinear_table<1> tf("f", axes, f_order, axis_order::first_axis_fastest);
  for (double a : {0.0, 0.5, 1.7, 3.0})
    for (double b : {0.0, 0.3, 2.0}) CHECK(tc.value({a, b}) == tf.value({a, b}));
  const std::array<std::size_t, 2> node{2, 1};
  CHECK(tf.node_value(node) == 21.0);
}

TEST_CASE("Out of range, a clamped axis holds the edge value and an erroring axis throws naming the table, variable and value",
          "[aero][tables][out_of_range]") {
  const auto f = [](std::span<const double> p) { return multilinear(p[0], p[1], p[2]); };
  SECTION("clamp") {
    const auto t = rectilinear_table<1>::sample("grid", three_axes(out_of_range::clamp), f);
    // Held at the edge: the value there, bit for bit the edge lookup, and zero slope along dz.
    CHECK(t.value({-0.4, 0.1, 0.8}) == t.value({0.0, 0.1, 0.8}));
    CHECK(t.value({5.0, 0.1, 0.8}) == t.value({2.0, 0.1, 0.8}));
    CHECK(t.value({5.0, 0.9, 0.5}) == t.value({2.0, 0.4, 0.6}));
    CHECK(t.value({2.0, 0.4, 0.6}) == Approx(multilinear(2.0, 0.4, 0.6)).margin(1e-14));
    const Eigen::VectorXd g = t.gradient({5.0, 0.1, 0.8});
    CHECK(g(0) == 0.0);
    CHECK(g(1) != 0.0);
  }
  SECTION("error") {
    const auto t = rectilinear_table<1>::sample("grid", three_axes(out_of_range::error), f);
    try {
      (void)t.value({0.5, 0.45, 0.8});
      FAIL("no table_range_error");
    } catch (const table_range_error& e) {
      const std::string w = e.what();
      CHECK(e.table() == "grid");
      CHECK(e.variable() == "theta");
      CHECK(e.value() == 0.45);
      CHECK(e.lower() == -0.2);
      CHECK(e.upper() == 0.4);
      CHECK(w.find("'grid'") != std::string::npos);
      CHECK(w.find("'theta' = 0.45") != std::string::npos);
      CHECK(w.find("[-0.2, 0.4]") != std::string::npos);
      CHECK(w.find(" at t = ") == std::string::npos);  // no time: not an aero model's lookup
      CHECK(e.at_time(0.125).time().value() == 0.125);
      CHECK(std::string(e.at_time(0.125).what()).find("at t = 0.125 s") != std::string::npos);
    }
    CHECK_THROWS_AS(t.value({-1e-3, 0.0, 0.8}), table_range_error);
    // Round-off beyond an edge (1e-12 of the span) is the edge, not a departure.
    CHECK(t.value({2.0 + 1e-14, 0.0, 0.8}) == t.value({2.0, 0.0, 0.8}));
  }
  SECTION("per-axis policy") {
    const std::vector<table_axis> axes{table_axis("dz", {0.0, 1.0}, out_of_range::error),
                                       table_axis("mach", {0.6, 0.9}, out_of_range::clamp)};
    const rectilinear_table<1> t("mixed", axes, {1.0, 2.0, 3.0, 4.0});
    CHECK(t.value({0.5, 1.2}) == 3.0);
    CHECK_THROWS_AS(t.value({1.5, 0.7}), table_range_error);
  }
}

TEST_CASE("Bad table input is refused with invalid_input naming the field",
          "[aero][tables][input]") {
  using test::invalid_input_from;
  CHECK(invalid_input_from([] { table_axis("dz", {0.0, 0.5, 0.5, 1.0}); }).field() ==
        "axis.dz.nodes[2]");
  CHECK(invalid_input_from([] { table_axis("dz", {0.0, 0.5, 0.2}); }).field() == "axis.dz.nodes[2]");
  CHECK(invalid_input_from([] { table_axis("dz", {0.0, NAN}); }).field() == "axis.dz.nodes[1]");
  CHECK(invalid_input_from([] { table_axis("dz", {0.0}); }).field() == "axis.dz.nodes.size");
  CHECK(invalid_input_from([] { table_axis("", {0.0, 1.0}); }).field() == "axis.name");
  const std::vector<table_axis> axes{table_axis("dz", {0.0, 1.0}), table_axis("mach", {0.6, 0.8, 0.9})};
  {
    const invalid_input e = invalid_input_from([&] { rectilinear_table<6>("aero.grid", axes, std::vector<double>(35)); });
    CHECK(e.field() == "aero.grid.values.size");
    CHECK(e.value() == "35");
    CHECK(std::string(e.what()).find("36 = 6 per node x 2 (dz) x 3 (mach)") != std::string::npos);
  }
  {
    std::vector<double> v(36, 0.0);
    v[13] = NAN;
    const invalid_input e = invalid_input_from([&] { rectilinear_table<6>("aero.grid", axes, v); });
    CHECK(e.field() == "aero.grid.values[13]");
    // Value 13 is node 2 = (dz 0, mach 0.9), component 1.
    CHECK(std::string(e.what()).find("dz = 0, mach = 0.9") != std::string::npos);
  }
  CHECK(invalid_input_from([&] {
          rectilinear_table<1>("t", {table_axis("dz", {0.0, 1.0}), table_axis("dz", {0.0, 1.0})},
                               std::vector<double>(4));
        }).field() == "t.axes[1].name");
  CHECK(invalid_input_from([] { rectilinear_table<1>("t", {}, {}); }).field() == "t.axes.size");
  const rectilinear_table<1> t2("t2", {table_axis("a", {0.0, 1.0}), table_axis("b", {0.0, 1.0})},
                                {0.0, 1.0, 2.0, 3.0});
  CHECK(invalid_input_from([&] { (void)t2.value({0.5}); }).field() == "t2.query");
}

}  // namespace STORESEP_UNITY_ID
