#pragma once
// Feeds bytes into one of the MCU's UART receivers the way a serial line
// does: one frame after another at the byte rate the firmware configured
// (uart_line.h), each starting at an exact cycle. A byte that
// arrives while the line is busy waits its turn; the bytes are logged with
// their cycles so a run can be replayed exactly.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cosim/avr.h"

struct avr_uart_t;

namespace cosim::bridge {

struct SerialInputRecord {
  Cycles arrived;    // handed to the feeder (simulated time of arrival)
  Cycles start_bit;  // the frame's start bit (when simavr received the byte)
  std::uint8_t value;
  int source;     // who sent it (the TCP bridge's client id)
  bool received;  // false: the firmware had the receiver disabled
};

class UartFeeder {
 public:
  // Not copyable: simavr keeps a pointer to this object.
  UartFeeder(const Avr& avr, char uart = '0', std::size_t capacity_bytes = 4096);
  ~UartFeeder();
  UartFeeder(const UartFeeder&) = delete;
  UartFeeder& operator=(const UartFeeder&) = delete;

  // Queues a byte arriving now; false (and nothing queued) when full.
  bool Push(std::uint8_t value, int source) noexcept;
  std::size_t queued() const noexcept { return count_; }
  std::size_t room() const noexcept { return ring_.size() - count_; }
  const std::vector<SerialInputRecord>& log() const noexcept { return log_; }

 private:
  static avr_cycle_count_t SendNext(avr_t* avr, avr_cycle_count_t when, void* param) noexcept;

  avr_t* avr_;
  avr_irq_t* input_irq_;
  avr_uart_t* uart_;
  struct Pending {
    std::uint8_t value;
    int source;
    Cycles arrived;
  };
  std::vector<Pending> ring_;
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  bool sending_ = false;  // the timer is armed
  Cycles line_free_;      // the previous frame's stop bit ends here
  std::vector<SerialInputRecord> log_;
};

}  // namespace cosim::bridge
