#pragma once
// `cosim run`'s debugging options, and what rides along with the engine for
// them:
//   --profile            ISR timing, encoder integrity and control-loop timing:
//                        a table on stdout, <out>/<stem>.profile.json, and with
//                        --vcd one signal per interrupt vector the ELF handles.
//   --serial-tcp [H:]P   UART0 over TCP (default bind 127.0.0.1).
//   --serial-replay LOG  the bytes of an earlier --serial-tcp run, at the same cycles.
//   --gdb PORT           simavr's GDB stub on loopback; the CPU waits for avr-gdb.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "cosim/engine.h"

namespace cosim::app {

class ProfileHook;

struct DebugOptions {
  bool profile = false;
  std::string profile_loop;   // --profile-loop SYMBOL: loop timing from a function's entries or a variable's changes
  std::string serial_tcp;     // "[HOST:]PORT"; empty: no TCP serial
  std::string serial_replay;  // an earlier run's <stem>.serial_tcp.log to send again
  std::optional<std::uint16_t> gdb_port;
  bool any() const noexcept {
    return profile || !profile_loop.empty() || !serial_tcp.empty() || !serial_replay.empty() || gdb_port.has_value();
  }
};

void AddDebugOptions(CLI::App* run, DebugOptions& options);

class DebugSession {
 public:
  // Attaches to `engine` (before its Run()) the hooks the options ask for.
  // Throws std::invalid_argument with a one-line message for a bad option,
  // a port that is in use, or a profile the firmware cannot give (e.g. no ELF).
  DebugSession(Engine& engine, const DebugOptions& options, const EngineOptions& engine_options);
  ~DebugSession();
  DebugSession(const DebugSession&) = delete;
  DebugSession& operator=(const DebugSession&) = delete;

  // After Run(): prints the profile table, writes the profile JSON and adds
  // the bytes TCP clients sent to the serial log (and to `result`).
  void Report(RunResult& result);

 private:
  class SerialTcp;
  class SerialReplay;
  class Gdb;

  Engine& engine_;
  std::filesystem::path out_base_;  // <out>/<stem>; empty: no files
  std::unique_ptr<ProfileHook> profiler_;
  std::unique_ptr<SerialTcp> serial_tcp_;
  std::unique_ptr<SerialReplay> serial_replay_;
  std::unique_ptr<Gdb> gdb_;
};

}  // namespace cosim::app
