// "Find more": every fixture sketch run for one simulated second with no
// stimulus, and what simavr logged at full verbosity, then the paper's
// firmware the same way when it is built. (The measurement sections list
// the logs of their own, stimulated, runs.)
#include <filesystem>
#include <set>
#include <string>

#include "report_sections.h"

namespace fidelity_report {

void ReportFixtureLogs(Table& table) {
  std::set<std::string> names;  // sorted: the same row order on every machine
  for (const auto& entry : std::filesystem::directory_iterator(FIDELITY_REPORT_FIXTURES)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_directory() && std::filesystem::exists(FixtureElf(name))) names.insert(name);
  }
  for (const std::string& name : names) {
    Mcu mcu(name);
    const bool alive = mcu.RunUntil(kFcpuHz);
    if (!alive) {
      table.Add("simavr log", name + " CPU state after 1 s",
                "stopped (state " + std::to_string(mcu.raw()->state) + ")");
    }
    AddLogSummary(table, mcu, "1 s idle");
  }
  const std::filesystem::path paper(FIDELITY_REPORT_PAPER_ELF);
  if (std::filesystem::exists(paper)) {
    Mcu mcu("pendulum_firmware", paper);
    if (!mcu.RunUntil(kFcpuHz)) table.Add("simavr log", "pendulum_firmware CPU state after 1 s", "stopped");
    AddLogSummary(table, mcu, "1 s, no parts");
  }
}

}  // namespace fidelity_report
