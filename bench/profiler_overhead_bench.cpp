// What `cosim run --profile` costs on the host: the paper firmware alone in
// simavr for 50 ms of simulated time per iteration, bare and with each of
// the profiler's parts attached. Compare the times of one run (ratios).
//   bare             the firmware alone
//   isr_profiler     + ISR profiler (hooks on simavr's IRQs only)
//   function_entry   + --profile-loop FUNCTION (a cycle timer every instruction)
//   variable_change  + --profile-loop VARIABLE (the same, reading 4 bytes)
#include <benchmark/benchmark.h>

#include <memory>

#include "cosim/avr.h"
#include "cosim/elf_symbols.h"
#include "cosim/firmware_variables.h"
#include "cosim/isr_profiler.h"
#include "cosim/loop_timer.h"
#include "fixture_path.h"

namespace cosim {
namespace {

constexpr double kSimulated_s = 0.05;

enum class Attach { kBare, kIsrProfiler, kFunctionEntry, kVariableChange };

void BM_PaperFirmware(benchmark::State& state, Attach attach) {
  const auto elf = test::FirmwareFile("pendulum/pendulum_firmware.elf");
  const ElfSymbols symbols = ElfSymbols::Read(elf);
  for (auto _ : state) {
    state.PauseTiming();
    Avr avr(elf);
    std::unique_ptr<IsrProfiler> profiler;
    std::unique_ptr<FunctionEntryTimer> entries;
    std::unique_ptr<VariableChangeTimer> changes;
    if (attach != Attach::kBare) profiler = std::make_unique<IsrProfiler>(avr, &symbols);
    if (attach == Attach::kFunctionEntry) {
      entries =
          std::make_unique<FunctionEntryTimer>(avr, symbols.Find("_Z14serialEventRunv")->address, "serialEventRun");
    }
    if (attach == Attach::kVariableChange) {
      changes = std::make_unique<VariableChangeTimer>(avr, ResolveIntegerVariable(symbols, "angle_compute_count"));
    }
    state.ResumeTiming();
    avr.RunUntil(FromSeconds(kSimulated_s, avr.f_cpu_hz()));
    benchmark::DoNotOptimize(avr.cycle());
  }
  state.counters["emulated_MHz"] =
      benchmark::Counter(kSimulated_s * 16.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK_CAPTURE(BM_PaperFirmware, bare, Attach::kBare)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PaperFirmware, isr_profiler, Attach::kIsrProfiler)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PaperFirmware, function_entry, Attach::kFunctionEntry)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PaperFirmware, variable_change, Attach::kVariableChange)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cosim

BENCHMARK_MAIN();
