#pragma once
// Numbers the tests write their values in (one definition: test files that
// share a unity translation unit cannot each define their own).
#include <numbers>

#include "cosim/cycles.h"

namespace cosim::test {

inline constexpr double kDeg = std::numbers::pi / 180.0;  // one degree [rad]
inline constexpr double kCpuHz = kMegaCpuHz;              // the Mega's clock, for seconds <-> cycles

}  // namespace cosim::test
