#include "cosim/input_pins.h"

#include <stdexcept>
#include <string>

namespace cosim {

InputPins::InputPins(const Avr& avr) : avr_(avr) {}

DrivenPin InputPins::Claim(const PinRef& pin, bool level) {
  const std::string label =
      std::string("pin P") + pin.port + std::to_string(pin.bit) + " (Arduino " + std::to_string(pin.arduino_pin) + ")";
  if (pin.port < 'A' || pin.port > 'L' || pin.bit < 0 || pin.bit > 7) throw std::invalid_argument("no such " + label);
  const auto index = std::uint8_t(pin.port - 'A');
  const auto mask = std::uint8_t(1u << pin.bit);
  if (claimed_[index] & mask) throw std::invalid_argument(label + " is wired to two sensor outputs");
  DrivenPin driven{avr_.PinIrq(pin.port, pin.bit), index, mask};
  claimed_[index] |= mask;
  Drive(driven, level);
  return driven;
}

void InputPins::Drive(const DrivenPin& pin, bool level) noexcept {
  if (level) {
    levels_[pin.port_index] |= pin.mask;
  } else {
    levels_[pin.port_index] &= std::uint8_t(~pin.mask);
  }
  avr_raise_irq(pin.irq, level ? 1 : 0);
}

}  // namespace cosim
