#pragma once
// Which executor runs the firmware's instructions: the fast core
// (cosim/emulator fast_core.h, the default) or simavr's interpreter, which
// it is proven identical to.
#include <optional>
#include <string_view>

namespace cosim {

enum class ExecutionCore { kFast, kReference };

constexpr const char* ExecutionCoreName(ExecutionCore core) noexcept {
  return core == ExecutionCore::kFast ? "fast" : "reference";
}

// "fast" or "reference"; nothing for any other text.
constexpr std::optional<ExecutionCore> ParseExecutionCore(std::string_view text) noexcept {
  if (text == "fast") return ExecutionCore::kFast;
  if (text == "reference") return ExecutionCore::kReference;
  return std::nullopt;
}

}  // namespace cosim
