#pragma once
// Numbers the tests write their values in (one definition: test files that
// share a unity translation unit cannot each define their own).
#include <numbers>

namespace cosim::test {

inline constexpr double kDeg = std::numbers::pi / 180.0;  // one degree [rad]

}  // namespace cosim::test
