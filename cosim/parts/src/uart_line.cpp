#include "cosim/uart_line.h"

#include <cstring>
#include <stdexcept>
#include <string>

extern "C" {
#include <simavr/avr_uart.h>
}

namespace cosim {

avr_uart_t* FindUart(avr_t* avr, char uart) {
  for (avr_io_t* io = avr->io_port; io != nullptr; io = io->next) {
    if (io->kind != nullptr && std::strcmp(io->kind, "uart") == 0 && reinterpret_cast<avr_uart_t*>(io)->name == uart) {
      return reinterpret_cast<avr_uart_t*>(io);
    }
  }
  throw std::invalid_argument(std::string("the MCU has no UART") + uart);
}

std::uint64_t UartCyclesPerByte(const avr_uart_t* uart) noexcept { return uart->cycles_per_byte; }

bool UartReceiverEnabled(avr_t* avr, const avr_uart_t* uart) noexcept { return avr_regbit_get(avr, uart->rxen) != 0; }

}  // namespace cosim
