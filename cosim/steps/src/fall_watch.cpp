#include "cosim/fall_watch.h"
#include "cosim/math_constants.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cosim {

bool FallWatch::Observe(double t_s, double theta_rad, bool held) noexcept {
  if (held) return false;
  // The angle from upright in [-pi, pi): a pendulum that went over the top
  // and came round again is up again, not at 360 deg.
  double wrapped = std::remainder(theta_rad, 2.0 * std::numbers::pi);
  if (wrapped >= std::numbers::pi) wrapped -= 2.0 * std::numbers::pi;
  const double abs_theta = std::fabs(wrapped);
  if (abs_theta < fall_angle_rad_) was_up_ = true;
  if (!was_up_) return false;
  peak_deg_ = std::max(peak_deg_, abs_theta * kRadToDeg);
  if (abs_theta < fall_angle_rad_ || fell_at_s_) return false;
  fell_at_s_ = t_s;
  return true;
}

}  // namespace cosim
