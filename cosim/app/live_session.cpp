#include "live_session.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "cosim/bridge/serial_replay.h"
#include "cosim/live/live_page.h"
#include "cosim/report_text.h"
#include "serial_input_merge.h"

namespace cosim::app {

namespace {

using Clock = std::chrono::steady_clock;

constexpr std::size_t kTypedBytesMax = 4096;  // typed, not yet in the UART's feeder
constexpr std::size_t kConsoleBytesMax = 64 * 1024;
constexpr double kMinSpeed = 0.01;
constexpr auto kPauseWait = std::chrono::milliseconds(20);
// Frames are built at most this often (the server sends each client at most
// 60 a second; this keeps building them off the simulation's back).
constexpr auto kFrameBuildInterval = std::chrono::milliseconds(8);
constexpr auto kPollInterval = std::chrono::milliseconds(2);

// Frame and hello values: nine digits are finer than the view draws.
constexpr const char* kFrameNumber = "%.9g";

std::string Label(const DisturbStep& d) {
  return "push " + std::string(ForcePointName(d.point)) + " " + JsonNumber(d.force_n, "%g") + " N " +
         JsonNumber(d.duration_s * 1e3, "%g") + " ms";
}

// One word for the push log.
std::string LogLabel(std::string label) {
  std::replace(label.begin(), label.end(), ' ', '_');
  return label.empty() ? "-" : label;
}

constexpr SampleColumn kFrameColumns[] = {kColTime_s,
                                          kColCartPosition_m,
                                          kColTheta_deg,
                                          kColForce_n,
                                          kColDuty,
                                          kColDisturbanceCart_n,
                                          kColDisturbancePendulum_n,
                                          kColHeld};

}  // namespace

std::vector<LiveButton> LiveButtons(const Scenario& scenario) {
  // What a hand does to the rig: a shove at the cart, a flick at the tip.
  std::vector<LiveButton> buttons = {{"push cart", {1.0, 0.1, ForcePoint::kCart}},
                                     {"push tip", {0.1, 0.1, ForcePoint::kPendulumTip}}};
  for (const TimedStep& step : scenario.steps) {
    const auto* d = std::get_if<DisturbStep>(&step.action);
    if (d == nullptr) continue;
    const bool known = std::any_of(buttons.begin(), buttons.end(), [&](const LiveButton& b) {
      return b.push.force_n == d->force_n && b.push.duration_s == d->duration_s && b.push.point == d->point;
    });
    if (!known) buttons.push_back({Label(*d), *d});
  }
  return buttons;
}

namespace {

live::LiveServerOptions ServerOptions(const std::string& spec) {
  live::LiveServerOptions options;
  try {
    options.endpoint = bridge::ParseEndpoint(spec);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--live ") + e.what());
  }
  return options;
}

}  // namespace

LiveView::LiveView(const Scenario& scenario, const std::string& spec, double speed, bool paused, RecordingSink* inner,
                   std::function<int()> stop_requested)
    : scenario_(scenario),
      inner_(inner),
      stop_requested_(std::move(stop_requested)),
      buttons_(LiveButtons(scenario)),
      paused_(paused),
      speed_(speed) {
  try {
    server_ = std::make_unique<live::LiveServer>(ServerOptions(spec), std::string(live::LivePage()));
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());  // e.g. the port is in use: the user's to fix
  }
  const bridge::Endpoint endpoint = bridge::ParseEndpoint(spec);
  std::fprintf(
      stderr, "live: http://%s:%u/%s\n",
      endpoint.host.find(':') != std::string::npos ? ("[" + endpoint.host + "]").c_str() : endpoint.host.c_str(),
      unsigned(server_->port()), paused ? " (paused: press resume there to start)" : "");
  frame_.assign(std::size(kFrameColumns), 0.0);
}

LiveView::~LiveView() = default;

void LiveView::Attach(Engine& engine) {
  f_cpu_hz_ = engine.avr().f_cpu_hz();
  feeder_ = std::make_unique<bridge::UartFeeder>(engine.avr(), '0', kTypedBytesMax);
  const auto& params = engine.plant().params();
  std::string hello = "{\"type\":\"hello\",\"mode\":\"live\",\"scenario\":" + live::JsonString(scenario_.name) +
                      ",\"duration_s\":" + JsonNumber(scenario_.duration_s, kFrameNumber) +
                      ",\"track_min_m\":" + JsonNumber(params.track.min_cart_pos_m, kFrameNumber) +
                      ",\"track_max_m\":" + JsonNumber(params.track.max_cart_pos_m, kFrameNumber) +
                      ",\"pole_length_m\":" + JsonNumber(params.cart_pendulum.pole_length_m, kFrameNumber) +
                      ",\"speed\":" + JsonNumber(speed_, kFrameNumber) + ",\"paused\":" + (paused_ ? "true" : "false") + ",\"buttons\":[";
  for (std::size_t i = 0; i < buttons_.size(); ++i) {
    const LiveButton& b = buttons_[i];
    hello += std::string(i ? "," : "") + "{\"label\":" + live::JsonString(b.label) +
             ",\"force_n\":" + JsonNumber(b.push.force_n, kFrameNumber) + ",\"duration_s\":" + JsonNumber(b.push.duration_s, kFrameNumber) +
             ",\"point\":\"" + std::string(ForcePointName(b.push.point)) + "\"}";
  }
  hello += "]}";
  server_->SetGreeting({std::move(hello)});
  engine.AddHook(this);
}

void LiveView::OnSample(const Sample& sample) {
  if (inner_ != nullptr) inner_->OnSample(sample);
  for (std::size_t i = 0; i < std::size(kFrameColumns); ++i) frame_[i] = sample[kFrameColumns[i]];
  have_frame_ = true;
}

void LiveView::OnSerialFromFirmware(const SerialByte& byte) {
  if (inner_ != nullptr) inner_->OnSerialFromFirmware(byte);
  if (console_.size() >= kConsoleBytesMax) console_.erase(0, console_.size() / 2);
  console_ += static_cast<char>(byte.value);
}

void LiveView::OnEndStopHit(const EndStopHit& hit) {
  if (inner_ != nullptr) inner_->OnEndStopHit(hit);
}

void LiveView::OnSaturationSpan(const SaturationSpan& span) {
  if (inner_ != nullptr) inner_->OnSaturationSpan(span);
}

void LiveView::SendState() {
  server_->Broadcast(std::string("{\"type\":\"state\",\"paused\":") + (paused_ ? "true" : "false") +
                     ",\"speed\":" + JsonNumber(speed_, kFrameNumber) + "}");
}

void LiveView::Handle(Engine& engine, const std::string& message) {
  const auto space = message.find(' ');
  const std::string verb = message.substr(0, space);
  const std::string rest = space == std::string::npos ? std::string() : message.substr(space + 1);
  if (verb == "serial") {
    const std::size_t room = kTypedBytesMax - std::min(kTypedBytesMax, typed_.size());
    typed_ += rest.substr(0, room);
  } else if (verb == "push") {
    char* end = nullptr;
    const unsigned long index = std::strtoul(rest.c_str(), &end, 10);
    if (rest.empty() || *end != '\0' || index >= buttons_.size()) return;
    const LiveButton& button = buttons_[index];
    const Cycles at = engine.EarliestInjectable();
    engine.InjectDisturbance(button.push, at);
    pushes_.push_back({at, button.push, LogLabel(button.label)});
    server_->Broadcast("{\"type\":\"push\",\"label\":" + live::JsonString(button.label) + ",\"t\":" +
                       JsonNumber(ToSeconds(at, f_cpu_hz_), "%.9f") + ",\"cycle\":" + std::to_string(at.count) + "}");
  } else if (verb == "pause" || verb == "resume") {
    paused_ = verb == "pause";
    pace_started_ = false;
    SendState();
  } else if (verb == "speed") {
    char* end = nullptr;
    const double value = std::strtod(rest.c_str(), &end);
    if (rest.empty() || *end != '\0' || !(value >= 0.0) || !std::isfinite(value)) return;
    speed_ = value == 0.0 ? 0.0 : std::max(value, kMinSpeed);
    pace_started_ = false;
    SendState();
  }
}

void LiveView::OnYield(Engine& engine, Cycles now) {
  // Flat out the engine yields thousands of times a wall second; a page
  // cannot tell 2 ms from less.
  const auto polled = Clock::now();
  if (speed_ <= 0.0 && !paused_ && polled - last_poll_ < kPollInterval) return;
  last_poll_ = polled;
  server_->Poll();
  for (const std::string& m : server_->TakeMessages()) Handle(engine, m);
  if (paused_ && have_frame_) server_->PublishFrame(FrameJson());  // where time stands, not a frame ago
  while (paused_ && !(stop_requested_ && stop_requested_())) {
    server_->RunFor(kPauseWait);
    for (const std::string& m : server_->TakeMessages()) Handle(engine, m);
  }
  // Typed bytes arrive now, at this simulated cycle (as --serial-tcp's do).
  std::size_t fed = 0;
  while (fed < typed_.size() && feeder_->Push(static_cast<std::uint8_t>(typed_[fed]), 0)) ++fed;
  typed_.erase(0, fed);
  if (!console_.empty()) {
    server_->PublishConsole(console_);
    console_.clear();
  }
  const auto wall = Clock::now();
  if (have_frame_ && wall - last_frame_built_ >= kFrameBuildInterval && server_->stats().clients_connected > 0) {
    last_frame_built_ = wall;
    server_->PublishFrame(FrameJson());
  }
  Pace(engine, now);
}

std::string LiveView::FrameJson() const {
  static constexpr const char* kNames[] = {"t", "x", "theta", "force", "duty", "dist_cart", "dist_pendulum", "held"};
  std::string json = "{\"type\":\"frame\"";
  for (std::size_t i = 0; i < std::size(kNames); ++i)
    json += std::string(",\"") + kNames[i] + "\":" + JsonNumber(frame_[i], kFrameNumber);
  json += "}";
  return json;
}

void LiveView::Pace(Engine& engine, Cycles now) {
  if (speed_ <= 0.0) return;
  const double sim_s = ToSeconds(now, f_cpu_hz_);
  if (!pace_started_) {
    pace_started_ = true;
    pace_wall_ = Clock::now();
    pace_sim_s_ = sim_s;
    return;
  }
  const auto due = pace_wall_ + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>((sim_s - pace_sim_s_) / speed_));
  while (pace_started_ && !paused_ && Clock::now() < due && !(stop_requested_ && stop_requested_())) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(due - Clock::now());
    server_->RunFor(std::clamp(left, std::chrono::milliseconds(0), std::chrono::milliseconds(20)));
    for (const std::string& m : server_->TakeMessages()) Handle(engine, m);
  }
}

void LiveView::OnFinish(Engine&, RunResult& result) {
  if (have_frame_) server_->PublishFrame(FrameJson());
  if (!console_.empty()) server_->PublishConsole(console_);
  console_.clear();
  server_->Broadcast("{\"type\":\"end\",\"outcome\":" + live::JsonString(OutcomeName(result.outcome)) +
                     ",\"t\":" + JsonNumber(result.simulated_s, kFrameNumber) + "}");
  server_->Close();
}

void LiveView::Report(Engine& engine, RunResult& result, const std::filesystem::path& out_base) {
  const live::LiveServerStats s = server_->stats();
  std::printf("live            %" PRIu64 " page loads, %" PRIu64 " views, %" PRIu64 " frames sent (%" PRIu64
              " replaced by newer ones before sent), %zu bytes typed, %zu pushes\n",
              s.http_requests - s.clients_accepted, s.clients_accepted, s.frames_sent, s.frames_skipped,
              feeder_ ? feeder_->log().size() : std::size_t{0}, pushes_.size());
  if (!feeder_) return;
  const auto& input = feeder_->log();
  MergeSerialInput(result, engine.serial(), input, engine.avr().f_cpu_hz());
  if (out_base.empty()) return;
  if (!input.empty()) {
    const std::filesystem::path log = out_base.string() + ".serial_tcp.log";
    bridge::WriteSerialInputLog(log, input);
    std::printf("file            %s (--serial-replay)\n", log.string().c_str());
  }
  if (!pushes_.empty()) {
    const std::filesystem::path log = out_base.string() + ".pushes.log";
    live::WritePushLog(log, pushes_);
    std::printf("file            %s (--push-replay)\n", log.string().c_str());
  }
}

PushReplay::PushReplay(const std::filesystem::path& log) : records_(live::ReadPushLog(log)) {}

void PushReplay::OnAttach(Engine& engine) {
  for (const live::PushRecord& r : records_) engine.InjectDisturbance(r.push, r.at);
}

}  // namespace cosim::app
