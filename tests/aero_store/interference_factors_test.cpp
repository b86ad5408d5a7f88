// Wing-body interference factors against NACA Report 1307 (Pitts, Nielsen, Kaattari).
#include "storesep/aero/store/interference_factors.hpp"
#include "storesep/core/error.hpp"
#include "support/helpers.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using storesep::aero::store::slender_body_interference;

TEST_CASE("K_W(B) and K_B(W) match NACA Report 1307's slender-body values at r/s = 0.25 and 0.5",
          "[aero_store][interference]") {
  // NACA Report 1307 tabulates them to four decimals; the closed form is exact, so the
  // tolerance is the table's rounding, half a unit in the fourth decimal.
  const auto a = slender_body_interference(0.25);
  CHECK(a.wing_in_body == Approx(1.2065).margin(0.5e-4));
  CHECK(a.body_by_wing == Approx(0.3560).margin(0.5e-4));
  const auto b = slender_body_interference(0.5);
  CHECK(b.wing_in_body == Approx(1.4503).margin(0.5e-4));
  CHECK(b.body_by_wing == Approx(0.7997).margin(0.5e-4));
}

TEST_CASE("K_W(B) + K_B(W) = (1 + r/s)^2 and the factors tend to 1, 0 without a body and to 2, 2 for a vanishing panel (slender-body theory, NACA Report 1307)",
          "[aero_store][interference]") {
  for (double l : {0.05, 0.1, 0.3, 0.6, 0.8}) {
    const auto k = slender_body_interference(l);
    CHECK(k.wing_in_body + k.body_by_wing == Approx((1 + l) * (1 + l)).epsilon(1e-13));
    CHECK(k.wing_in_body >= 1.0);
    CHECK(k.body_by_wing >= 0.0);
  }
  const auto none = slender_body_interference(0.0);
  CHECK(none.wing_in_body == 1.0);
  CHECK(none.body_by_wing == 0.0);
  const auto tiny = slender_body_interference(1e-6);  // K_W(B) = 1 + O(λ)
  CHECK(tiny.wing_in_body == Approx(1.0).margin(1e-5));
  const auto big = slender_body_interference(0.999);  // both → 2 as λ → 1, error O(1 − λ)
  CHECK(big.wing_in_body == Approx(2.0).margin(5e-3));
  CHECK(big.body_by_wing == Approx(2.0).margin(5e-3));
  CHECK_THROWS_AS(slender_body_interference(1.0), storesep::invalid_input);
  CHECK_THROWS_AS(slender_body_interference(-0.1), storesep::invalid_input);
}

}  // namespace STORESEP_UNITY_ID
