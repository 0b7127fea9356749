#pragma once
// When the firmware last did something that can be seen from outside the
// CPU: an interrupt handler entered or left, a write of the program's that
// changes an output pin (PORTx/PINx changing the level of a pin whose DDR bit
// is set, or DDRx changing a direction), a byte sent by any UART. Kept by
// notify hooks on simavr's IRQs, so it costs nothing per instruction, and the
// hooks only read: watching never changes a run. A timer's PWM or toggle
// waveform does not count (the timer runs on in a dead CPU), nor does anything
// that comes from outside (a serial byte in, an encoder edge): it proves
// nothing about the firmware.
#include <cstdint>
#include <vector>

#include "cosim/cycles.h"

extern "C" {
#include <simavr/sim_avr.h>
#include <simavr/sim_irq.h>
}

namespace cosim {

class ActivityWatch {
 public:
  explicit ActivityWatch(avr_t* avr);
  ~ActivityWatch();
  ActivityWatch(const ActivityWatch&) = delete;
  ActivityWatch& operator=(const ActivityWatch&) = delete;

  // The cycle of the last activity (0 before any).
  Cycles last() const noexcept { return Cycles{last_}; }
  // The first cycle of the outermost interrupt handler now running (valid
  // while avr->interrupts.running_ptr > 0).
  Cycles outermost_isr_entry() const noexcept { return Cycles{isr_entry_}; }
  // After an MCU reset: the program starts over, as if active at `now`.
  void Restart(Cycles now) noexcept;

 private:
  struct Hook {
    ActivityWatch* watch;
    avr_irq_t* irq;
    avr_irq_notify_t notify;
    avr_io_addr_t ddr;  // ports: the DDR register's data address
  };
  static void OnInterrupt(avr_irq_t* irq, std::uint32_t value, void* hook) noexcept;
  static void OnPortWrite(avr_irq_t* irq, std::uint32_t value, void* hook) noexcept;
  static void OnDirectionWrite(avr_irq_t* irq, std::uint32_t value, void* hook) noexcept;
  static void OnUartByte(avr_irq_t* irq, std::uint32_t value, void* hook) noexcept;
  void Add(avr_irq_t* irq, avr_irq_notify_t notify, avr_io_addr_t ddr);

  avr_t* avr_;
  std::vector<Hook> hooks_;  // reserved up front: simavr keeps pointers to them
  std::uint64_t last_ = 0;
  std::uint64_t isr_entry_ = 0;
  std::uint8_t depth_ = 0;  // interrupt nesting seen at the last entry or RETI
};

}  // namespace cosim
