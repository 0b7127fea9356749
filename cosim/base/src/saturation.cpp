#include "cosim/saturation.h"

#include <algorithm>

namespace cosim {

double Overlap(const SaturationSpan& span, double from_s, double to_s) noexcept {
  return std::max(0.0, std::min(span.to_s, to_s) - std::max(span.from_s, from_s));
}

std::optional<SaturationSpan> SaturationTracker::Feed(double from_s, double to_s, int direction) noexcept {
  // Contiguous up to rounding: the pieces' times are sums of plan starts and offsets.
  constexpr double kJoin_s = 1e-9;
  if (direction != 0 && direction == direction_ && from_s <= to_s_ + kJoin_s) {
    to_s_ = to_s;
    return std::nullopt;
  }
  std::optional<SaturationSpan> ended = Close();
  if (direction != 0) {
    direction_ = direction;
    from_s_ = from_s;
    to_s_ = to_s;
  }
  return ended;
}

std::optional<SaturationSpan> SaturationTracker::Close() noexcept {
  if (direction_ == 0) return std::nullopt;
  direction_ = 0;
  if (to_s_ - from_s_ < min_span_s_) return std::nullopt;
  return SaturationSpan{from_s_, to_s_};
}

}  // namespace cosim
