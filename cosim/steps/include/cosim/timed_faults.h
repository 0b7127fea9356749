#pragma once
// When the faults of `fault` steps end: each lasts its duration (0: the rest
// of the run). What a fault does to the sensors and the supply is the
// firmware runner's; this keeps the clock of each, in the order they began.
#include <vector>

#include "cosim/cycles.h"
#include "cosim/scenario.h"

namespace cosim {

class TimedFaults {
 public:
  explicit TimedFaults(double f_cpu_hz) : f_cpu_hz_(f_cpu_hz) {}

  void Begin(const FaultStep& step, Cycles now);
  // The faults over by `now`, in the order they began (and forgets them).
  std::vector<FaultStep> Expire(Cycles now);
  // When the next fault ends (Cycles max if none will).
  Cycles next_end() const noexcept { return next_end_; }

 private:
  struct Acting {
    Cycles until;
    FaultStep step;
  };
  double f_cpu_hz_;
  std::vector<Acting> acting_;
  Cycles next_end_{~std::uint64_t{0}};
};

}  // namespace cosim
