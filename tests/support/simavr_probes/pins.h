#pragma once
// The IRQ of one port pin: raising it drives the pin from outside,
// subscribing to it sees the level the MCU outputs.
#include <stdexcept>
#include <string>

extern "C" {
#include <simavr/avr_ioport.h>
#include <simavr/sim_avr.h>
}

namespace simavr_probes {

// port 'A'..'L' (no 'I'), bit 0..7.
inline avr_irq_t* PinIrq(avr_t* avr, char port, int bit) {
  if (port < 'A' || port > 'L' || port == 'I' || bit < 0 || bit > 7) {
    throw std::invalid_argument(std::string("no such pin P") + port + std::to_string(bit));
  }
  avr_irq_t* irq = avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ(port), bit);
  if (irq == nullptr) throw std::invalid_argument(std::string("MCU has no port ") + port);
  return irq;
}

inline void DrivePin(avr_t* avr, char port, int bit, bool level) {
  avr_raise_irq(PinIrq(avr, port, bit), level ? 1 : 0);
}

}  // namespace simavr_probes
