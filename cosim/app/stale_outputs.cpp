#include "stale_outputs.h"

#include <array>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace cosim::app {
namespace {

// Every file `cosim run` writes ends so (see engine.cpp, debug_session.cpp, run_command.cpp).
constexpr std::array<std::string_view, 11> kOutputEndings = {
    ".csv", ".vcd", ".serial.log", ".serial_tcp.log", ".profile.json", ".json", ".junit.xml",
    ".png", ".mp4", ".gif",        ".partial",
};

bool EndsWith(std::string_view s, std::string_view end) {
  return s.size() >= end.size() && s.substr(s.size() - end.size()) == end;
}

// "<stem>.<ending>" or, a sweep's run, "<stem>-<label>.<ending>".
bool IsOutputOf(std::string_view name, std::string_view stem, bool sweep) {
  if (name.size() <= stem.size() || name.substr(0, stem.size()) != stem) return false;
  const char next = name[stem.size()];
  if (next != '.' && !(sweep && next == '-')) return false;
  for (std::string_view ending : kOutputEndings) {
    if (EndsWith(name, ending)) return true;
  }
  return false;
}

}  // namespace

void RemoveStaleOutputs(const std::filesystem::path& out_dir, const std::string& stem, bool sweep) {
  std::error_code ec;
  if (!std::filesystem::is_directory(out_dir, ec)) return;
  for (const auto& entry : std::filesystem::directory_iterator(out_dir, ec)) {
    if (!entry.is_regular_file(ec) || !IsOutputOf(entry.path().filename().string(), stem, sweep)) continue;
    if (!std::filesystem::remove(entry.path(), ec) && ec) {
      throw std::runtime_error(entry.path().string() + ": cannot remove a stale output (" + ec.message() + ")");
    }
  }
}

}  // namespace cosim::app
