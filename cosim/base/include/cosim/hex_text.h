#pragma once
// Addresses and bytes in messages: "0x" and at least `digits` upper-case hex
// digits, e.g. HexText(0xF000, 4) = "0xF000", HexText(0x1e000, 5) = "0x1E000".
#include <cstdint>
#include <cstdio>
#include <string>

namespace cosim {

inline std::string HexText(std::uint32_t value, int digits) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%0*X", digits, value);
  return text;
}

}  // namespace cosim
