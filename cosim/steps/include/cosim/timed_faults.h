#pragma once
// When the faults of `fault` steps end: each lasts its duration (0: the rest
// of the run). What a fault does to the sensors and the supply is the
// firmware runner's; this keeps the clock of each, in the order they began,
// and says which of a kind is in force: the latest begun that still acts
// (one that ends gives way to the one it interrupted).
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
  // The latest begun fault of `kind` acting now (for an encoder channel
  // fault, on `channel`); null if none.
  const FaultStep* Latest(FaultKind kind, char channel = 0) const noexcept;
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
