#pragma once
// What `cosim run --profile` rides along with the engine: the ISR profiler,
// the encoder integrity check (the firmware's counter by ELF symbol against
// the edges the encoder part sends), the control loop and, with --vcd, one
// signal per interrupt vector the firmware handles.
//
// The control loop is --profile-loop's function (its period and execution
// time, from the call tracker) or variable (its changes); without one, it is
// found (loop_detection.h) among the timer ISRs' handler starts, the calls
// the call tracker saw outside ISRs, and, as a named fallback, the sonar
// TRIG pin's rising edges.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cosim/call_tracker.h"
#include "cosim/encoder_integrity.h"
#include "cosim/engine.h"
#include "cosim/firmware_variables.h"
#include "cosim/isr_profiler.h"
#include "cosim/isr_report.h"
#include "cosim/loop_detection.h"
#include "cosim/loop_timer.h"

namespace cosim::app {

class ProfileHook final : public EngineHook, private IsrObserver {
 public:
  // Throws std::invalid_argument (one line) when the firmware is not an ELF
  // or has no `loop_symbol` (empty: time the TRIG pin).
  ProfileHook(Engine& engine, const std::string& loop_symbol);
  ~ProfileHook() override;
  ProfileHook(const ProfileHook&) = delete;
  ProfileHook& operator=(const ProfileHook&) = delete;

  void OnAttach(Engine& engine) override;
  void OnYield(Engine& engine, Cycles now) override;
  void OnMcuReset(Engine& engine, Cycles now) override;
  void OnVcdOpen(Engine& engine, VcdWriter& vcd) override;
  void OnFinish(Engine& engine, RunResult& result) override;

  // Complete once the run has finished.
  const IsrReport& report() const noexcept { return report_; }
  bool has_encoder_counter() const noexcept { return counter_.has_value(); }

 private:
  static void OnEncoderPin(avr_irq_t* irq, std::uint32_t value, void* param) noexcept;
  void OnIsrEntered(const IsrEvent& e) noexcept override;
  void OnIsrReturned(const IsrEvent& e) noexcept override;
  int VcdId(int vector) const noexcept;
  LoopTiming DetectLoop() const;
  std::vector<LoopCandidate> IsrCandidates() const;

  Engine& engine_;
  IsrProfiler profiler_;
  LoopTimer trig_;
  std::optional<CallTracker> calls_;
  std::string loop_function_;  // --profile-loop's function as named
  struct HandlerStarts {
    bool seen = false;
    Cycles last;
    CycleHistogram periods;
  };
  std::array<HandlerStarts, 64> handler_starts_{};  // by vector
  std::optional<VariableChangeTimer> changes_;
  std::optional<FirmwareVariable> counter_;
  std::optional<EncoderIntegrity> integrity_;
  int counter_wrap_bits_ = 0;
  std::int64_t counter_at_reset_ = 0;
  std::int64_t last_count_ = 0;
  std::vector<avr_irq_t*> encoder_pins_;
  VcdWriter* vcd_ = nullptr;
  std::array<int, 64> vcd_ids_{};  // by vector; -1: no wire
  IsrReport report_;
};

}  // namespace cosim::app
