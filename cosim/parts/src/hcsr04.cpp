#include "cosim/hcsr04.h"

#include <cstdint>

extern "C" {
#include <simavr/avr_ioport.h>
#include <simavr/sim_cycle_timers.h>
}

namespace cosim {

Hcsr04::Hcsr04(Avr& avr, InputPins& pins, SonarEchoSource& source, const Hcsr04Config& config)
    : avr_(avr.raw()), f_cpu_hz_(double(avr.f_cpu_hz())), pins_(pins), source_(source), config_(config) {
  SetTiming(config.min_trigger_s, config.min_cycle_s, config.lockout_s);
}

void Hcsr04::SetTiming(double min_trigger_s, double min_cycle_s, double lockout_s) {
  config_.min_trigger_s = min_trigger_s;
  config_.min_cycle_s = min_cycle_s;
  config_.lockout_s = lockout_s;
  min_trigger_cycles_ = FromSeconds(min_trigger_s, f_cpu_hz_).count;
  min_cycle_cycles_ = FromSeconds(min_cycle_s, f_cpu_hz_).count;
  lockout_cycles_ = FromSeconds(lockout_s, f_cpu_hz_).count;
}

Hcsr04::~Hcsr04() {
  avr_cycle_timer_cancel(avr_, &Hcsr04::OnTimer, this);
  if (trig_irq_ != nullptr) avr_irq_unregister_notify(trig_irq_, &Hcsr04::OnTrig, this);
}

void Hcsr04::Attach() {
  echo_ = pins_.Claim(config_.echo, false);
  trig_irq_ = avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ(config_.trig.port), config_.trig.bit);
  avr_irq_register_notify(trig_irq_, &Hcsr04::OnTrig, this);
}

void Hcsr04::OnTrig(avr_irq_t*, std::uint32_t value, void* self) noexcept {
  auto* sonar = static_cast<Hcsr04*>(self);
  const bool high = value != 0;
  if (high == sonar->trig_high_) return;
  sonar->trig_high_ = high;
  const Cycles now{sonar->avr_->cycle};
  if (high) {
    sonar->trig_rise_ = now;
    return;
  }
  if ((now - sonar->trig_rise_).count < sonar->min_trigger_cycles_) return;  // too short: not a trigger
  // Since the last answered trigger; none before the first.
  const std::uint64_t since = sonar->last_answered_ ? (now - *sonar->last_answered_).count : UINT64_MAX;
  if (sonar->last_answered_ && (!sonar->shortest_interval_ || since < sonar->shortest_interval_->count)) {
    sonar->shortest_interval_ = Cycles{since};
  }
  if (since < sonar->min_cycle_cycles_) ++sonar->early_triggers_;
  if (sonar->phase_ != Phase::kIdle) {
    ++sonar->ignored_triggers_;
    return;
  }
  if (since < sonar->lockout_cycles_) {
    ++sonar->lockout_ignored_triggers_;
    return;
  }
  sonar->last_answered_ = now;
  const EchoTiming echo = sonar->source_.Ping(now);
  sonar->pending_width_ = Cycles{echo.width.count > 0 ? echo.width.count : 1};
  sonar->phase_ = Phase::kBurst;
  sonar->Arm(now + echo.delay);
}

void Hcsr04::Arm(Cycles when) noexcept {
  next_event_ = when;
  const avr_cycle_count_t now = avr_->cycle;
  avr_cycle_timer_register(avr_, when.count > now ? when.count - now : 0, &Hcsr04::OnTimer, this);
}

avr_cycle_count_t Hcsr04::OnTimer(avr_t*, avr_cycle_count_t when, void* self) noexcept {
  auto* sonar = static_cast<Hcsr04*>(self);
  if (sonar->phase_ == Phase::kBurst) {
    sonar->last_width_ = sonar->pending_width_;
    sonar->pins_.Drive(sonar->echo_, true);
    sonar->phase_ = Phase::kEcho;
    sonar->next_event_ = Cycles{when} + sonar->pending_width_;
    return sonar->next_event_.count;
  }
  if (sonar->phase_ == Phase::kEcho) {
    sonar->pins_.Drive(sonar->echo_, false);
    ++sonar->measurements_;
  }
  sonar->phase_ = Phase::kIdle;
  return 0;
}

void Hcsr04::RearmAfterReset() noexcept {
  if (phase_ != Phase::kIdle) Arm(next_event_);
}

}  // namespace cosim
