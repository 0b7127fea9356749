#include "cosim/stimuli.h"

namespace cosim {

void Stimuli::Hold(double angle_rad, double theta_now_rad, Cycles now) {
  hand_.Hold(angle_rad, theta_now_rad, now);
  fall_.OnHold();
  around_.hand = {true, hand_.held_at_rad()};
}

void Stimuli::Release() {
  hand_.Release();
  fall_.OnRelease();
  around_.hand.holding = false;
}

void Stimuli::Disturb(const DisturbStep& step, Cycles now) {
  pushes_.Push(step, now);
  around_.disturbance = pushes_.Sum();
}

bool Stimuli::Update(Cycles now) {
  bool changed = false;
  if (pushes_.Expire(now)) {
    around_.disturbance = pushes_.Sum();
    changed = true;
  }
  if (hand_.holding() && hand_.Follow(now, hand_max_rate_rad_per_s_)) {
    around_.hand.target_rad = hand_.held_at_rad();
    changed = true;
  }
  return changed;
}

}  // namespace cosim
