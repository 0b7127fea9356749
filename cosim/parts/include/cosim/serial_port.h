#pragma once
// UART0 of the board as a serial cable: bytes the firmware sends, each
// stamped with the cycle simavr emitted it, and bytes sent to the firmware,
// fed one per frame time of the UART as the firmware configured it.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "cosim/avr.h"
#include "cosim/serial_bytes.h"

struct avr_uart_t;

namespace cosim {

class SerialPort {
 public:
  explicit SerialPort(Avr& avr, char uart = '0');
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  void Attach();
  // Queues bytes for the firmware; they enter the UART one frame time apart.
  void Send(std::string_view bytes);
  // After an MCU reset: re-arms the feed for bytes still queued.
  void RearmAfterReset() noexcept;

  // The bytes not yet dropped: from_firmware()[i] is byte from_firmware_dropped() + i of the run.
  const std::vector<SerialByte>& from_firmware() const noexcept { return tx_; }
  const std::vector<SerialByte>& to_firmware() const noexcept { return rx_; }
  std::size_t from_firmware_dropped() const noexcept { return tx_dropped_; }
  std::size_t to_firmware_dropped() const noexcept { return rx_dropped_; }
  // Forgets the bytes before these run indices (they were logged and read).
  void DropBefore(std::size_t from_firmware_index, std::size_t to_firmware_index);
  std::size_t pending_to_firmware() const noexcept { return pending_.size() - pending_pos_; }
  // The UART's frame time as the firmware set it up [cycles].
  std::uint64_t cycles_per_byte() const noexcept;

 private:
  static void OnOutput(avr_irq_t* irq, std::uint32_t value, void* self) noexcept;
  static avr_cycle_count_t OnFeed(avr_t* avr, avr_cycle_count_t when, void* self) noexcept;

  avr_t* avr_;
  char uart_;
  avr_uart_t* io_;
  avr_irq_t* output_irq_ = nullptr;
  avr_irq_t* input_irq_ = nullptr;
  std::vector<SerialByte> tx_;
  std::vector<SerialByte> rx_;
  std::size_t tx_dropped_ = 0, rx_dropped_ = 0;
  std::string pending_;
  std::size_t pending_pos_ = 0;
  bool feeding_ = false;
};

}  // namespace cosim
