#pragma once
// SIGINT and SIGTERM as a request to stop: the handler only records which
// signal came; the runs poll StopSignal() where they yield (about every
// simulated ms) and end with outcome `interrupted`, so every file they write
// is complete. `cosim run` then exits 128 + the signal (130, 143).
namespace cosim::app {

// Installs the handlers (once per process; later calls do nothing).
void CatchStopSignals();

// 0, or the signal that asked the process to stop.
int StopSignal() noexcept;

}  // namespace cosim::app
