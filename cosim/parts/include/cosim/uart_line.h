#pragma once
// One USART of the MCU as simavr models it: its frame time, as the firmware
// configured it (UBRRn, U2Xn, UCSRnC: start, data, parity and stop bits; our
// simavr patch keeps it current on every write), and whether its receiver is
// on. The serial port and the TCP bridge's feeder both pace bytes by it.
#include <cstdint>

#include "cosim/avr.h"

struct avr_uart_t;

namespace cosim {

// The USART named '0'..'3'; throws std::invalid_argument when the MCU has none.
avr_uart_t* FindUart(avr_t* avr, char uart);

// One frame on the line [cycles].
std::uint64_t UartCyclesPerByte(const avr_uart_t* uart) noexcept;

// RXENn: a byte on the line while it is off is not received.
bool UartReceiverEnabled(avr_t* avr, const avr_uart_t* uart) noexcept;

}  // namespace cosim
