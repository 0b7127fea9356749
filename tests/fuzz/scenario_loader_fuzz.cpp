// Fuzz target: the scenario loader. Any text must end in a Scenario or in a
// ScenarioError (the one-line file:line:column message); anything else (a
// crash, a sanitizer report, another exception type, a hang or a memory
// blow-up that libFuzzer's limits catch) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "cosim/scenario_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  cosim::LoadOptions options;
  options.check_firmware_file = false;  // structure only: no file system lookups
  options.variables["COSIM_FIRMWARE_DIR"] = "/nonexistent";
  try {
    (void)cosim::LoadScenarioFromString(text, "fuzz/scenario.yaml", options);
  } catch (const cosim::ScenarioError&) {
  }
  return 0;
}
