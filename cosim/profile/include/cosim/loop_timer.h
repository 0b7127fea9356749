#pragma once
// Period and jitter of the firmware's control loop, from a signal it already
// produces: the rising edges of an output pin (e.g. the sonar TRIG pulse it
// sends once per loop). The pin IRQ is raised during the instruction that
// writes the port, so each edge is stamped with that instruction's cycle.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cosim/avr.h"
#include "cosim/call_tracker.h"
#include "cosim/cycle_histogram.h"
#include "cosim/firmware_variables.h"

namespace cosim {

struct LoopTiming {
  // "entries into F", "changes of V", "TIMER3_COMPA (__vector_32)"; empty:
  // rising edges of the pin
  std::string source;
  char port = 'A';
  int bit = 0;
  bool found = true;                    // false: no loop; how_found says why
  std::string how_found;                // why this source was taken as the loop (empty: not told)
  std::vector<std::string> considered;  // the other periodic candidates, one line each
  std::uint64_t edges = 0;
  CycleStats period;                         // between successive rising edges
  std::uint64_t jitter_cycles = 0;           // max - min period
  std::optional<ExecutionTiming> execution;  // a function or ISR: entry -> return
};

class LoopTimer {
 public:
  // Not copyable: simavr keeps a pointer to this object.
  LoopTimer(const Avr& avr, char port, int bit);
  ~LoopTimer();
  LoopTimer(const LoopTimer&) = delete;
  LoopTimer& operator=(const LoopTimer&) = delete;

  // Forgets the periods so far (e.g. after start-up); the next edge starts anew.
  void Restart() noexcept;
  LoopTiming Summary() const;
  const CycleHistogram& periods() const noexcept { return periods_; }

 private:
  static void OnPin(avr_irq_t* irq, std::uint32_t value, void* param) noexcept;

  avr_t* avr_;
  avr_irq_t* irq_;
  char port_;
  int bit_;
  bool have_edge_ = false;
  Cycles last_edge_;
  std::uint64_t edges_ = 0;
  CycleHistogram periods_;
};

// The same from entries into a function (the PC at its first instruction,
// e.g. an ELF symbol's address), each stamped with the cycle that
// instruction began. simavr has no PC hook: a cycle timer re-armed for the
// next cycle looks at the PC after every instruction, which makes a run
// slower (and a sleeping CPU wake the host every cycle).
class FunctionEntryTimer {
 public:
  FunctionEntryTimer(const Avr& avr, std::uint32_t flash_byte_address, std::string name);
  ~FunctionEntryTimer();
  FunctionEntryTimer(const FunctionEntryTimer&) = delete;
  FunctionEntryTimer& operator=(const FunctionEntryTimer&) = delete;

  // After an MCU reset emptied simavr's cycle timers.
  void RearmAfterReset() noexcept;
  LoopTiming Summary() const;

 private:
  static avr_cycle_count_t AfterInstruction(avr_t* avr, avr_cycle_count_t when, void* param) noexcept;

  avr_t* avr_;
  std::uint32_t address_;
  std::string name_;
  Cycles boundary_;  // where the instruction just executed began
  bool have_entry_ = false;
  Cycles last_entry_;
  std::uint64_t entries_ = 0;
  CycleHistogram periods_;
};

// The same from changes of a firmware variable (e.g. a counter its control
// loop increments once per computation), stamped with the cycle the
// instruction that changed it began; looked at after every instruction, as
// above. Changes within 4 cycles per byte of the first are one update (a
// multi-byte store writes a byte per instruction).
class VariableChangeTimer {
 public:
  VariableChangeTimer(const Avr& avr, FirmwareVariable variable);
  ~VariableChangeTimer();
  VariableChangeTimer(const VariableChangeTimer&) = delete;
  VariableChangeTimer& operator=(const VariableChangeTimer&) = delete;

  void RearmAfterReset() noexcept;
  LoopTiming Summary() const;

 private:
  static avr_cycle_count_t AfterInstruction(avr_t* avr, avr_cycle_count_t when, void* param) noexcept;

  const Avr& avr_;
  FirmwareVariable variable_;
  std::uint64_t one_store_cycles_;  // 4 per byte: a multi-byte store is one STS per byte
  std::int64_t value_ = 0;
  Cycles boundary_;
  bool have_change_ = false;
  Cycles last_change_;
  std::uint64_t changes_ = 0;
  CycleHistogram periods_;
};

}  // namespace cosim
