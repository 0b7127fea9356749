#pragma once
// The actuator flat out, as spans of time: the bridge driving one way without
// a gap (firmware runs) or the ideal actuator at its force limit (model runs).
// Taken from the drive itself, not from samples, so neither the sample period
// nor its phase against a PWM moves it. A firmware span counts once it lasts
// kMinBridgeSpan_s, longer than any motor PWM's period: a 490 Hz PWM at
// 200/255 is on for 1.6 ms at a time, and that is not flat out.
#include <optional>

namespace cosim {

inline constexpr double kMinBridgeSpan_s = 5e-3;

struct SaturationSpan {
  double from_s = 0.0;
  double to_s = 0.0;
};

// The length of `span` inside [from_s, to_s].
double Overlap(const SaturationSpan& span, double from_s, double to_s) noexcept;

class SaturationTracker {
 public:
  explicit SaturationTracker(double min_span_s) noexcept : min_span_s_(min_span_s) {}
  // The actuator over [from_s, to_s), in time order: flat out one way (+1,
  // -1) or not (0). Returns the span this ends, if it lasted min_span_s.
  std::optional<SaturationSpan> Feed(double from_s, double to_s, int direction) noexcept;
  // The end of the run: the open span, if it lasted min_span_s.
  std::optional<SaturationSpan> Close() noexcept;

 private:
  double min_span_s_;
  int direction_ = 0;
  double from_s_ = 0.0, to_s_ = 0.0;
};

}  // namespace cosim
