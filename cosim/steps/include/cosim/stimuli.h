#pragma once
// What the hold, release and disturb steps do to the plant, the same in both
// runners: the hand (it takes the pendulum where it is and follows the angle
// asked for at its rate), the pushes (summed while they overlap) and the fall
// watch, which a hold takes out of the running and a release restarts. The
// runner gives surroundings() to its plant after each step here and each
// Update that returns true, and shows the fall watch each angle it records.
#include "cosim/cycles.h"
#include "cosim/disturbances.h"
#include "cosim/fall_watch.h"
#include "cosim/hand.h"
#include "cosim/scenario.h"
#include "plant/disturbance.h"

namespace cosim {

class Stimuli {
 public:
  Stimuli(double f_cpu_hz, double fall_angle_rad, double hand_max_rate_rad_per_s)
      : hand_(f_cpu_hz), pushes_(f_cpu_hz), fall_(fall_angle_rad), hand_max_rate_rad_per_s_(hand_max_rate_rad_per_s) {}

  // theta_now_rad: the pendulum's angle at `now`, where the hand takes it.
  void Hold(double angle_rad, double theta_now_rad, Cycles now);
  void Release();
  void Disturb(const DisturbStep& step, Cycles now);
  // Pushes over by `now` end, the hand moves on towards its angle; true if
  // the surroundings changed.
  bool Update(Cycles now);
  // The hand's rate from now on (a `set` of sensors.hand.max_rate).
  void SetHandRate(double max_rate_rad_per_s) noexcept { hand_max_rate_rad_per_s_ = max_rate_rad_per_s; }

  const plant::Surroundings& surroundings() const noexcept { return around_; }
  bool holding() const noexcept { return hand_.holding(); }
  // When the next push ends (Cycles max if none will).
  Cycles next_push_end() const noexcept { return pushes_.next_end(); }
  // One recorded look at the pendulum; true the first time it falls.
  bool Observe(double t_s, double theta_rad) noexcept { return fall_.Observe(t_s, theta_rad, hand_.holding()); }
  const FallWatch& fall() const noexcept { return fall_; }

 private:
  Hand hand_;
  Disturbances pushes_;
  FallWatch fall_;
  double hand_max_rate_rad_per_s_;
  plant::Surroundings around_;
};

}  // namespace cosim
