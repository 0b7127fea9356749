// core_speed's patched rows: emulated MHz (simulated CPU cycles / process
// CPU seconds of the run) of an ELF in our patched simavr, run
//   reference_bare   by cosim::Avr with simavr's interpreter (ExecutionCore::kReference),
//   fast_bare        by cosim::Avr with the pre-decoded fast core (ExecutionCore::kFast),
//                    both with nothing attached, Avr::RunUntil batching up to the next cycle timer;
//   cosim_reference  by cosim::Engine, the full co-simulation (parts, plant, steps), on the
//   cosim_fast       interpreter or the fast core (Scenario::core); no samples, serial or files kept.
// --scenario release (the paper firmware): the rig, held near upright and let go at 2 s, as
// engine_speed_bench runs it; plain (the busy sketch): default wiring and plant, no steps.
// Only the run is timed, not loading the ELF or assembling the engine.
//   core_speed_cosim --case NAME --firmware ELF --seconds S [--scenario plain|release]
// prints one `core_speed ...` line. The whole table with the stock row (compare.sh):
//   cmake --build build --target core_speed
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>
#include <utility>

#include "core_speed_cli.h"
#include "cosim/avr.h"
#include "cosim/engine.h"
#include "cosim/scenario.h"
#include "paper_release_steps.h"

namespace {

void RunBare(const core_speed::Args& a, cosim::ExecutionCore core) {
  cosim::AvrOptions options;
  options.core = core;
  cosim::Avr avr(a.firmware, options);
  const cosim::Cycles end = cosim::FromSeconds(a.seconds, core_speed::kFcpuHz);
  const double start_cpu_s = core_speed::ProcessCpuSeconds();
  avr.RunUntil(end);
  const double cpu_s = core_speed::ProcessCpuSeconds() - start_cpu_s;
  core_speed::PrintResult(a, avr.cycle().count, cpu_s, avr.stopped() ? "stopped" : "completed");
}

cosim::Scenario BenchScenario(const core_speed::Args& a, cosim::ExecutionCore core) {
  cosim::Scenario s;
  s.name = "core_speed";
  s.firmware = a.firmware;
  s.duration_s = a.seconds;
  s.core = core;
  s.recording.serial_log = false;
  s.wall_clock_limit_s = 3600;  // a slow core on a loaded machine is a figure, not a failure
  if (a.scenario == "release") cosim::bench::AddPaperReleaseSteps(s);
  return s;
}

void RunCosim(const core_speed::Args& a, cosim::ExecutionCore core) {
  cosim::EngineOptions options;
  options.keep_samples = false;  // memory and copying are not what is measured
  options.keep_serial = false;
  cosim::Engine engine(BenchScenario(a, core), options);
  const double start_cpu_s = core_speed::ProcessCpuSeconds();
  const cosim::RunResult r = engine.Run();
  const double cpu_s = core_speed::ProcessCpuSeconds() - start_cpu_s;
  core_speed::PrintResult(a, r.simulated.count, cpu_s, std::string(cosim::OutcomeName(r.outcome)));
}

}  // namespace

int main(int argc, char** argv) {
  const auto args = core_speed::ParseArgs(argc, argv);
  if (!args) return 2;
  try {
    const std::string& c = args->case_name;
    if (c == "reference_bare") {
      RunBare(*args, cosim::ExecutionCore::kReference);
    } else if (c == "fast_bare") {
      RunBare(*args, cosim::ExecutionCore::kFast);
    } else if (c == "cosim_reference") {
      RunCosim(*args, cosim::ExecutionCore::kReference);
    } else if (c == "cosim_fast") {
      RunCosim(*args, cosim::ExecutionCore::kFast);
    } else {
      std::fprintf(stderr, "core_speed_cosim: no case %s (reference_bare, fast_bare, cosim_reference, cosim_fast)\n",
                   c.c_str());
      return 2;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "core_speed_cosim: %s\n", e.what());
    return 1;
  }
  return 0;
}
