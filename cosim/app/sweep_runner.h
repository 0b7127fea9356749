#pragma once
// The runs of one `cosim run`: one, or one per value of a sweep. Independent
// runs (each its own Avr or model, plant and files) go in parallel on a few
// threads; a single run stays on the calling thread.
#include <functional>
#include <string>
#include <vector>

#include "cosim/run_result.h"
#include "cosim/scenario.h"

namespace cosim::app {

struct PlannedRun {
  Scenario scenario;        // the sweep's value applied
  std::string label;        // "" or "2-setpoint_m=0.25" (sweep.h: unique)
  std::string file_stem;    // "<stem>" or "<stem>-2-setpoint_m=0.25": its CSV, VCD, serial log
  std::string sweep_value;  // SweepPoint::value_text: "" but for serial text, seeds and firmware
  // A Monte Carlo run (monte_carlo.h): its number (1-based), seed and draws; 0 otherwise.
  std::uint32_t mc_run = 0;
  std::uint64_t mc_seed = 0;
  std::vector<std::pair<std::string, double>> mc_values;
};

// Expands the sweep (sweep.h) or the Monte Carlo (monte_carlo.h; only run
// `mc_only_run` if not 0, as --mc-run does) and names each run's files.
std::vector<PlannedRun> PlanRuns(const Scenario& scenario, const std::string& file_stem, std::uint32_t mc_only_run = 0);

struct RunOutcome {
  RunResult result;
  // Set when the run could not be made (an exception from the engine): the
  // one-line message and the exit code it means (command.h: ExitCodeOf).
  std::string error;
  int error_exit_code = 0;
};

using RunFunction = std::function<RunResult(const PlannedRun&)>;

// Runs every plan with up to `jobs` threads (0: one per core); outcomes in
// plan order. An exception from `run` becomes the outcome's error, with the
// exit code ExitCodeOf (command.h) gives it.
std::vector<RunOutcome> RunAll(const std::vector<PlannedRun>& plans, unsigned jobs, const RunFunction& run);

}  // namespace cosim::app
