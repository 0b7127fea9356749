#include "cosim/run_result.h"

namespace cosim {

std::string_view OutcomeName(Outcome outcome) noexcept {
  switch (outcome) {
    case Outcome::kCompleted:
      return "completed";
    case Outcome::kFell:
      return "fell";
    case Outcome::kCrashed:
      return "crashed";
    case Outcome::kHung:
      return "hung";
    case Outcome::kWatchdogReset:
      return "watchdog_reset";
    case Outcome::kWallClockLimit:
      return "wall_clock_limit";
    case Outcome::kEmulatorError:
      return "emulator_error";
    case Outcome::kInterrupted:
      return "interrupted";
  }
  return "unknown";
}

}  // namespace cosim
