// The moving-store solver with an external (volume-source) velocity, aircraft_store_system::solve(
// pose, onset, added_velocity_A, scratch) (moving_store.hpp; the full-potential coupling, report
// 000 eq. 12 through panel_method.hpp's "External velocity"), against the independent path: the
// merged mesh of the same pose assembled and LU-factorised whole by panel_method and solved with
// the same added velocity. The blocks are the merged matrix's own entries and the right-hand side
// and pressure formulas are the same functions, so the only difference is GMRES's stop (1e-12 in
// the relative residual): the doublets agree to 1e-8 of max |μ| (moving_store_test.cpp's bound).
// An all-zero added velocity must give the plain solve's bits; the combined perturbation potential
// (perturbation_potentials(pose, ...)) equals the merged solver's at field points to the same bound.

#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>

#include "policy_fixtures.hpp"
#include "solver_meshes.hpp"
#include "storesep/aero/flowfield/aircraft_axes.hpp"
#include "storesep/aero/panel/moving_store.hpp"
#include "storesep/aero/panel/panel_method.hpp"
#include "storesep/aero/panel/paneling.hpp"
#include "storesep/core/error.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

namespace {
using namespace storesep;
using namespace storesep::aero::panel;

double relative_difference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).lpNorm<Eigen::Infinity>() / std::max(b.lpNorm<Eigen::Infinity>(), 1e-300);
}

/// A smooth external velocity at the centroids [m/s]: a uniform part and a linear shear, of
/// order 5 % of the 250 m/s freestream (the coupling's u_vol is a few per cent of V∞).
Eigen::Matrix3Xd smooth_velocity(const std::vector<panel_geometry>& panels) {
  Eigen::Matrix3d shear;
  shear << 1.0, -2.0, 0.5, 3.0, 0.2, -1.5, -0.7, 2.5, 1.1;
  Eigen::Matrix3Xd u(3, static_cast<Eigen::Index>(panels.size()));
  for (std::size_t j = 0; j < panels.size(); ++j)
    u.col(static_cast<Eigen::Index>(j)) = Eigen::Vector3d(4.0, -2.0, 6.0) + shear * panels[j].centroid;
  return u;
}
}  // namespace

TEST_CASE("The aircraft-store system with an added velocity equals the merged panel_method's solve(onset, u)",
          "[aero_panel][moving_store][added_velocity]") {
  const paneling_options paneling = test::coarse_paneling();
  const surface_mesh aircraft = mesh_aircraft(test::coarse_wlad(), paneling);
  const surface_mesh store = mesh_store(aero::generic_store_geometry(), aero::generic_store_cg_station, paneling);
  const Eigen::Vector3d cg0 = test::carriage_cg_A();
  const store_pose carriage{Eigen::Matrix3d::Identity(), cg0};
  const store_pose moved{(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitZ()) *
                          Eigen::AngleAxisd(-0.12, Eigen::Vector3d::UnitY())).toRotationMatrix(),
                         cg0 + Eigen::Vector3d(-0.1, 0.02, 0.4)};
  for (const double mach : {0.0, 0.6}) {
    panel_method_options o;
    o.threads = 2;
    const aircraft_store_system system(aircraft, store, mach, o, {}, carriage);
    panel_method_options merged = o;
    merged.wake_length = system.wake_length();
    for (const store_pose& pose : {carriage, moved}) {
      onset_flow onset;
      onset.freestream_A = aero::freestream_in_aircraft_axes(250.0, 0.04, 0.01);
      onset.store_velocity_A = Eigen::Vector3d(0.5, 0.1, 3.0);
      onset.store_rate_A = Eigen::Vector3d(0.05, -0.4, 0.1);
      onset.store_cg_A = pose.cg_A;
      const std::vector<panel_geometry> panels = system.physical_panels(pose);
      const Eigen::Matrix3Xd u = smooth_velocity(panels);
      aircraft_store_system::workspace ws;
      moving_store_report report;
      const panel_solution blocks = system.solve(pose, onset, u, ws, &report);
      const panel_method whole(system.merged_mesh(pose), mach, merged);
      REQUIRE(whole.physical_panels().size() == panels.size());
      for (std::size_t j = 0; j < panels.size(); ++j)
        REQUIRE((whole.physical_panels()[j].centroid - panels[j].centroid).norm() < 1e-14);
      const panel_solution direct = whole.solve(onset, u);
      const panel_solution without = whole.solve(onset);
      INFO("M " << mach << (pose.R_AB == carriage.R_AB ? ", carriage" : ", moved") << ": " << report.iterations
                << " GMRES iterations; added velocity changes mu by "
                << relative_difference(direct.doublet, without.doublet));
      // the added velocity matters (the test can fail): a few per cent of μ
      CHECK(relative_difference(direct.doublet, without.doublet) > 1e-3);
      CHECK(relative_difference(blocks.doublet, direct.doublet) < 1e-8);
      CHECK(relative_difference(blocks.source, direct.source) < 1e-8);
      CHECK(relative_difference(blocks.wake_doublet, direct.wake_doublet) < 1e-8);
      CHECK((blocks.pressure_coefficient - direct.pressure_coefficient).lpNorm<Eigen::Infinity>() < 1e-7);
      CHECK((blocks.pressure_coefficient_linear - direct.pressure_coefficient_linear).lpNorm<Eigen::Infinity>() < 1e-7);
      CHECK((blocks.surface_velocity - direct.surface_velocity).lpNorm<Eigen::Infinity>() < 1e-7 * 250.0);

      // all-zero added velocity: the plain solve's bits
      const panel_solution zero = system.solve(pose, onset, Eigen::Matrix3Xd::Zero(3, u.cols()), ws);
      const panel_solution plain = system.solve(pose, onset, ws);
      CHECK(zero.doublet == plain.doublet);
      CHECK(zero.source == plain.source);
      CHECK(zero.pressure_coefficient == plain.pressure_coefficient);
      CHECK(zero.pressure_coefficient_linear == plain.pressure_coefficient_linear);

      // φ of the combined solution at field points: against the merged solver's direct sum
      Eigen::Matrix3Xd points(3, 4);
      points.col(0) = pose.cg_A + Eigen::Vector3d(0.0, 0.0, 0.5);
      points.col(1) = pose.cg_A + Eigen::Vector3d(1.5, 0.3, -0.2);
      points.col(2) = cg0 + Eigen::Vector3d(-2.0, 1.0, -0.6);
      points.col(3) = Eigen::Vector3d(3.0, -2.0, 1.0);
      Eigen::VectorXd phi_blocks, phi_direct;
      system.perturbation_potentials(pose, blocks, points, phi_blocks);
      whole.perturbation_potentials(direct, points, phi_direct);
      CHECK(relative_difference(phi_blocks, phi_direct) < 1e-8);
      CHECK(phi_direct.cwiseAbs().maxCoeff() > 0.0);
    }
  }
  // a wrong column count is refused by name
  const aircraft_store_system system(aircraft, store, 0.3, {}, {}, carriage);
  aircraft_store_system::workspace ws;
  onset_flow onset;
  onset.freestream_A = aero::freestream_in_aircraft_axes(250.0, 0.0, 0.0);
  onset.store_cg_A = cg0;
  bool refused = false;
  try {
    (void)system.solve(carriage, onset, Eigen::Matrix3Xd::Zero(3, 3), ws);
  } catch (const invalid_input& e) {
    refused = e.field() == "added_velocity_A";
  }
  CHECK(refused);
}

}  // namespace STORESEP_UNITY_ID
