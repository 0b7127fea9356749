#pragma once
// Where the bridge's next pin edge will fall, from the last four: the edge
// before the latest plus the period measured on that same edge (e2 + (e2 -
// e0)). A PWM has two edges per period; only the one the duty moves can be
// wrong, and on a timer's hardware PWM the other is exact to the cycle.
// The engine ends a plan with the quantum the edge is expected in, so that
// the wake there finds it measured instead of cutting the plan after it.
#include <array>
#include <cstdint>
#include <optional>

#include "cosim/cycles.h"

namespace cosim {

class EdgePredictor {
 public:
  void Record(Cycles edge) noexcept {
    edges_[next_ % kKept] = edge;
    ++next_;
  }
  // None until four edges are known, or when the pattern would put the next
  // edge at or before the latest.
  std::optional<Cycles> Next() const noexcept {
    if (next_ < kKept) return std::nullopt;
    const Cycles latest = At(0);
    const Cycles same_phase = At(1);
    const Cycles period_start = At(3);
    const Cycles predicted = same_phase + (same_phase - period_start);
    if (!(predicted > latest)) return std::nullopt;
    return predicted;
  }

 private:
  static constexpr std::uint64_t kKept = 4;
  // The edge `back` places before the latest.
  Cycles At(std::uint64_t back) const noexcept { return edges_[(next_ - 1 - back) % kKept]; }

  std::array<Cycles, kKept> edges_{};
  std::uint64_t next_ = 0;
};

}  // namespace cosim
