#include "cosim/bridge/uart_feeder.h"

#include "cosim/uart_line.h"

#include <algorithm>
#include <stdexcept>

extern "C" {
#include <simavr/avr_uart.h>
#include <simavr/sim_cycle_timers.h>
}

namespace cosim::bridge {

UartFeeder::UartFeeder(const Avr& avr, char uart, std::size_t capacity_bytes)
    : avr_(avr.raw()), uart_(FindUart(avr_, uart)), ring_(std::max<std::size_t>(capacity_bytes, 1)) {
  input_irq_ = avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ(uart), UART_IRQ_INPUT);
  if (input_irq_ == nullptr) throw std::invalid_argument(std::string("MCU has no UART") + uart);
  log_.reserve(1024);
}

UartFeeder::~UartFeeder() { avr_cycle_timer_cancel(avr_, &UartFeeder::SendNext, this); }

bool UartFeeder::Push(std::uint8_t value, int source) noexcept {
  if (count_ == ring_.size()) return false;
  ring_[(head_ + count_) % ring_.size()] = {value, source, Cycles{avr_->cycle}};
  ++count_;
  if (!sending_) {
    sending_ = true;
    const std::uint64_t now = avr_->cycle;
    const std::uint64_t start = std::max(now + 1, line_free_.count);
    avr_cycle_timer_register(avr_, start - now, &UartFeeder::SendNext, this);
  }
  return true;
}

avr_cycle_count_t UartFeeder::SendNext(avr_t* avr, avr_cycle_count_t when, void* param) noexcept {
  auto& self = *static_cast<UartFeeder*>(param);
  if (self.count_ == 0) {
    self.sending_ = false;
    return 0;
  }
  const Pending byte = self.ring_[self.head_];
  self.head_ = (self.head_ + 1) % self.ring_.size();
  --self.count_;
  const bool received = UartReceiverEnabled(avr, self.uart_);
  // simavr takes the byte now and raises RXC one frame later, as the
  // hardware does at the end of the stop bit; with the receiver off the
  // line still carries the frame but the MCU ignores it.
  avr_raise_irq(self.input_irq_, byte.value);
  try {
    self.log_.push_back({byte.arrived, Cycles{when}, byte.value, byte.source, received});
  } catch (...) {
    // Out of memory for the log: the byte is still sent.
  }
  // Frames follow each other on the scheduled cycle, not the (possibly
  // later) instruction boundary the timer fired at, so the rate is exact.
  self.line_free_ = Cycles{when + UartCyclesPerByte(self.uart_)};
  if (self.count_ == 0) {
    self.sending_ = false;
    return 0;
  }
  return self.line_free_.count;
}

}  // namespace cosim::bridge
