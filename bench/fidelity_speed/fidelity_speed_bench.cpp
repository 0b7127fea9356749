// Emulated MHz of the busy sketch (analogWrite on PE3, a quadrature encoder
// on INT4/INT5 with INPUT_PULLUP, Serial at 115200) over 10 simulated
// seconds, with encoder edges injected at exact cycles at 1000 edges/s and
// both encoder lines held low from reset on (the pendulum at rest).
//
// Built once per simavr variant (see CMakeLists.txt); only simavr's C API is
// used, so each executable links exactly one simavr. Prints one line
//   fidelity_speed <variant>: <s> simulated s in <s> s = <MHz> emulated MHz, ...
// for compare.sh, besides Google Benchmark's own report.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <stdexcept>

#include "simavr_probes/atmega2560.h"
#include "simavr_probes/elf_mcu.h"
#include "simavr_probes/process_cpu_clock.h"
#include "simavr_probes/quadrature_source.h"
#include "simavr_probes/uart_tx_log.h"

namespace {

using simavr_probes::atmega2560::kFcpuHz;
constexpr std::uint64_t kSimulatedSeconds = 10;
constexpr std::uint64_t kEdgesPerSecond = 1000;

void QuietLogger(avr_t*, const int, const char*, va_list) {}

// One MCU running the busy sketch, not paced to the wall clock, with its
// encoder lines driven.
class BusySketch {
 public:
  BusySketch()
      : mcu_(FIDELITY_SPEED_ELF, {&QuietLogger}),
        encoder_(mcu_.raw(), 'E', 4, 5, kFcpuHz / kEdgesPerSecond),
        uart_(mcu_.raw()) {
    simavr_probes::DisableWallClockPacing(mcu_.raw());
  }

  void RunUntil(std::uint64_t cycle) {
    if (!simavr_probes::RunUntil(mcu_.raw(), cycle)) throw std::runtime_error("the sketch stopped");
  }
  std::uint64_t cycle() const { return mcu_.cycle(); }
  std::uint64_t edges() const { return encoder_.edges(); }
  std::uint64_t uart_bytes() const { return uart_.bytes().size(); }

 private:
  simavr_probes::ElfMcu mcu_;
  simavr_probes::ForwardQuadratureSource encoder_;
  simavr_probes::UartTxLog uart_;
};

void BM_BusySketch10SimulatedSeconds(benchmark::State& state) {
  double mhz = 0;
  for (auto _ : state) {
    BusySketch sketch;
    const auto start = std::chrono::steady_clock::now();
    const double start_cpu_s = simavr_probes::ProcessCpuSeconds();
    sketch.RunUntil(kSimulatedSeconds * kFcpuHz);
    const double cpu_s = simavr_probes::ProcessCpuSeconds() - start_cpu_s;
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // per CPU second: the machine is shared, wall time depends on its load
    mhz = double(sketch.cycle()) / cpu_s / 1e6;
    std::printf(
        "fidelity_speed %s: %.1f simulated s in %.2f s CPU (%.2f s wall) = %.1f emulated MHz, "
        "%llu encoder edges, %llu UART bytes\n",
        FIDELITY_SPEED_VARIANT, double(sketch.cycle()) / kFcpuHz, cpu_s, wall_s, mhz,
        static_cast<unsigned long long>(sketch.edges()), static_cast<unsigned long long>(sketch.uart_bytes()));
    std::fflush(stdout);
  }
  state.counters["emulated_MHz"] = mhz;
}
BENCHMARK(BM_BusySketch10SimulatedSeconds)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
