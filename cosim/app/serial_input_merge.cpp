#include "serial_input_merge.h"

#include <algorithm>

#include "cosim/serial_log.h"

namespace cosim::app {

void MergeSerialInput(RunResult& result, const SerialPort& port, const std::vector<bridge::SerialInputRecord>& input,
                      std::uint32_t f_cpu_hz) {
  if (input.empty()) return;
  std::vector<SerialByte> to_firmware = port.to_firmware();
  for (const bridge::SerialInputRecord& r : input) {
    if (r.received) to_firmware.push_back({r.start_bit, r.value});
  }
  std::stable_sort(to_firmware.begin(), to_firmware.end(),
                   [](const SerialByte& a, const SerialByte& b) { return a.cycle < b.cycle; });
  if (!result.serial_log_path.empty())
    WriteSerialLog(result.serial_log_path, port.from_firmware(), to_firmware, f_cpu_hz);
  result.serial_to_firmware = std::move(to_firmware);
}

}  // namespace cosim::app
