#include "cosim/serial_port.h"

#include <algorithm>
#include <stdexcept>

#include "cosim/uart_line.h"

extern "C" {
#include <simavr/avr_uart.h>
#include <simavr/sim_cycle_timers.h>
}

namespace cosim {

SerialPort::SerialPort(Avr& avr, char uart) : avr_(avr.raw()), uart_(uart), io_(FindUart(avr_, uart)) {}

SerialPort::~SerialPort() {
  avr_cycle_timer_cancel(avr_, &SerialPort::OnFeed, this);
  if (output_irq_ != nullptr) avr_irq_unregister_notify(output_irq_, &SerialPort::OnOutput, this);
}

void SerialPort::Attach() {
  tx_.reserve(1 << 16);
  output_irq_ = avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ(uart_), UART_IRQ_OUTPUT);
  input_irq_ = avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ(uart_), UART_IRQ_INPUT);
  avr_irq_register_notify(output_irq_, &SerialPort::OnOutput, this);
}

void SerialPort::OnOutput(avr_irq_t*, std::uint32_t value, void* self) noexcept {
  auto* port = static_cast<SerialPort*>(self);
  try {
    port->tx_.push_back({Cycles{port->avr_->cycle}, std::uint8_t(value)});
  } catch (...) {
    // Only allocation can fail; losing a byte beats unwinding through C.
  }
}

std::uint64_t SerialPort::cycles_per_byte() const noexcept { return UartCyclesPerByte(io_); }

void SerialPort::Send(std::string_view bytes) {
  if (pending_pos_ == pending_.size()) {
    pending_.clear();
    pending_pos_ = 0;
  }
  pending_.append(bytes);
  if (!feeding_ && !bytes.empty()) {
    feeding_ = true;
    avr_cycle_timer_register(avr_, 0, &SerialPort::OnFeed, this);
  }
}

avr_cycle_count_t SerialPort::OnFeed(avr_t* avr, avr_cycle_count_t when, void* self) noexcept {
  auto* port = static_cast<SerialPort*>(self);
  if (port->pending_pos_ >= port->pending_.size()) {
    port->feeding_ = false;
    return 0;
  }
  const auto value = std::uint8_t(port->pending_[port->pending_pos_++]);
  try {
    port->rx_.push_back({Cycles{when}, value});
  } catch (...) {
  }
  avr_raise_irq(port->input_irq_, value);
  (void)avr;
  return when + port->cycles_per_byte();
}

void SerialPort::DropBefore(std::size_t from_firmware_index, std::size_t to_firmware_index) {
  // In batches: erasing the front is a move of what is left.
  const auto drop = [](std::vector<SerialByte>& bytes, std::size_t& dropped, std::size_t index) {
    const std::size_t n = index > dropped ? std::min(index - dropped, bytes.size()) : 0;
    if (n < 4096 || n < bytes.size() / 2) return;
    bytes.erase(bytes.begin(), bytes.begin() + std::ptrdiff_t(n));
    dropped += n;
  };
  drop(tx_, tx_dropped_, from_firmware_index);
  drop(rx_, rx_dropped_, to_firmware_index);
}

void SerialPort::RearmAfterReset() noexcept {
  if (feeding_) avr_cycle_timer_register(avr_, 0, &SerialPort::OnFeed, this);
}

}  // namespace cosim
