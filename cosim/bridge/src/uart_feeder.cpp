#include "cosim/bridge/uart_feeder.h"

#include <algorithm>
#include <stdexcept>

extern "C" {
#include <simavr/avr_uart.h>
#include <simavr/sim_cycle_timers.h>
}

namespace cosim::bridge {

namespace {

// Data-space address of UCSRnA; UCSRnB/C follow, UBRRnL/H at +4/+5.
std::uint16_t UcsrA(char uart) {
  switch (uart) {
    case '1':
      return 0xC8;
    case '2':
      return 0xD0;
    case '3':
      return 0x130;
    default:
      return 0xC0;
  }
}

}  // namespace

UartFrame ReadUartFrame(const avr_t* avr, char uart) noexcept {
  const std::uint16_t base = UcsrA(uart);
  const std::uint8_t a = avr->data[base], b = avr->data[base + 1], c = avr->data[base + 2];
  const unsigned ubrr = (unsigned(avr->data[base + 5] & 0x0f) << 8) | avr->data[base + 4];
  UartFrame frame;
  frame.receiver_enabled = (b & 0x10) != 0;                           // RXENn
  const bool double_speed = (a & 0x02) != 0;                          // U2Xn
  const int size_code = ((c >> 1) & 0x03) | ((b & 0x04) ? 0x04 : 0);  // UCSZn2:0
  const int data_bits = size_code == 7 ? 9 : 5 + std::min(size_code, 3);
  const bool parity = ((c >> 4) & 0x03) != 0;  // UPMn1:0
  const int stop_bits = (c & 0x08) ? 2 : 1;    // USBSn
  frame.bits = 1 + data_bits + (parity ? 1 : 0) + stop_bits;
  frame.cycles_per_bit = (double_speed ? 8u : 16u) * (ubrr + 1u);
  return frame;
}

UartFeeder::UartFeeder(const Avr& avr, char uart, std::size_t capacity_bytes)
    : avr_(avr.raw()), uart_(uart), ring_(std::max<std::size_t>(capacity_bytes, 1)) {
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
  const UartFrame frame = ReadUartFrame(avr, self.uart_);
  // simavr takes the byte now and raises RXC one frame later, as the
  // hardware does at the end of the stop bit; with the receiver off the
  // line still carries the frame but the MCU ignores it.
  avr_raise_irq(self.input_irq_, byte.value);
  try {
    self.log_.push_back({byte.arrived, Cycles{when}, byte.value, byte.source, frame.receiver_enabled});
  } catch (...) {
    // Out of memory for the log: the byte is still sent.
  }
  // Frames follow each other on the scheduled cycle, not the (possibly
  // later) instruction boundary the timer fired at, so the rate is exact.
  self.line_free_ = Cycles{when + frame.cycles_per_byte()};
  if (self.count_ == 0) {
    self.sending_ = false;
    return 0;
  }
  return self.line_free_.count;
}

}  // namespace cosim::bridge
