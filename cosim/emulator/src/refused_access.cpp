#include "cosim/refused_access.h"

#include <string_view>

#include "cosim/hex_text.h"

namespace cosim {

std::optional<RefusedAccess> RefusedAccessOf(const avr_t& avr) {
  if (avr.fault.what == nullptr) return std::nullopt;
  const std::string_view what = avr.fault.what;
  const std::uint32_t address = avr.fault.address;
  const std::string data_memory = "the data memory (0x0000-" + HexText(avr.ramend, 4) + ")";
  const std::string flash = "the flash (0x00000-" + HexText(avr.flashend, 5) + ")";
  std::string detail;
  if (what == "data write" || what == "stack push" || what == "return address push") {
    detail = std::string(what) + " to " + HexText(address, 4) + " outside " + data_memory;
  } else if (what == "data read" || what == "stack pop" || what == "return address pop") {
    detail = std::string(what) + " from " + HexText(address, 4) + " outside " + data_memory;
  } else if (what == "flash read") {
    detail = "flash read from " + HexText(address, 5) + " outside " + flash;
  } else if (what == "spm page write") {
    detail = "spm page write at " + HexText(address, 5) + " outside " + flash;
  } else if (what == "instruction fetch") {
    detail = "instruction fetch at " + HexText(address, 5) + " past the end of " + flash;
  } else {  // a jump, call or return: its mnemonic
    detail = std::string(what) + " to " + HexText(address, 5) + " outside the code (0x00000-" +
             HexText(avr.codeend > 0 ? avr.codeend - 1 : 0, 5) + ")";
  }
  return RefusedAccess{avr.fault.pc, std::move(detail)};
}

}  // namespace cosim
