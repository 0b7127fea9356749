#include "cosim/timed_faults.h"

#include <algorithm>
#include <cstdint>

namespace cosim {

void TimedFaults::Begin(const FaultStep& step, Cycles now) {
  const Cycles until =
      step.duration_s > 0.0 ? now + FromSeconds(step.duration_s, f_cpu_hz_) : Cycles{~std::uint64_t{0}};
  acting_.push_back({until, step});
  next_end_ = std::min(next_end_, until);
}

std::vector<FaultStep> TimedFaults::Expire(Cycles now) {
  std::vector<FaultStep> ended;
  if (now < next_end_) return ended;
  std::vector<Acting> still;
  next_end_ = Cycles{~std::uint64_t{0}};
  for (const Acting& a : acting_) {
    if (a.until <= now) {
      ended.push_back(a.step);
    } else {
      still.push_back(a);
      next_end_ = std::min(next_end_, a.until);
    }
  }
  acting_ = std::move(still);
  return ended;
}

const FaultStep* TimedFaults::Latest(FaultKind kind, char channel) const noexcept {
  for (auto a = acting_.rbegin(); a != acting_.rend(); ++a) {
    if (a->step.kind != kind) continue;
    if (kind == FaultKind::kEncoderChannelStuck && a->step.channel != channel) continue;
    return &a->step;
  }
  return nullptr;
}

}  // namespace cosim
