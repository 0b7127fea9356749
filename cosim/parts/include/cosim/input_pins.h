#pragma once
// The MCU pins that sensor outputs drive (encoder A/B, ECHO): one owner, so
// two parts can never drive the same pin, and one place that knows a pin's
// driven level. A pin IRQ raised from outside is, with our simavr patch
// 0004, a driven input: the pull-up and port writes no longer override it,
// and it survives an MCU reset.
#include <array>
#include <cstdint>

#include "cosim/avr.h"
#include "cosim/scenario.h"

namespace cosim {

// A pin taken over by InputPins::Claim.
struct DrivenPin {
  avr_irq_t* irq = nullptr;
  std::uint8_t port_index = 0;  // 'A'..'L' minus 'A'
  std::uint8_t mask = 0;
  bool valid() const noexcept { return irq != nullptr; }
};

class InputPins {
 public:
  explicit InputPins(const Avr& avr);
  InputPins(const InputPins&) = delete;
  InputPins& operator=(const InputPins&) = delete;

  // Attach phase: the pin is driven at `level` from now on. Throws
  // std::invalid_argument for a pin the MCU does not have or one claimed twice.
  DrivenPin Claim(const PinRef& pin, bool level);
  void Drive(const DrivenPin& pin, bool level) noexcept;
  bool level(const DrivenPin& pin) const noexcept { return (levels_[pin.port_index] & pin.mask) != 0; }

 private:
  const Avr& avr_;
  std::array<std::uint8_t, 12> claimed_{};
  std::array<std::uint8_t, 12> levels_{};
};

}  // namespace cosim
