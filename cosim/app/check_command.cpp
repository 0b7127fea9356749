// `cosim check FILE...`: loads each scenario as `cosim run` would (every
// field, unit, pin and expectation, the firmware file, a sweep's plan) and
// runs nothing. One line per file: "ok" with what it would run, or the
// loader's file:line:column message. Exit 0 if every file is valid, else 2.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "command.h"
#include "cosim/scenario_loader.h"
#include "load_defaults.h"
#include "sweep_runner.h"

namespace cosim::app {
namespace {

struct CheckOptions {
  std::vector<std::string> files;
  bool quiet = false;
};

// Throws what the loader or the sweep planner throws.
std::string DescribeFile(const std::filesystem::path& file) {
  const Scenario scenario = LoadScenario(file, DefaultLoadOptions());
  const std::size_t runs = PlanRuns(scenario, file.stem().string()).size();
  const bool model = scenario.controller == Scenario::Controller::kModel;
  return scenario.name + ": " + (model ? "model controller" : scenario.firmware.string()) + ", " +
         std::to_string(runs) + (runs == 1 ? " run" : " runs");
}

int CheckFiles(const CheckOptions& options) {
  int code = kExitOk;
  for (const std::string& name : options.files) {
    try {
      const std::string what = DescribeFile(name);
      if (!options.quiet) std::printf("ok              %s (%s)\n", name.c_str(), what.c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "cosim: %s\n", MessageOf(e).c_str());
      const int failed = ExitCodeOf(e);
      if (code == kExitOk || failed == kExitFirmwareFault) code = failed;
    }
  }
  return code;
}

}  // namespace

void AddCheckCommand(CLI::App& app, CommandResult& result) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* check = app.add_subcommand("check", "validate scenario files without running them (exit 0 valid, 2 not)");
  check->add_option("scenarios", options->files, "scenario files (YAML)")->required()->check(Utf8Path());
  check->add_flag("--quiet", options->quiet, "print only the problems");
  check->callback([options, &result] { result.exit_code = CheckFiles(*options); });
}

}  // namespace cosim::app
