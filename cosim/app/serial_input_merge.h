#pragma once
// Bytes fed to UART0 beside the engine's own serial port (--serial-tcp,
// --serial-replay, the live view's console), into the run's serial log at
// the cycle each frame began.
#include <cstdint>
#include <vector>

#include "cosim/bridge/uart_feeder.h"
#include "cosim/run_result.h"
#include "cosim/serial_port.h"

namespace cosim::app {

// The engine's port has every byte (the run need not have kept them).
void MergeSerialInput(RunResult& result, const SerialPort& port, const std::vector<bridge::SerialInputRecord>& input,
                      std::uint32_t f_cpu_hz);

}  // namespace cosim::app
