#include "stop_signals.h"

#include <csignal>

namespace cosim::app {
namespace {

// The one piece of state a signal handler may touch (async-signal-safe).
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void RecordStopSignal(int signal_number) { g_stop_signal = signal_number; }

}  // namespace

void CatchStopSignals() {
  struct sigaction action {};
  action.sa_handler = &RecordStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // writes in progress finish; the run stops at its next sync point
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int StopSignal() noexcept { return g_stop_signal; }

}  // namespace cosim::app
