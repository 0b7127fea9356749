#pragma once
// What a set of runs says across its runs, shared by `cosim run` and
// `cosim merge` so that both write the same reports: a sweep's trends and
// limits, a Monte Carlo's draws and statistical checks.
#include <cstdint>
#include <string>
#include <vector>

#include "cosim/run_report.h"
#include "cosim/scenario.h"
#include "sweep_runner.h"

namespace cosim::app {

// `set.runs[i]` belongs to `plans[i]`. `scenario_arg` is the scenario's path
// as given on the command line (a worst run's reproduction command);
// `mc_only_run`: --mc-run N (the draws reported, no statistics checked).
void AddAcrossRunChecks(const Scenario& scenario, const std::vector<PlannedRun>& plans, const std::string& scenario_arg,
                        std::uint32_t mc_only_run, RunSet& set);

// Prints the sweep's or the Monte Carlo's checks and the worst runs.
void PrintAcrossRunChecks(const RunSet& set);

}  // namespace cosim::app
