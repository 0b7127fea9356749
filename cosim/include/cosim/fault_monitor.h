#pragma once
// Watches the CPU for the ways a firmware dies without simavr stopping: the
// PC leaving the code, the stack pointer leaving SRAM or running into the
// static data, and a hang (the main program's PC stuck in a small loop for a
// configured time). PC and SP are sampled at the engine's wakes (a few
// compares each); a stack that runs down past the static data is also
// caught at the push or call that does it, by the patched simavr's stack
// floor (patch 0043), since a runaway recursion gets through .bss and the
// I/O space between two samples.
#include <cstdint>
#include <optional>

#include "cosim/cycles.h"
#include "cosim/run_result.h"

extern "C" {
#include <simavr/sim_avr.h>
}

namespace cosim {

struct FaultMonitorConfig {
  std::uint64_t hang_timeout_cycles = 8'000'000;  // 0.5 s at 16 MHz
  std::uint32_t loop_window_bytes = 64;           // a "small loop": every PC within this span
  std::uint32_t code_end_byte = 0;                // first flash byte past the code
  std::uint16_t sram_start = 0x200;               // ATmega2560: internal SRAM 0x200..RAMEND
  std::uint16_t static_data_end = 0;              // first SRAM byte past .data/.bss (0: unknown)
};

struct DetectedFault {
  Outcome outcome;
  const char* what;  // static text
  std::uint32_t pc_byte_address;
  Cycles cycle;
};

class FaultMonitor {
 public:
  // Called from inside simavr, once, when the stack floor is crossed.
  using StackAlarm = void (*)(void* context, const DetectedFault& fault) noexcept;

  FaultMonitor(avr_t* avr, const FaultMonitorConfig& config);
  ~FaultMonitor();
  FaultMonitor(const FaultMonitor&) = delete;
  FaultMonitor& operator=(const FaultMonitor&) = delete;

  // Sets simavr's stack floor at the static data's end (or SRAM's start).
  void ArmStackFloor(StackAlarm alarm, void* context) noexcept;
  std::optional<DetectedFault> Check(Cycles now) noexcept;
  // After an MCU reset: the program restarts, the hang window with it.
  void Restart(Cycles now) noexcept;

 private:
  static void OnStackFloor(avr_irq_t* irq, std::uint32_t sp, void* self) noexcept;

  avr_t* avr_;
  FaultMonitorConfig config_;
  StackAlarm alarm_ = nullptr;
  void* alarm_context_ = nullptr;
  std::uint32_t low_pc_ = 0, high_pc_ = 0;
  Cycles window_start_{0};
  bool window_open_ = false;
  Cycles isr_since_{0};
  bool in_isr_ = false;
};

}  // namespace cosim
