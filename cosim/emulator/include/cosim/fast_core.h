#pragma once
// A faster execution core for the ATmega2560, run by simavr's own loop in
// place of its interpreter (avr_run_one; our patch 0050 makes the executor
// pluggable). Every flash word is decoded once (fast_core_decode.h) and then
// dispatched from the table; registers and SRAM above the I/O space are
// accessed directly, and everything else an instruction touches (the I/O
// space and SREG through data addresses, the stack pointer when something
// watches it, LPM, jumps outside the code, the interrupt return, sleep,
// the watchdog, SPM) goes through simavr's own code (avr_core_* of 0050),
// so peripherals, IRQs, cycle timers, interrupt entry and the memory
// refusals of 0044 are the interpreter's. Rare forms (invalid opcodes,
// BREAK) are executed by avr_run_one itself.
//
// Exact by contract: the same cycle, PC, SREG, registers, SRAM, I/O and
// EEPROM as the interpreter at every instruction boundary the rest of
// simavr can see. tests/emulator/fast_core_oracle_test.cpp proves it per
// opcode and per firmware.
//
// The decoded table is dropped after every SPM (flash may have changed),
// and when the core is installed. GDB's run calls avr_run_one directly, so
// a debugged MCU runs on the interpreter whatever is installed.
#include <memory>
#include <vector>

#include "cosim/execution_core.h"
#include "cosim/fast_core_decode.h"

extern "C" {
#include <simavr/sim_avr.h>
}

namespace cosim {

class FastCore {
 public:
  // Installs itself as avr->run_one. Throws std::invalid_argument for an MCU
  // it does not know (it needs the ATmega2560's 3-byte PC, EIND and RAMPZ).
  explicit FastCore(avr_t* avr);
  // Puts the interpreter back.
  ~FastCore();
  FastCore(const FastCore&) = delete;
  FastCore& operator=(const FastCore&) = delete;

  // Forgets every decoded instruction (flash was written from outside).
  void Invalidate() noexcept;
  // Forgets the instructions that read flash bytes [first, last]: those
  // words and the two before them (a 2-word instruction's second word, a
  // skip's look at the next instruction).
  void Invalidate(avr_flashaddr_t first, avr_flashaddr_t last) noexcept;

 private:
  static avr_flashaddr_t RunThunk(avr_t* avr) noexcept;
  avr_flashaddr_t Run() noexcept;

  // Entries past the flash for the furthest a straight run can go beyond it
  // (a skip over a 2-word instruction at the last word): they delegate.
  static constexpr std::size_t kGuardEntries = 4;

  avr_t* avr_;
  std::vector<fast_core::Decoded> decoded_;  // one per flash word, then the guard
};

}  // namespace cosim
