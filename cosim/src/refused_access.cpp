#include "cosim/refused_access.h"

#include <cstdio>
#include <string_view>

namespace cosim {

namespace {

std::string Hex(std::uint32_t value, int digits) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%0*X", digits, value);
  return text;
}

}  // namespace

std::optional<RefusedAccess> RefusedAccessOf(const avr_t& avr) {
  if (avr.fault.what == nullptr) return std::nullopt;
  const std::string_view what = avr.fault.what;
  const std::uint32_t address = avr.fault.address;
  const std::string data_memory = "the data memory (0x0000-" + Hex(avr.ramend, 4) + ")";
  const std::string flash = "the flash (0x00000-" + Hex(avr.flashend, 5) + ")";
  std::string detail;
  if (what == "data write" || what == "stack push" || what == "return address push") {
    detail = std::string(what) + " to " + Hex(address, 4) + " outside " + data_memory;
  } else if (what == "data read" || what == "stack pop" || what == "return address pop") {
    detail = std::string(what) + " from " + Hex(address, 4) + " outside " + data_memory;
  } else if (what == "flash read") {
    detail = "flash read from " + Hex(address, 5) + " outside " + flash;
  } else if (what == "spm page write") {
    detail = "spm page write at " + Hex(address, 5) + " outside " + flash;
  } else if (what == "instruction fetch") {
    detail = "instruction fetch at " + Hex(address, 5) + " past the end of " + flash;
  } else {  // a jump, call or return: its mnemonic
    detail = std::string(what) + " to " + Hex(address, 5) + " outside the code (0x00000-" +
             Hex(avr.codeend > 0 ? avr.codeend - 1 : 0, 5) + ")";
  }
  return RefusedAccess{avr.fault.pc, std::move(detail)};
}

}  // namespace cosim
