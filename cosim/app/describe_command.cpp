// `cosim describe RIG|SCENARIO [--json | --as-rig-file NAME]`: a rig's
// parameters with their sources, the derived figures and the linear model
// (cosim/rig_description.h), for a preset name, a rig file or a scenario.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "command.h"
#include "cosim/input_error.h"
#include "cosim/rig_description.h"
#include "cosim/rig_file.h"
#include "cosim/scenario_loader.h"

namespace cosim::app {
namespace {

struct DescribeOptions {
  std::string subject;
  bool json = false;
  std::string as_rig_file;
};

RigDescription Describe(const std::string& subject) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(subject, ec)) {
    for (const std::string& preset : PlantPresetNames()) {
      if (subject == preset) return DescribePreset(preset);
    }
    std::string presets;
    for (const std::string& p : PlantPresetNames()) presets += (presets.empty() ? "" : ", ") + p;
    throw InputError("describe: expected a preset (" + presets + "), a rig file or a scenario file, got `" + subject +
                     "` (no such file)");
  }
  if (IsRigFile(subject)) return DescribeRigFile(LoadRigFile(subject));
  // The firmware is not needed to describe the rig it runs against.
  LoadOptions load;
  load.check_firmware_file = false;
  load.variables["COSIM_FIRMWARE_DIR"] = "firmware";
  return DescribeScenario(LoadScenario(subject, load));
}

int RunDescribe(const DescribeOptions& options) {
  try {
    const RigDescription d = Describe(options.subject);
    const std::string text = options.json                   ? DescriptionJson(d)
                             : !options.as_rig_file.empty() ? DescriptionRigFile(d, options.as_rig_file)
                                                            : DescriptionText(d);
    std::fwrite(text.data(), 1, text.size(), stdout);
    return kExitOk;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cosim: %s\n", MessageOf(e).c_str());
    return ExitCodeOf(e);
  }
}

}  // namespace

void AddDescribeCommand(CLI::App& app, CommandResult& result) {
  auto options = std::make_shared<DescribeOptions>();
  CLI::App* describe = app.add_subcommand(
      "describe", "print a rig's parameters (with their sources), derived figures and linear model at upright");
  describe->add_option("subject", options->subject, "a preset (table1, rig, fig12_heavy), a rig file or a scenario")
      ->required();
  auto* json = describe->add_flag("--json", options->json, "print one JSON object");
  describe->add_option("--as-rig-file", options->as_rig_file, "print the parameters as a rig file with this name")
      ->excludes(json);
  describe->callback([options, &result] { result.exit_code = RunDescribe(*options); });
}

}  // namespace cosim::app
