#pragma once
// What `cosim run` reports for CI: a JUnit XML file (one testcase per
// expectation, one testsuite per run, plus one "[sweep]" testsuite for a
// sweep's trends; a run that broke (exit 3: crashed, hung, watchdog reset
// not expected) adds an <error> testcase named "run") and a JSON summary with outcome, metrics and results.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cosim/monte_carlo.h"
#include "cosim/run_result.h"
#include "cosim/scenario.h"
#include "cosim/verdict.h"

namespace cosim {

// One run of a scenario (a sweep has several).
struct RunReport {
  std::string scenario_name;
  std::filesystem::path scenario_file;
  std::string label;  // "" or, in a sweep, "model.setpoint_m=0.2"
  // A sweep's value as the run got it (SweepPoint::value_text): serial text,
  // a seed, a firmware file; "" for a number (the label has it exactly).
  std::string sweep_value;
  std::string controller;  // "firmware" or "model"
  Outcome outcome = Outcome::kCompleted;
  std::string outcome_detail;
  double simulated_s = 0.0;
  double wall_s = 0.0;
  std::vector<ExpectationResult> results;
  std::vector<MetricValue> metrics;
  std::vector<std::string> notes;      // run_notes.h
  std::vector<std::string> needs_elf;  // RunResult::needs_elf (a HEX firmware)
  // The cart's end-stop hits over the whole run (the first EndStopLog::kKept
  // with their times), and whether an expectation limits them.
  EndStopLog end_stops;
  bool end_stops_checked = false;
  std::filesystem::path csv_path;
  int exit_code = 0;
  // A firmware run's flash (code and .data's initial values, as avr-size
  // counts it) and, for an ELF, RAM (.data + .bss + .noinit): what `cosim
  // compare` reports between two builds.
  std::optional<std::uint64_t> flash_bytes;
  std::optional<std::uint64_t> ram_bytes;
};

// Gathers the report of a finished run.
RunReport MakeRunReport(const Scenario& scenario, const RunResult& run, std::string label = {});

// Everything one `cosim run` did: its runs (one, or one per sweep value) and,
// for a sweep, its trend checks across them (sweep.h).
struct RunSet {
  std::string scenario_name;
  std::filesystem::path scenario_file;
  std::vector<RunReport> runs;
  std::vector<ExpectationResult> trends;
  // A Monte Carlo's seeds, values and checks (monte_carlo.h): a
  // "<name>[monte_carlo]" testsuite and a "monte_carlo" object in the JSON.
  std::optional<MonteCarloReport> monte_carlo;
};

// The exit code of the set: 128 + the signal if one stopped a run, else 3 if
// any run broke, else 1 if any expectation or trend failed, else 0.
int CombinedExitCode(const RunSet& set);

// Written atomically (atomic_file.h). Deterministic: no wall-clock times (a
// run's wall time is in the printed summary only), so the same scenario and
// seed give byte-identical files.
void WriteJUnit(const std::filesystem::path& path, const RunSet& set);
void WriteJsonSummary(const std::filesystem::path& path, const RunSet& set);

// The JUnit and JSON text, for tests.
std::string JUnitXml(const RunSet& set);
std::string JsonSummary(const RunSet& set);

}  // namespace cosim
