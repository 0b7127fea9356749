#pragma once
// A run's verdict: each expectation of the scenario checked against what the
// run recorded, the summary metrics, and the exit code of `cosim run`.
#include <optional>
#include <string>
#include <vector>

#include "cosim/run_result.h"
#include "cosim/scenario.h"

namespace cosim {

struct ExpectationResult {
  std::string name;
  bool passed = false;
  std::string message;  // one line: what was measured against what was expected
  std::optional<double> measured;  // in `unit` (metrics and bounds), if any
  std::string unit;
  int source_line = 0;
};

// One metric of the summary, in the unit its name ends with.
struct MetricValue {
  std::string name;  // "overshoot_percent", "peak_angle_deg", ...
  double value = 0.0;  // +inf: never (not settled / not fallen)
};

// Evaluates every expectation of `scenario` on `run` (its samples, serial
// output and checks). A window extending past the end of a run that stopped
// early is evaluated on the samples there are, and says so.
std::vector<ExpectationResult> EvaluateExpectations(const Scenario& scenario, const RunResult& run);

// All metrics of metrics.h over the run after the pendulum was last released
// (the whole run if it never was held), step metrics against the model
// controller's setpoint (firmware: the position at the window start).
std::vector<MetricValue> SummaryMetrics(const Scenario& scenario, const RunResult& run);

// kExitOk (0) all hold, 1 an expectation failed, 3 the run broke: the
// firmware crashed, hung or was reset by its watchdog, the run hit its
// wall-clock limit (or the emulator could not model something), and no
// `outcome:` expectation names that outcome (see cosim/app/command.h).
int ExitCodeFor(const Scenario& scenario, const RunResult& run, const std::vector<ExpectationResult>& results);

// True for the outcomes that mean the firmware or the run broke (exit 3
// unless expected).
bool IsFirmwareFault(Outcome outcome);

// True when an `outcome:` expectation of the scenario names `outcome`: the
// scenario is about that ending (a watchdog that must bite, a firmware that
// must be caught hanging), so its expectations decide, not the fault.
bool OutcomeExpected(const Scenario& scenario, Outcome outcome);

}  // namespace cosim
