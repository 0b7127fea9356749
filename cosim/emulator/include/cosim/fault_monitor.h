#pragma once
// Watches the CPU for the ways a firmware dies without simavr stopping: the
// PC leaving the code, the stack pointer leaving SRAM or running into the
// static data, and a hang. PC and SP are sampled at the engine's wakes (a few
// compares each); a stack that runs down past the static data is also
// caught at the push or call that does it, by the patched simavr's stack
// floor (patch 0043), since a runaway recursion gets through .bss and the
// I/O space between two samples.
//
// The hang rule (README "When a run is hung"), checked at each wake T:
//   1. an interrupt handler has run since it was entered from the main
//      program, for hang_timeout or longer: "stuck inside an interrupt handler";
//   2. the CPU sleeps with the I bit set and no interrupt source enabled, nor
//      the watchdog's reset: nothing can wake it (at once);
//   3. nothing observable (ActivityWatch: an interrupt entered or left, an
//      output pin changed by the program, a UART byte sent) in the last
//      hang_timeout; the detail says whether interrupts were off, no source
//      was enabled, or neither.
// Asleep with the I bit clear simavr stops the CPU itself (the engine's hung).
// A small PC loop while interrupts are serviced is alive.
#include <cstdint>
#include <optional>

#include "cosim/activity_watch.h"
#include "cosim/cycles.h"
#include "cosim/run_result.h"

extern "C" {
#include <simavr/sim_avr.h>
}

struct avr_watchdog_t;

namespace cosim {

struct FaultMonitorConfig {
  std::uint64_t hang_timeout_cycles = 8'000'000;  // 0.5 s at 16 MHz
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
  std::optional<DetectedFault> CheckHang(Cycles now) const noexcept;
  bool AnySourceEnabled() const noexcept;

  avr_t* avr_;
  FaultMonitorConfig config_;
  StackAlarm alarm_ = nullptr;
  void* alarm_context_ = nullptr;
  const avr_watchdog_t* watchdog_ = nullptr;  // its reset also wakes a sleeping CPU
  ActivityWatch activity_;
};

}  // namespace cosim
