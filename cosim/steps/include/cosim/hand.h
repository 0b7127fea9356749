#pragma once
// The hand of `hold` steps: it takes the pendulum where it is and moves it to
// the angle asked for at most at the hand's rate (a person's wrist does not
// teleport), by the shorter way round; `release` lets go. Where the hand
// holds is for the runner to give its plant (the spring of plant/disturbance.h).
#include "cosim/cycles.h"

namespace cosim {

class Hand {
 public:
  explicit Hand(double f_cpu_hz) : f_cpu_hz_(f_cpu_hz) {}

  // Holds (or, already holding, goes on to) angle_rad, or the same angle a
  // whole turn nearer theta_now_rad: the run's angle is never wrapped. From
  // exactly half a turn away std::round's tie (away from zero) decides:
  // hanging at -pi, as a run starts, hold 0 goes to -2 pi.
  void Hold(double angle_rad, double theta_now_rad, Cycles now) noexcept;
  void Release() noexcept { holding_ = false; }
  // Moves the hold angle towards the goal for the time since the last move;
  // true if it moved.
  bool Follow(Cycles now, double max_rate_rad_per_s) noexcept;

  bool holding() const noexcept { return holding_; }
  double held_at_rad() const noexcept { return held_at_rad_; }

 private:
  double f_cpu_hz_;
  bool holding_ = false;
  double goal_rad_ = 0.0;     // where the hand is going
  double held_at_rad_ = 0.0;  // where it holds now
  Cycles moved_{0};           // when held_at_rad_ was last moved
};

}  // namespace cosim
