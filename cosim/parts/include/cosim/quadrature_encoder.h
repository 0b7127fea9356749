#pragma once
// The incremental encoder's two open-collector outputs (Omron E6B2-CWZ6C):
// turns count changes at exact cycles into A/B edges on the wired pins.
//
// Phase convention: counting up (anticlockwise, the paper's positive
// direction) B leads A, so the A/B states run 00 -> B -> AB -> A -> 00
// (bit0 = A, bit1 = B: 0, 2, 3, 1). The datasheet: A leads B clockwise.
#include <cstdint>
#include <vector>

#include "cosim/avr.h"
#include "cosim/input_pins.h"
#include "cosim/ring_queue.h"
#include "cosim/scenario.h"

namespace cosim {

struct QuadratureEncoderConfig {
  PinRef pin_a;  // the MCU pin wired to channel A
  PinRef pin_b;
  std::int64_t initial_count = 0;  // the count whose phase is on the pins at power-on
};

// A/B levels for a count: bit0 = A, bit1 = B.
constexpr std::uint8_t QuadraturePhase(std::int64_t count) {
  constexpr std::uint8_t kPhase[4] = {0, 2, 3, 1};
  return kPhase[((count % 4) + 4) % 4];
}

class QuadratureEncoder {
 public:
  QuadratureEncoder(Avr& avr, InputPins& pins, const QuadratureEncoderConfig& config);
  ~QuadratureEncoder();
  QuadratureEncoder(const QuadratureEncoder&) = delete;
  QuadratureEncoder& operator=(const QuadratureEncoder&) = delete;

  // Drives both pins to the initial count's phase.
  void Attach();

  // The count becomes `count` at cycle `when` (not before any queued change;
  // a change of more than one count is sent as that many edges at once).
  // Returns false if the queue is full (the change is lost and counted).
  bool QueueCount(Cycles when, std::int64_t count) noexcept;

  // Forgets the queued changes after `when` (they came from a plan that
  // turned out wrong); those at or before it still go out.
  void DropAfter(Cycles when) noexcept;

  // Fault: the channel's output sticks at `level` (it still counts what it
  // would have sent); Unstick() returns it to the current phase.
  void Stick(char channel, bool level) noexcept;
  void Unstick(char channel) noexcept;

  // After an MCU reset wiped the cycle timers: re-arms for the queued edges.
  void RearmAfterReset() noexcept;

  std::int64_t count_sent() const noexcept { return count_; }
  std::int64_t queued_count() const noexcept { return queue_.empty() ? count_ : queue_.back().count; }
  std::uint64_t edges_sent() const noexcept { return edges_sent_; }
  Cycles last_edge() const noexcept { return last_edge_; }
  std::uint64_t dropped_changes() const noexcept { return dropped_; }

  // The counts at which the count sent turned back, since the last call
  // (recorded once asked for): with count_sent(), the whole path of the
  // count between two looks, for a check that follows it edge-exactly.
  void RecordTurns() noexcept { record_turns_ = true; }
  const std::vector<std::int64_t>& turns() const noexcept { return turns_; }
  void ClearTurns() noexcept { turns_.clear(); }

 private:
  struct Change {
    Cycles when;
    std::int64_t count;
  };
  static avr_cycle_count_t OnTimer(avr_t* avr, avr_cycle_count_t when, void* self) noexcept;
  void StepTo(std::int64_t count, Cycles when) noexcept;
  void DrivePins() noexcept;
  void Arm(Cycles when) noexcept;

  avr_t* avr_;
  InputPins& pins_;
  QuadratureEncoderConfig config_;
  DrivenPin a_;
  DrivenPin b_;
  RingQueue<Change, 256> queue_;
  std::int64_t count_;
  std::uint64_t edges_sent_ = 0;
  std::uint64_t dropped_ = 0;
  Cycles last_edge_{0};
  bool armed_ = false;
  bool a_stuck_ = false, a_stuck_level_ = false;
  bool b_stuck_ = false, b_stuck_level_ = false;
  bool record_turns_ = false;
  int direction_ = 0;  // of the last edge
  std::vector<std::int64_t> turns_;
};

}  // namespace cosim
