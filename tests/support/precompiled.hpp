#pragma once
// The precompiled header of every test executable (tests/CMakeLists.txt): third-party and
// standard headers only, so that a test file still has to include what it uses from storesep.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>
