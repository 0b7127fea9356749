#pragma once
// Collects the bytes one UART of the MCU transmits, each stamped with the
// cycle at which simavr emitted it.
#include <cstdint>
#include <string>
#include <vector>

#include "cosim/avr.h"
#include "cosim/serial_bytes.h"

namespace cosim {

class UartCapture {
 public:
  // uart: '0'..'3'. Not copyable: simavr keeps a pointer to this object.
  UartCapture(const Avr& avr, char uart = '0');
  ~UartCapture();
  UartCapture(const UartCapture&) = delete;
  UartCapture& operator=(const UartCapture&) = delete;

  const std::vector<SerialByte>& bytes() const noexcept { return bytes_; }
  std::string text() const;

 private:
  static void OnByte(avr_irq_t* irq, std::uint32_t value, void* self) noexcept;

  avr_t* avr_;
  avr_irq_t* irq_;
  std::vector<SerialByte> bytes_;
};

}  // namespace cosim
