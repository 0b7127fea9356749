#pragma once
// Bytes on a serial line, each stamped with the cycle it crossed the UART,
// and the lines they make: what the serial port part records, the serial
// log writes and the verdict reads, without the emulator.
#include <cstdint>
#include <string>
#include <vector>

#include "cosim/cycles.h"

namespace cosim {

struct SerialByte {
  Cycles cycle;
  std::uint8_t value;
};

// A line of text, stamped with the cycle of its first byte.
struct SerialLine {
  Cycles cycle;
  std::string text;  // without the line end
};

// The bytes as one string, line ends and all.
std::string SerialText(const std::vector<SerialByte>& bytes);

// Splits bytes into lines at '\n' (a '\r' before it is dropped); a last
// unterminated line is included if `include_partial`.
std::vector<SerialLine> SplitLines(const std::vector<SerialByte>& bytes, bool include_partial = true);

}  // namespace cosim
