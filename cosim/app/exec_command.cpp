#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "command.h"
#include "cosim/avr.h"
#include "cosim/scenario_loader.h"
#include "cosim/uart_capture.h"

namespace cosim::app {
namespace {

struct ExecOptions {
  std::string firmware;
  double seconds = 1.0;
};

int RunExec(const ExecOptions& options) {
  try {
    Avr avr(options.firmware);
    UartCapture uart(avr);
    const auto wall_start = std::chrono::steady_clock::now();
    const int state = avr.RunUntil(FromSeconds(options.seconds, avr.f_cpu_hz()));
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    const std::string text = uart.text();
    std::fwrite(text.data(), 1, text.size(), stdout);
    std::fprintf(stderr, "exec: %.3f s simulated in %.3f s wall (%.1f emulated MHz)\n",
                 ToSeconds(avr.cycle(), avr.f_cpu_hz()), wall_s, double(avr.cycle().count) / wall_s / 1e6);
    for (const auto& e : avr.FidelityErrors()) std::fprintf(stderr, "exec: simavr: %s\n", e.c_str());
    if (state == cpu_Crashed || !avr.FidelityErrors().empty()) return kExitFirmwareFault;
    return kExitOk;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cosim: %s\n", MessageOf(e).c_str());
    return ExitCodeOf(e);
  }
}

}  // namespace

void AddExecCommand(CLI::App& app, CommandResult& result) {
  auto options = std::make_shared<ExecOptions>();
  CLI::App* exec = app.add_subcommand("exec", "run a firmware image alone and print its UART0 output");
  exec->add_option("firmware", options->firmware, "ELF or Intel HEX file")->required();
  exec->add_option("--seconds", options->seconds, "simulated seconds to run")
      ->check(CLI::PositiveNumber)
      ->check(CLI::Range(0.0, kMaxDuration_s));  // the cap of `cosim run`
  exec->callback([options, &result] { result.exit_code = RunExec(*options); });
}

}  // namespace cosim::app
