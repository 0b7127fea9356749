#pragma once
// Conversions the engine's files share (engine*.cpp only).
#include <cmath>
#include <cstdint>
#include <numbers>

#include "cosim/math_constants.h"

namespace cosim::engine_units {

// The angle from upright in [-pi, pi): what a person calls the angle. The
// hanging pendulum (the plant's -pi) reads -180 from the first sample on.
inline double WrapAngle(double theta_rad) {
  double wrapped = std::remainder(theta_rad, 2.0 * std::numbers::pi);
  if (wrapped >= std::numbers::pi) wrapped -= 2.0 * std::numbers::pi;
  return wrapped;
}

// Nearest cycle of a plant time or a scenario duration.
inline std::uint64_t SecondsToCycles(double seconds, std::uint32_t f_cpu_hz) {
  return std::uint64_t(std::llround(seconds * double(f_cpu_hz)));
}

}  // namespace cosim::engine_units
