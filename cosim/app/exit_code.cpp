#include <cstdio>
#include <filesystem>
#include <new>
#include <stdexcept>

#include "command.h"
#include "cosim/input_error.h"
#include "cosim/utf8.h"

namespace cosim::app {

int ExitCodeOf(const std::exception& e) noexcept {
  if (dynamic_cast<const InputError*>(&e) != nullptr || dynamic_cast<const std::invalid_argument*>(&e) != nullptr ||
      dynamic_cast<const std::filesystem::filesystem_error*>(&e) != nullptr ||
      dynamic_cast<const std::bad_alloc*>(&e) != nullptr) {
    return kExitInvalidInput;
  }
  return kExitFirmwareFault;
}

std::string MessageOf(const std::exception& e) {
  if (dynamic_cast<const std::bad_alloc*>(&e) != nullptr) {
    return "out of memory: the run needs more than this machine gives it";
  }
  return e.what();
}

CLI::Validator Utf8Path() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        const auto bad = FirstInvalidUtf8(value);
        if (!bad) return {};
        char byte[8];
        std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(value[*bad]));
        return "expected a UTF-8 path (the reports name it), got the byte " + std::string(byte) + " at offset " +
               std::to_string(*bad);
      },
      "UTF-8");
}

}  // namespace cosim::app
