#include "cosim/hand.h"

#include <cmath>
#include <numbers>

namespace cosim {

void Hand::Hold(double angle_rad, double theta_now_rad, Cycles now) noexcept {
  constexpr double kTurn = 2.0 * std::numbers::pi;
  goal_rad_ = angle_rad + kTurn * std::round((theta_now_rad - angle_rad) / kTurn);
  if (!holding_) {
    held_at_rad_ = theta_now_rad;
    moved_ = now;
  }
  holding_ = true;
}

bool Hand::Follow(Cycles now, double max_rate_rad_per_s) noexcept {
  const double elapsed_s = ToSeconds(now - moved_, f_cpu_hz_);
  moved_ = now;
  if (held_at_rad_ == goal_rad_) return false;
  const double step = max_rate_rad_per_s * elapsed_s;
  const double gap = goal_rad_ - held_at_rad_;
  held_at_rad_ = std::fabs(gap) <= step ? goal_rad_ : held_at_rad_ + std::copysign(step, gap);
  return true;
}

}  // namespace cosim
