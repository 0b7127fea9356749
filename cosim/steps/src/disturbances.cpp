#include "cosim/disturbances.h"

#include <algorithm>
#include <cstdint>

namespace cosim {

void Disturbances::Push(const DisturbStep& step, Cycles now) {
  const Cycles until =
      step.duration_s > 0.0 ? now + FromSeconds(step.duration_s, f_cpu_hz_) : Cycles{~std::uint64_t{0}};
  acting_.push_back({until, step.point, step.force_n});
  next_end_ = std::min(next_end_, until);
}

bool Disturbances::Expire(Cycles now) {
  if (now < next_end_) return false;
  std::erase_if(acting_, [now](const Acting& a) { return a.until <= now; });
  next_end_ = Cycles{~std::uint64_t{0}};
  for (const Acting& a : acting_) next_end_ = std::min(next_end_, a.until);
  return true;
}

plant::Disturbance Disturbances::Sum() const noexcept {
  plant::Disturbance d;
  for (const Acting& a : acting_) {
    if (a.point == ForcePoint::kCart) {
      d.cart_force_n += a.force_n;
    } else {
      d.pendulum_force_n += a.force_n;
      d.pendulum_point =
          a.point == ForcePoint::kPendulumTip ? plant::PendulumForcePoint::kTip : plant::PendulumForcePoint::kCom;
    }
  }
  return d;
}

}  // namespace cosim
