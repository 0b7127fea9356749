#pragma once
// The pushes a live view's buttons gave a run, as <stem>.pushes.log records
// them (one per line: the cycle the force starts, force, duration, point),
// so that `cosim run S.yaml --push-replay LOG` gives them again at the same
// cycles (Engine::InjectDisturbance) and repeats the run byte for byte.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cosim/cycles.h"
#include "cosim/scenario.h"

namespace cosim::live {

struct PushRecord {
  Cycles at;          // the wake the force starts at (a quantum boundary)
  DisturbStep push;   // force, duration, point
  std::string label;  // the button ("push tip"); no spaces
};

void WritePushLog(const std::filesystem::path& path, const std::vector<PushRecord>& records);
// Throws std::invalid_argument "FILE:LINE: expected ..., got '...'" for a
// line that is not a record, or cycles that go back in time.
std::vector<PushRecord> ReadPushLog(const std::filesystem::path& path);

}  // namespace cosim::live
