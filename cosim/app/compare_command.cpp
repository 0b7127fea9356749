// `cosim compare RUN_A RUN_B [--scenario S.yaml]`: compares two run output
// directories (A the baseline) with the tolerances of the scenario's
// `compare:` section, or the defaults. Exit 0 within every tolerance, 1 a
// tolerance exceeded, 2 bad input.
#include <cstdio>
#include <memory>

#include "baseline_compare.h"
#include "command.h"
#include "cosim/scenario_loader.h"
#include "load_defaults.h"

namespace cosim::app {
namespace {

struct CompareOptions {
  std::string run_a;
  std::string run_b;
  std::string scenario;
  std::string json_path;
  std::string junit_path;
  bool plot = false;
};

int Compare(const CompareOptions& options) {
  CompareRequest request;
  request.baseline_dir = options.run_a;
  request.run_dir = options.run_b;
  request.json = options.json_path;
  request.junit = options.junit_path;
  request.plot = options.plot;
  if (!options.scenario.empty()) {
    try {
      // Only its `compare:` section is used: its firmware need not exist here.
      LoadOptions load = DefaultLoadOptions();
      load.check_firmware_file = false;
      request.config = LoadScenario(options.scenario, load).compare;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "cosim: %s\n", MessageOf(e).c_str());
      return kExitInvalidInput;
    }
  }
  return CompareAndReport(request);
}

}  // namespace

void AddCompareCommand(CLI::App& app, CommandResult& result) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* compare = app.add_subcommand(
      "compare",
      "compare two runs' output directories (A the baseline): signals, serial log, outcome, metrics, "
      "ISR profile, firmware size");
  compare->add_option("run_a", options->run_a, "baseline run's output directory")->required()->check(Utf8Path());
  compare->add_option("run_b", options->run_b, "the run to check against it")->required()->check(Utf8Path());
  compare->add_option("--scenario", options->scenario, "take the tolerances from this scenario's `compare:` section")
      ->check(CLI::ExistingFile)
      ->check(Utf8Path());
  compare->add_option("--json", options->json_path, "comparison JSON (default <run_b>/<name>.compare.json)")
      ->check(Utf8Path());
  compare->add_option("--junit", options->junit_path, "comparison JUnit (default <run_b>/<name>.compare.junit.xml)")
      ->check(Utf8Path());
  compare->add_flag("--plot", options->plot, "draw <run_b>/<name>.compare.png: both runs, the divergence marked");
  compare->callback([options, &result] { result.exit_code = Compare(*options); });
}

}  // namespace cosim::app
