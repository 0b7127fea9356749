#pragma once
// The ISR profile of a run, with the optional control-loop and encoder
// checks, as a table for the terminal and as JSON for tools.
#include <filesystem>
#include <optional>
#include <string>

#include "cosim/elf_symbols.h"
#include "cosim/encoder_integrity.h"
#include "cosim/isr_profiler.h"
#include "cosim/loop_timer.h"

namespace cosim {

struct IsrReport {
  IsrProfile profile;
  std::optional<LoopTiming> loop;
  std::optional<EncoderIntegrityReport> encoder;
};

// `symbols` (may be null) turns PCs into "function+offset".
std::string FormatIsrReportTable(const IsrReport& report, const ElfSymbols* symbols);
std::string IsrReportJson(const IsrReport& report, const ElfSymbols* symbols);
// Written to a temporary name and renamed, so a reader never sees half a
// file. Throws std::runtime_error naming the path when it cannot be written.
void WriteIsrReportJson(const std::filesystem::path& path, const IsrReport& report, const ElfSymbols* symbols);

}  // namespace cosim
