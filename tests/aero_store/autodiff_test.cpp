// The slender-body policy on an Eigen AutoDiff scalar (STYLE section 4): in a uniform flowfield
// the derivatives of the coefficients with respect to the store's velocity and pitch rate equal
// central differences of the double model.
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "store_query.hpp"
#include "storesep/aero/flowfield/uniform_flowfield.hpp"
#include "storesep/aero/slender_body_aero.hpp"
#include "storesep/aero/store/generic_store.hpp"
#include "support/helpers.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;

TEST_CASE("The slender-body policy differentiates with AutoDiff through the store's motion, matching central differences",
          "[aero_store][policy][autodiff]") {
  using AD = Eigen::AutoDiffScalar<Eigen::Vector2d>;
  const auto f = test::generic_flight();
  const auto mp = test::generic_store();
  const aero::slender_body_aero<double, aero::uniform_flowfield> m(
      aero::generic_store_geometry(), 0.3, {}, aero::uniform_flowfield(f.airspeed));
  const auto mad = m.cast<AD>();

  // A store falling at 12 m/s, pitched 6° and yawed 2°, pitching at 0.4 rad/s, rolling at 1.
  rigid_body_state<double> x = test::store_at(0.1047, 0.035, Eigen::Vector3d(1.0, 0.4, -0.1));
  x.v_WB_W = Eigen::Vector3d(-2.0, 0.5, 12.0);

  rigid_body_state<AD> xa = x.cast<AD>();
  xa.v_WB_W.z() = AD(x.v_WB_W.z(), 2, 0);   // d/d(v_z)
  xa.w_WB_B.y() = AD(x.w_WB_B.y(), 2, 1);   // d/d(q)
  flight_condition<AD> fa;
  fa.density = f.density;
  fa.speed_of_sound = f.speed_of_sound;
  fa.airspeed = f.airspeed;
  const mass_properties<AD> mpa = mp.cast<AD>();
  const store_airflow<AD> aira = compute_airflow(xa, fa);
  const load_query<AD> qa{AD(0.0), xa, aira, fa, mpa, 0, {}};
  const aero_coefficients<AD> ca = mad.coefficients(qa);

  auto central = [&](int which, auto member) {
    const double h = which == 0 ? 1e-3 : 1e-5;  // [m/s], [rad/s]
    auto at = [&](double s) {
      rigid_body_state<double> y = x;
      if (which == 0) y.v_WB_W.z() += s; else y.w_WB_B.y() += s;
      return member(test::coefficients_at(m, y, f, mp));
    };
    return (at(h) - at(-h)) / (2 * h);
  };
  auto CN = [](const aero_coefficients<double>& c) { return c.CN; };
  auto Cm = [](const aero_coefficients<double>& c) { return c.Cm; };
  auto Cl = [](const aero_coefficients<double>& c) { return c.Cl; };
  // Values equal the double model's to round-off.
  const auto cd = test::coefficients_at(m, x, f, mp);
  CHECK(ca.CN.value() == Approx(cd.CN).epsilon(1e-13));
  CHECK(ca.Cm.value() == Approx(cd.Cm).epsilon(1e-13));
  // Central differences: truncation O(h²) of smooth terms (tiny) and round-off ~1e-16/h; the
  // table of C_dc is piecewise linear and the state sits inside one segment: 1e-6 relative.
  CHECK(ca.CN.derivatives()(0) == Approx(central(0, CN)).epsilon(1e-6));
  CHECK(ca.Cm.derivatives()(0) == Approx(central(0, Cm)).epsilon(1e-6));
  CHECK(ca.CN.derivatives()(1) == Approx(central(1, CN)).epsilon(1e-6));
  CHECK(ca.Cm.derivatives()(1) == Approx(central(1, Cm)).epsilon(1e-6));
  CHECK(ca.Cl.derivatives()(1) == Approx(central(1, Cl)).margin(1e-9));
}

}  // namespace STORESEP_UNITY_ID
