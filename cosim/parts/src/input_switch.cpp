#include "cosim/input_switch.h"

#include <algorithm>
#include <stdexcept>
#include <string>

extern "C" {
#include <simavr/sim_cycle_timers.h>
}

namespace cosim {
namespace {

// plant::Rng streams 1, 2 are the encoder's and sonar's (engine.cpp); the
// switches take 0x5000 + Arduino pin.
constexpr std::uint64_t kSwitchStreamBase = 0x5000;

}  // namespace

InputSwitches::InputSwitches(Avr& avr, InputPins& pins, const Wiring& wiring, const std::vector<TimedStep>& steps,
                             std::uint64_t seed)
    : avr_(avr), pins_(pins) {
  const std::pair<const char*, const PinRef*> wired[] = {
      {"encoder_a", &wiring.encoder_a},  {"encoder_b", &wiring.encoder_b}, {"motor_ena", &wiring.motor_ena},
      {"motor_in1", &wiring.motor_in1},  {"motor_in2", &wiring.motor_in2}, {"sonar_trig", &wiring.sonar_trig},
      {"sonar_echo", &wiring.sonar_echo}};
  std::map<int, const TimedStep*> first;
  for (const TimedStep& step : steps) {
    const auto* press = std::get_if<PinStep>(&step.action);
    if (press == nullptr) continue;
    for (const auto& [name, pin] : wired) {
      if (pin->arduino_pin == press->pin.arduino_pin && !(pin == &wiring.motor_ena && wiring.ena_jumpered)) {
        throw std::invalid_argument("pin step (scenario line " + std::to_string(step.source_line) + "): pin " +
                                    std::to_string(press->pin.arduino_pin) + " is wired to the rig (" + name + ")");
      }
    }
    auto [it, inserted] = first.emplace(press->pin.arduino_pin, &step);
    if (!inserted && std::get<PinStep>(it->second->action).level != press->level) {
      throw std::invalid_argument("pin step (scenario line " + std::to_string(step.source_line) + "): pin " +
                                  std::to_string(press->pin.arduino_pin) + " is pressed " +
                                  (press->level ? "high" : "low") + " here but " + (press->level ? "low" : "high") +
                                  " at line " + std::to_string(it->second->source_line) +
                                  " (one switch has one pressed level)");
    }
  }
  for (const auto& [arduino_pin, step] : first) {
    const PinStep& press = std::get<PinStep>(step->action);
    DrivenPin driven;
    try {
      driven = pins_.Claim(press.pin, !press.level);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("pin step (scenario line " + std::to_string(step->source_line) + "): " + e.what());
    }
    switches_.emplace(arduino_pin,
                      Switch{driven, !press.level, plant::Rng(seed, kSwitchStreamBase + std::uint64_t(arduino_pin))});
  }
}

InputSwitches::~InputSwitches() { avr_cycle_timer_cancel(avr_.raw(), &InputSwitches::OnTimer, this); }

void InputSwitches::Press(const PinStep& step, Cycles now) {
  Switch& sw = switches_.at(step.pin.arduino_pin);
  const double f_cpu_hz = avr_.f_cpu_hz();
  Schedule(sw, now, !sw.idle_level, step.bounce_s);
  if (step.duration_s > 0.0) Schedule(sw, now + FromSeconds(step.duration_s, f_cpu_hz), sw.idle_level, step.bounce_s);
  Arm();
}

void InputSwitches::Schedule(Switch& sw, Cycles at, bool level, double bounce_s) {
  // A later change supersedes whatever this switch still had pending after it
  // (a new press before the last release ended).
  for (auto it = changes_.lower_bound(at.count); it != changes_.end();) {
    it = it->second.first == &sw ? changes_.erase(it) : std::next(it);
  }
  changes_.emplace(at.count, std::pair{&sw, level});
  if (!(bounce_s > 0.0)) return;
  const double f_cpu_hz = avr_.f_cpu_hz();
  const int flips = 2 * (1 + int(sw.rng.NextU32() % 4));
  std::vector<std::uint64_t> times;
  for (int i = 0; i < flips; ++i) {
    times.push_back(at.count + 1 + std::uint64_t(sw.rng.Uniform01() * bounce_s * f_cpu_hz));
  }
  std::sort(times.begin(), times.end());
  bool bounced = level;
  for (std::uint64_t t : times) {
    bounced = !bounced;
    changes_.emplace(t, std::pair{&sw, bounced});
  }
}

void InputSwitches::Arm() noexcept {
  avr_t* avr = avr_.raw();
  avr_cycle_timer_cancel(avr, &InputSwitches::OnTimer, this);
  if (changes_.empty()) return;
  const std::uint64_t next = changes_.begin()->first;
  avr_cycle_timer_register(avr, next > avr->cycle ? next - avr->cycle : 0, &InputSwitches::OnTimer, this);
}

avr_cycle_count_t InputSwitches::OnTimer(avr_t*, avr_cycle_count_t when, void* param) noexcept {
  auto* self = static_cast<InputSwitches*>(param);
  while (!self->changes_.empty() && self->changes_.begin()->first <= when) {
    const auto [sw, level] = self->changes_.begin()->second;
    self->changes_.erase(self->changes_.begin());
    if (self->pins_.level(sw->pin) != level) {
      self->pins_.Drive(sw->pin, level);
      ++self->changes_driven_;
    }
  }
  return self->changes_.empty() ? 0 : self->changes_.begin()->first;  // > when: simavr reschedules
}

void InputSwitches::RearmAfterReset() noexcept { Arm(); }

}  // namespace cosim
