// core_speed's baseline row: emulated MHz of an ELF in Debian's unpatched
// simavr 1.6 with nothing attached (simulated CPU cycles / process CPU
// seconds of the run). atmega2560 at 16 MHz, the ELF's flash loaded with
// simavr's own ELF loader, wall-clock pacing off (a no-op avr->sleep, and no
// host sleep on UCSR0A polls), then avr_run() in a loop to the target cycle:
// stock simavr runs one instruction per avr_run, as it always has.
// Links simavr::stock only; the patched cases are core_speed_cosim.
//   core_speed_stock --case stock_bare --firmware ELF --seconds S
// prints one `core_speed ...` line. The whole table (compare.sh):
//   cmake --build build --target core_speed
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <exception>

#include "core_speed_cli.h"
#include "simavr_probes/elf_mcu.h"

namespace {

void QuietLogger(avr_t*, const int, const char*, va_list) {}

}  // namespace

int main(int argc, char** argv) {
  const auto args = core_speed::ParseArgs(argc, argv);
  if (!args) return 2;
  if (args->case_name != "stock_bare") {
    std::fprintf(stderr, "core_speed_stock: only --case stock_bare (the others are core_speed_cosim's)\n");
    return 2;
  }
  try {
    // avr_make_mcu_by_name("atmega2560"), avr_init, elf_read_firmware, avr_load_firmware, 16 MHz
    simavr_probes::ElfMcu mcu(args->firmware, {&QuietLogger});
    simavr_probes::DisableWallClockPacing(mcu.raw());
    const auto target_cycles = static_cast<std::uint64_t>(args->seconds * core_speed::kFcpuHz + 0.5);
    const double start_cpu_s = core_speed::ProcessCpuSeconds();
    const bool alive = simavr_probes::RunUntil(mcu.raw(), target_cycles);  // avr_run() until the cycle
    const double cpu_s = core_speed::ProcessCpuSeconds() - start_cpu_s;
    core_speed::PrintResult(*args, mcu.cycle(), cpu_s, alive ? "completed" : "stopped");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "core_speed_stock: %s\n", e.what());
    return 1;
  }
  return 0;
}
