// A HEX firmware (what the Arduino IDE exports) runs like its ELF; only what
// is found by symbol is missing. One list, so the summary, the JSON and the
// README say the same.
#include "cosim/run_result.h"

namespace cosim {

std::vector<std::string> HexModeLimits() {
  return {
      "firmware variables (recording.firmware_symbols, wait_until on fw_*)",
      "the encoder counter check (the counter is read by symbol)",
      "function names (crash sites and profile stretches are flash addresses)",
      "--profile-loop FUNCTION or VARIABLE (the loop is found from timer ISRs or the TRIG pin)",
  };
}

}  // namespace cosim
