#pragma once
// What the patched simavr refused (patch 0044): a data access past RAMEND, a
// flash read past FLASHEND, a jump or return outside the code. simavr keeps
// the first refusal in avr->fault and crashes the CPU; this turns it into the
// run's one-line detail and the PC of the instruction that did it.
#include <cstdint>
#include <optional>
#include <string>

extern "C" {
#include <simavr/sim_avr.h>
}

namespace cosim {

struct RefusedAccess {
  std::uint32_t pc_byte_address;  // the instruction that made the access or jumped
  std::string detail;             // e.g. "data write to 0xF000 outside the data memory (0x0000-0x21FF)"
};

// Nothing when simavr refused nothing (the CPU crashed some other way).
std::optional<RefusedAccess> RefusedAccessOf(const avr_t& avr);

}  // namespace cosim
