// The CG position of mass_properties must be finite (issue 8 item 9): a NaN or infinite CG
// would place ejector feet and fins nowhere and turn every moment into NaN.
#include <limits>

#include "support/helpers.hpp"
#include "storesep/dynamics/mass_properties.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;

TEST_CASE("A non-finite CG position is invalid_input naming the field", "[dynamics][mass_properties][invalid_input]") {
  const mat3<double> I = Eigen::Vector3d(10, 100, 100).asDiagonal();
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    CHECK(test::field_of_error([&] { mass_properties<double>(50, I, Eigen::Vector3d(-1.0, bad, 0.0)); }) ==
          "store.cg_from_reference_B");
    CHECK(test::field_of_error([&] { mass_properties<double>(50, I, Eigen::Vector3d(bad, 0, 0), "pod"); }) ==
          "pod.cg_from_reference_B");
  }
  CHECK(test::field_of_error([&] { mass_properties<double>(50, I, Eigen::Vector3d(-1.2, 0, 0)); }).empty());
}

}  // namespace STORESEP_UNITY_ID
