#include "cosim/uart_capture.h"

#include <stdexcept>

extern "C" {
#include <simavr/avr_uart.h>
}

namespace cosim {

UartCapture::UartCapture(const Avr& avr, char uart)
    : avr_(avr.raw()), irq_(avr_io_getirq(avr.raw(), AVR_IOCTL_UART_GETIRQ(uart), UART_IRQ_OUTPUT)) {
  if (irq_ == nullptr) throw std::invalid_argument(std::string("MCU has no UART") + uart);
  bytes_.reserve(4096);
  avr_irq_register_notify(irq_, &UartCapture::OnByte, this);
}

UartCapture::~UartCapture() { avr_irq_unregister_notify(irq_, &UartCapture::OnByte, this); }

void UartCapture::OnByte(avr_irq_t*, std::uint32_t value, void* self) noexcept {
  auto* capture = static_cast<UartCapture*>(self);
  try {
    capture->bytes_.push_back({Cycles{capture->avr_->cycle}, std::uint8_t(value)});
  } catch (...) {
    // Only allocation can fail here; a lost byte beats unwinding through C.
  }
}

std::string UartCapture::text() const {
  std::string s;
  s.reserve(bytes_.size());
  for (const auto& b : bytes_) s.push_back(char(b.value));
  return s;
}

}  // namespace cosim
