// Fuzz target: the serial command path of the paper's firmware, compiled for
// the host: bytes -> LineAssembler -> ParseCommand, as the sketch runs them on
// every byte the UART receives. It must never read past its buffers, and a
// parsed command must carry what its kind promises.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "src/command_parser.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fw::LineAssembler lines;
  for (std::size_t i = 0; i < size; ++i) {
    if (lines.Push(char(data[i])) != fw::LineAssembler::Result::kLine) continue;
    fw::Command command{};
    const fw::ParseError error = fw::ParseCommand(lines.line(), &command);
    if (fw::ParseErrorMessage(error) == nullptr) std::abort();
    if (error != fw::ParseError::kNone) continue;
    const bool gains = command.kind == fw::CommandKind::kAngleGains || command.kind == fw::CommandKind::kPositionGains;
    for (int k = 0; gains && k < 3; ++k) {
      if (!(command.values[k] >= 0.0f)) std::abort();  // the parser promises non-negative gains
    }
  }
  return 0;
}
