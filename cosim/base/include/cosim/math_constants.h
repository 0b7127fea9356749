#pragma once
// Constants the loaders, verdicts, metrics and the engine share (one
// definition each: files built in one unity translation unit cannot repeat them).
#include <limits>
#include <numbers>

namespace cosim {

// A window with no end, a bound not given, a time that never came.
inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;
inline constexpr double kDegToRad = std::numbers::pi / 180.0;

}  // namespace cosim
