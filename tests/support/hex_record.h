#pragma once
// Intel HEX text for loader tests: one record with its checksum computed.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace cosim::test {

inline std::string HexRecord(std::uint8_t type, std::uint16_t address, const std::vector<std::uint8_t>& data) {
  std::vector<std::uint8_t> bytes{std::uint8_t(data.size()), std::uint8_t(address >> 8), std::uint8_t(address), type};
  bytes.insert(bytes.end(), data.begin(), data.end());
  unsigned sum = 0;
  for (std::uint8_t b : bytes) sum += b;
  bytes.push_back(std::uint8_t(0x100 - (sum & 0xFF)));
  std::string line = ":";
  char hex[3];
  for (std::uint8_t b : bytes) {
    std::snprintf(hex, sizeof hex, "%02X", b);
    line += hex;
  }
  return line + "\n";
}

inline const std::string kHexEof = ":00000001FF\n";
// The ATmega2560's flash.
inline constexpr std::uint32_t kFlashBytes = 256 * 1024;

}  // namespace cosim::test
