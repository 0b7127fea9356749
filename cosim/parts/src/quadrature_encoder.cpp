#include "cosim/quadrature_encoder.h"

extern "C" {
#include <simavr/sim_cycle_timers.h>
}

namespace cosim {

QuadratureEncoder::QuadratureEncoder(Avr& avr, InputPins& pins, const QuadratureEncoderConfig& config)
    : avr_(avr.raw()), pins_(pins), config_(config), count_(config.initial_count) {}

QuadratureEncoder::~QuadratureEncoder() { avr_cycle_timer_cancel(avr_, &QuadratureEncoder::OnTimer, this); }

void QuadratureEncoder::Attach() {
  const std::uint8_t phase = QuadraturePhase(count_);
  a_ = pins_.Claim(config_.pin_a, phase & 1u);
  b_ = pins_.Claim(config_.pin_b, phase & 2u);
}

bool QuadratureEncoder::QueueCount(Cycles when, std::int64_t count) noexcept {
  if (!queue_.empty() && when < queue_.back().when) when = queue_.back().when;
  if (!queue_.push({when, count})) {
    ++dropped_;
    return false;
  }
  if (!armed_) Arm(when);
  return true;
}

void QuadratureEncoder::DropAfter(Cycles when) noexcept {
  while (!queue_.empty() && queue_.back().when > when) queue_.pop_back();
  if (queue_.empty() && armed_) {
    avr_cycle_timer_cancel(avr_, &QuadratureEncoder::OnTimer, this);
    armed_ = false;
  }
}

void QuadratureEncoder::Arm(Cycles when) noexcept {
  const avr_cycle_count_t now = avr_->cycle;
  avr_cycle_timer_register(avr_, when.count > now ? when.count - now : 0, &QuadratureEncoder::OnTimer, this);
  armed_ = true;
}

avr_cycle_count_t QuadratureEncoder::OnTimer(avr_t*, avr_cycle_count_t when, void* self) noexcept {
  auto* encoder = static_cast<QuadratureEncoder*>(self);
  auto& queue = encoder->queue_;
  while (!queue.empty() && queue.front().when.count <= when) {
    encoder->StepTo(queue.front().count, queue.front().when);
    queue.pop();
  }
  if (queue.empty()) {
    encoder->armed_ = false;
    return 0;
  }
  return queue.front().when.count;
}

void QuadratureEncoder::StepTo(std::int64_t count, Cycles when) noexcept {
  // One count per edge: a jump of several counts is several edges in a row,
  // which a decoder sees as simultaneous (and may count as an error).
  while (count_ != count) {
    const int direction = count > count_ ? 1 : -1;
    // A turn between two looks of a check is bounded by the edges sent in
    // that time; past a million unread turns nobody is looking.
    if (record_turns_ && direction != direction_ && direction_ != 0 && turns_.size() < (1u << 20)) {
      turns_.push_back(count_);
    }
    direction_ = direction;
    count_ += direction;
    ++edges_sent_;
    DrivePins();
  }
  last_edge_ = when;
}

void QuadratureEncoder::DrivePins() noexcept {
  if (!a_.valid()) return;  // not attached (`wiring: none`): no pins to drive
  const std::uint8_t phase = QuadraturePhase(count_);
  const bool a = a_stuck_ ? a_stuck_level_ : (phase & 1u) != 0;
  const bool b = b_stuck_ ? b_stuck_level_ : (phase & 2u) != 0;
  if (pins_.level(a_) != a) pins_.Drive(a_, a);
  if (pins_.level(b_) != b) pins_.Drive(b_, b);
}

void QuadratureEncoder::Stick(char channel, bool level) noexcept {
  if (channel == 'A') {
    a_stuck_ = true;
    a_stuck_level_ = level;
  } else {
    b_stuck_ = true;
    b_stuck_level_ = level;
  }
  DrivePins();
}

void QuadratureEncoder::Unstick(char channel) noexcept {
  (channel == 'A' ? a_stuck_ : b_stuck_) = false;
  DrivePins();
}

void QuadratureEncoder::RearmAfterReset() noexcept {
  armed_ = false;
  if (!queue_.empty()) Arm(queue_.front().when);
}

}  // namespace cosim
