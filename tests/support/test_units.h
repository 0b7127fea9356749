#pragma once
// Numbers the tests write their values in (one definition: test files that
// share a unity translation unit cannot each define their own).
#include <numbers>

#include "cosim/cycles.h"

namespace cosim::test {

inline constexpr double kDeg = std::numbers::pi / 180.0;  // one degree [rad]

// The cycle at t_s on a 16 MHz Mega.
inline Cycles MegaCycleAt(double t_s) { return FromSeconds(t_s, kMegaCpuHz); }

}  // namespace cosim::test
