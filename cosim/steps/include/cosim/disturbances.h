#pragma once
// The pushes of `disturb` steps: each acts from its step for its duration, and
// pushes that overlap add up (forces superpose). The plant takes their sum.
#include <vector>

#include "cosim/cycles.h"
#include "cosim/scenario.h"
#include "plant/disturbance.h"

namespace cosim {

class Disturbances {
 public:
  explicit Disturbances(double f_cpu_hz) : f_cpu_hz_(f_cpu_hz) {}

  // A push from `now`: for step.duration_s, or for the rest of the run if 0.
  void Push(const DisturbStep& step, Cycles now);
  // Forgets the pushes over by `now`; true if one was (the sum changed).
  bool Expire(Cycles now);
  // The sum of the pushes acting now. The plant takes one point of action on
  // the pendulum: with tip and COM pushes at once, the latest push's point.
  plant::Disturbance Sum() const noexcept;
  // When the next push ends (Cycles max if none will).
  Cycles next_end() const noexcept { return next_end_; }

 private:
  struct Acting {
    Cycles until;
    ForcePoint point;
    double force_n;
  };
  double f_cpu_hz_;
  std::vector<Acting> acting_;
  Cycles next_end_{~std::uint64_t{0}};
};

}  // namespace cosim
