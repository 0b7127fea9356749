#pragma once
// One ATmega2560 running one fixture ELF (simavr_probes::ElfMcu: simavr's C
// API only, since the report is built against stock and patched simavr and
// cosim::emulator links only the patched one), not paced to the wall clock, with
// everything simavr logs kept at full verbosity: the report lists it.
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "simavr_probes/atmega2560.h"
#include "simavr_probes/elf_mcu.h"

namespace fidelity_report {

inline constexpr std::uint64_t kFcpuHz = simavr_probes::atmega2560::kFcpuHz;

struct LogLine {
  int level;
  std::string text;
};

inline std::filesystem::path FixtureElf(const std::string& name) {
  return std::filesystem::path(FIDELITY_REPORT_FIXTURES) / name / ("fixture_" + name + ".elf");
}

class Mcu {
 public:
  explicit Mcu(const std::string& fixture) : Mcu(fixture, FixtureElf(fixture)) {}
  // Any other ELF, shown as `name` in the report.
  Mcu(const std::string& name, const std::filesystem::path& elf)
      : fixture_(name), mcu_(elf, {&Mcu::Logger, this, LOG_DEBUG}) {
    simavr_probes::DisableWallClockPacing(mcu_.raw());
  }

  avr_t* raw() const noexcept { return mcu_.raw(); }
  std::uint64_t cycle() const noexcept { return mcu_.cycle(); }
  const std::string& fixture() const noexcept { return fixture_; }
  const std::vector<LogLine>& log() const noexcept { return log_; }
  // False if the CPU stopped (crash, done, sleeping with interrupts off).
  bool RunUntil(std::uint64_t until) { return simavr_probes::RunUntil(mcu_.raw(), until); }

 private:
  static void Logger(avr_t* avr, const int level, const char* format, va_list args) {
    char buffer[512];
    std::vsnprintf(buffer, sizeof buffer, format, args);
    std::string text(buffer);
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    auto* self = avr != nullptr ? static_cast<Mcu*>(avr->custom.data) : nullptr;
    if (self == nullptr) {
      std::fprintf(stderr, "simavr: %s\n", text.c_str());
      return;
    }
    self->log_.push_back({level, std::move(text)});
  }

  std::string fixture_;
  std::vector<LogLine> log_;  // before mcu_: simavr logs while the MCU is made and ended
  simavr_probes::ElfMcu mcu_;
};

}  // namespace fidelity_report
