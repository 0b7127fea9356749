#include "debug_session.h"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <stdexcept>

#include "cosim/bridge/serial_replay.h"
#include "cosim/bridge/serial_tcp_server.h"
#include "cosim/isr_report.h"
#include "cosim/serial_log.h"
#include "profile_hook.h"
#include "serial_input_merge.h"

extern "C" {
#include <simavr/sim_gdb.h>
}

namespace cosim::app {

// --- --serial-tcp ------------------------------------------------------------

class DebugSession::SerialTcp final : public EngineHook {
 public:
  SerialTcp(Engine& engine, const std::string& spec) : server_(MakeServer(engine, spec)) {
    std::fprintf(stderr, "serial: UART0 on tcp %s:%u\n", endpoint_.host.c_str(), unsigned(server_->port()));
  }

  void OnYield(Engine&, Cycles) override { server_->Poll(); }
  void OnFinish(Engine&, RunResult&) override { server_->Close(); }

  bridge::SerialTcpServer& server() noexcept { return *server_; }

 private:
  std::unique_ptr<bridge::SerialTcpServer> MakeServer(Engine& engine, const std::string& spec) {
    try {
      endpoint_ = bridge::ParseEndpoint(spec);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("--serial-tcp ") + e.what());
    }
    bridge::SerialTcpOptions options;
    options.endpoint = endpoint_;
    try {
      return std::make_unique<bridge::SerialTcpServer>(engine.avr(), options);
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument(e.what());  // e.g. the port is in use: the user's to fix
    }
  }

  bridge::Endpoint endpoint_;
  std::unique_ptr<bridge::SerialTcpServer> server_;
};

// --- --serial-replay -----------------------------------------------------------

class DebugSession::SerialReplay final : public EngineHook {
 public:
  SerialReplay(Engine& engine, const std::filesystem::path& log)
      : path_(log), replay_(engine.avr(), bridge::ReadSerialInputLog(log)) {}

  void OnAttach(Engine&) override { replay_.Arm(); }
  void OnMcuReset(Engine&, Cycles) override { replay_.Arm(); }

  const bridge::SerialReplay& replay() const noexcept { return replay_; }
  const std::filesystem::path& path() const noexcept { return path_; }

 private:
  std::filesystem::path path_;
  bridge::SerialReplay replay_;
};

// --- --gdb -------------------------------------------------------------------

class DebugSession::Gdb final : public EngineHook {
 public:
  Gdb(Engine& engine, std::uint16_t port, SerialTcp* serial) : avr_(engine.avr().raw()), serial_(serial) {
    if (port == 0) throw std::invalid_argument("--gdb: port must be 1..65535");
    const std::size_t log_before = engine.avr().log().size();
    avr_->gdb_port = port;
    if (avr_gdb_init(avr_) != 0 || avr_->gdb == nullptr) {
      std::string why = "cannot listen";
      if (engine.avr().log().size() > log_before) why = engine.avr().log().back().text;
      while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
      throw std::invalid_argument("--gdb 127.0.0.1:" + std::to_string(port) + ": " + why);
    }
    std::fprintf(stderr, "gdb: waiting for avr-gdb on 127.0.0.1:%u (avr-gdb %s -ex 'target remote :%u')\n",
                 unsigned(port), engine.scenario().firmware.string().c_str(), unsigned(port));
    std::fprintf(stderr, "gdb: the run executes one instruction at a time (breakpoints), not in batches\n");
  }

  // The CPU stays halted at the reset vector until avr-gdb says continue.
  void OnAttach(Engine&) override { avr_->state = cpu_Stopped; }

  bool OnCpuHalted(Engine&, Cycles) override {
    if (avr_->gdb == nullptr) return false;
    // Serve the debugger (and the TCP serial clients) until it lets the CPU
    // run or step; the cycle counter, and with it the plant, stands still.
    while (avr_->state == cpu_Stopped && avr_->gdb != nullptr) {
      avr_gdb_processor(avr_, kWaitUs);
      if (serial_) serial_->server().PollNow();
    }
    return true;
  }

 private:
  static constexpr int kWaitUs = 20'000;  // wait per look at the socket while halted
  avr_t* avr_;
  SerialTcp* serial_;
};

// --- the session -------------------------------------------------------------

void AddDebugOptions(CLI::App* run, DebugOptions& options) {
  run->add_flag("--profile", options.profile,
                "ISR timing, encoder integrity and the control loop (found from the steady timer ISR or "
                "main-line call that drives it, and why): a table, <out>/<name>.profile.json, "
                "and with --vcd one signal per interrupt vector; slows the run about 3x");
  run->add_option("--profile-loop", options.profile_loop,
                  "with --profile: the control loop is this function (its period and execution time entry -> "
                  "return) or the changes of this variable (ELF symbol, e.g. serialEventRun: each pass of loop())");
  run->add_option("--serial-tcp", options.serial_tcp,
                  "carry UART0 over TCP at [HOST:]PORT (default host 127.0.0.1); use --realtime to type into it");
  run->add_option("--serial-replay", options.serial_replay,
                  "send UART0 the bytes of an earlier run's <name>.serial_tcp.log at their recorded cycles")
      ->check(CLI::ExistingFile);
  run->add_option("--gdb", options.gdb_port, "start simavr's GDB stub on 127.0.0.1:PORT and wait for avr-gdb");
}

DebugSession::DebugSession(Engine& engine, const DebugOptions& options, const EngineOptions& engine_options)
    : engine_(engine) {
  if (!engine_options.out_dir.empty()) out_base_ = engine_options.out_dir / engine_options.file_stem;
  // The profiler first: it sees the boot stretch with interrupts disabled.
  if (options.profile || !options.profile_loop.empty()) {
    profiler_ = std::make_unique<ProfileHook>(engine, options.profile_loop);
    engine.AddHook(profiler_.get());
  }
  if (!options.serial_tcp.empty()) {
    serial_tcp_ = std::make_unique<SerialTcp>(engine, options.serial_tcp);
    engine.AddHook(serial_tcp_.get());
  }
  if (!options.serial_replay.empty()) {
    if (serial_tcp_) throw std::invalid_argument("--serial-replay and --serial-tcp both feed UART0: use one");
    serial_replay_ = std::make_unique<SerialReplay>(engine, options.serial_replay);
    engine.AddHook(serial_replay_.get());
  }
  if (options.gdb_port) {
    gdb_ = std::make_unique<Gdb>(engine, *options.gdb_port, serial_tcp_.get());
    engine.AddHook(gdb_.get());
  }
}

DebugSession::~DebugSession() = default;

void DebugSession::Report(RunResult& result) {
  const std::uint32_t f_cpu_hz = engine_.avr().f_cpu_hz();
  if (serial_tcp_) {
    const auto& input = serial_tcp_->server().input_log();
    const bridge::SerialTcpStats s = serial_tcp_->server().stats();
    std::printf("serial tcp      %" PRIu64 " clients, %" PRIu64 " bytes from them, %" PRIu64 " bytes to them, %" PRIu64
                " dropped (slow client)\n",
                s.clients_accepted, s.bytes_from_clients, s.bytes_to_clients, s.bytes_dropped);
    MergeSerialInput(result, engine_.serial(), input, f_cpu_hz);
    // Every byte with both its cycles: --serial-replay repeats the run from it.
    if (!input.empty() && !out_base_.empty()) {
      const std::filesystem::path log = out_base_.string() + ".serial_tcp.log";
      bridge::WriteSerialInputLog(log, input);
      std::printf("file            %s\n", log.string().c_str());
    }
  }
  if (serial_replay_) {
    const auto& input = serial_replay_->replay().input_log();
    std::printf("serial replay   %zu bytes sent again from %s\n", input.size(),
                serial_replay_->path().string().c_str());
    MergeSerialInput(result, engine_.serial(), input, f_cpu_hz);
  }
  if (profiler_) {
    const IsrReport& report = profiler_->report();
    std::printf("%s", FormatIsrReportTable(report, &engine_.symbols()).c_str());
    if (engine_.symbols().all().empty()) {
      std::printf("encoder check   off: the firmware is a HEX, and its counter is found by ELF symbol\n");
    } else if (!profiler_->has_encoder_counter()) {
      std::printf("encoder check   off: the ELF has no counter symbol '%s'\n",
                  engine_.scenario().recording.encoder_counter_symbol.c_str());
    }
    if (!out_base_.empty()) {
      const std::filesystem::path json = out_base_.string() + ".profile.json";
      WriteIsrReportJson(json, report, &engine_.symbols());
      std::printf("file            %s\n", json.string().c_str());
    }
  }
}

}  // namespace cosim::app
