#pragma once
// The notes a run ends with, for the printed summary and the JSON report:
// the scenario steps' notes (a wait that timed out, ...), then what the run
// saw the firmware do that a rig would not have taken as asked (a sonar
// pinged faster than its echo cycle), then the wiring warnings (a wired
// output the firmware never drove, ...).
#include <optional>
#include <string>
#include <vector>

#include "cosim/run_result.h"

namespace cosim {

// "sonar pinged 500 times sooner than its 60 ms echo cycle (shortest interval 10.00 ms); 0 pings got
// no echo (0 while ECHO was high, 0 inside the lockout)"; none if every ping kept the cycle and was answered.
std::optional<std::string> SonarCycleNote(const RunResult& run);

std::vector<std::string> RunNotes(const RunResult& run);

}  // namespace cosim
