#pragma once
// `cosim run S.yaml --live [[HOST:]PORT]`: the run drawn in a browser (the
// page and server are cosim/live). Rides along with the engine as a hook
// (polled at its yields, about every simulated millisecond) and as the
// run's recording sink (it forwards every sample and byte to the verdict and
// keeps the newest sample for the next frame).
//
// What the page does to the run goes in as a person's would, logged so a
// replay repeats it: a typed line enters UART0 at its byte time through the
// same feeder as --serial-tcp (<stem>.serial_tcp.log, --serial-replay); a
// push button becomes a disturbance at the first quantum boundary no plan
// has reached (Engine::InjectDisturbance; <stem>.pushes.log, --push-replay).
// Pause and speed only change wall-clock pacing, never the outputs.
// With no browser connected the run is the same, byte for byte.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cosim/bridge/uart_feeder.h"
#include "cosim/engine.h"
#include "cosim/live/live_server.h"
#include "cosim/live/push_log.h"
#include "cosim/recording_sink.h"

namespace cosim::app {

struct LiveButton {
  std::string label;
  DisturbStep push;
};
// "push cart" and "push tip", then one per distinct `disturb` step of the scenario.
std::vector<LiveButton> LiveButtons(const Scenario& scenario);

class LiveView final : public EngineHook, public RecordingSink {
 public:
  // Binds at once (prints the address on stderr). `spec` is "[HOST:]PORT";
  // `speed` the starting pace (simulated s per wall s; 0: as fast as it goes);
  // `paused`: the run waits at its first yield until a page says resume.
  // Throws std::invalid_argument with a one-line message (bad spec, port in use).
  LiveView(const Scenario& scenario, const std::string& spec, double speed, bool paused, RecordingSink* inner,
           std::function<int()> stop_requested);
  ~LiveView() override;

  // Before Engine::Run(): the UART feeder, and the hook.
  void Attach(Engine& engine);
  // After Run(): the logs of what the pages did, the typed bytes merged into
  // the serial log, a summary line.
  void Report(Engine& engine, RunResult& result, const std::filesystem::path& out_base);

  // EngineHook
  void OnYield(Engine& engine, Cycles now) override;
  void OnFinish(Engine& engine, RunResult& result) override;
  // RecordingSink
  void OnSample(const Sample& sample) override;
  void OnSerialFromFirmware(const SerialByte& byte) override;
  void OnEndStopHit(const EndStopHit& hit) override;
  void OnSaturationSpan(const SaturationSpan& span) override;

 private:
  void Handle(Engine& engine, const std::string& message);
  void Pace(Engine& engine, Cycles now);
  void SendState();
  std::string FrameJson() const;

  const Scenario& scenario_;
  RecordingSink* inner_;
  std::function<int()> stop_requested_;
  std::vector<LiveButton> buttons_;
  std::unique_ptr<live::LiveServer> server_;
  std::unique_ptr<bridge::UartFeeder> feeder_;
  std::string typed_;    // bytes typed but not yet taken by the feeder (bounded)
  std::string console_;  // firmware output since the last yield (bounded)
  std::vector<live::PushRecord> pushes_;
  std::vector<double> frame_;  // the newest sample's columns the page draws
  bool have_frame_ = false;
  std::chrono::steady_clock::time_point last_frame_built_{};
  std::chrono::steady_clock::time_point last_poll_{};
  bool paused_ = false;
  double speed_ = 0.0;
  std::uint32_t f_cpu_hz_ = kMegaCpuHz;
  // Pacing: simulated time `pace_sim_s_` was at wall time `pace_wall_`.
  std::chrono::steady_clock::time_point pace_wall_;
  double pace_sim_s_ = 0.0;
  bool pace_started_ = false;
};

// --push-replay LOG: an earlier live run's pushes at their cycles.
class PushReplay final : public EngineHook {
 public:
  explicit PushReplay(const std::filesystem::path& log);
  void OnAttach(Engine& engine) override;
  std::size_t size() const noexcept { return records_.size(); }

 private:
  std::vector<live::PushRecord> records_;
};

}  // namespace cosim::app
