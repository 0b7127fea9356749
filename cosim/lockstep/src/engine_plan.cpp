// The engine's side of the plant's schedule (plant_schedule.h): a wake's cut
// and plan, the hits a final plan made, the encoder edges it makes, the
// sonar's echo from the state at the trigger.
#include "cosim/engine.h"

#include <algorithm>

#include "cosim/instruction_batch.h"
#include "engine_units.h"
#include "plant/sonar_mount.h"

namespace cosim {

using engine_units::SecondsToCycles;

namespace {

// The slowest arrival at an end stop that counts as a hit [m/s].
constexpr double kEndStopHitSpeed_m_per_s = 0.01;

}  // namespace

void Engine::CutPlan(Cycles at) {
  if (schedule_->CutAt(at)) {
    ++result_.plan_cuts;
    encoder_->DropAfter(at);
  }
  // The plan is final up to here: its hits stay. A cart the motor presses
  // against a stop touches it again and again at a fraction of a mm/s: those
  // touches are it resting there, not hits.
  for (const plant::EndStopEvent& event : schedule_->plant().end_stop_events()) {
    if (event.impact_speed_m_per_s < kEndStopHitSpeed_m_per_s) continue;
    const EndStopHit hit{ToSeconds(schedule_->start(), f_cpu_hz_) + event.t_s, event.stop == plant::EndStop::kMax,
                         event.impact_speed_m_per_s};
    result_.end_stops.Add(hit, options_.keep_samples);
    if (options_.sink != nullptr) options_.sink->OnEndStopHit(hit);
  }
}

void Engine::Plan(Cycles now) {
  Cycles limit = std::min({sequencer_->next_due(), NextEffectEnd(), end_});
  if (!injected_.empty()) limit = std::min(limit, injected_.front().first);
  const Cycles horizon = schedule_->Horizon(now, motor_->PredictedEdge(), limit);
  schedule_->Plan(now, horizon, last_bridge_, motor_->Held());
  QueueEncoderEdges(now);
  // A pin that changed after `now` but before this wake ran (OnBridgeChange).
  next_wake_ = changed_quantum_end_ > now ? std::min(horizon, changed_quantum_end_) : horizon;
}

void Engine::QueueEncoderEdges(Cycles step_start) {
  if (!scenario_.wiring.rig_attached) return;
  encoder_model_->CountChangesInStep(schedule_->plant().last_step(), edges_);
  for (const plant::EncoderEdge& e : edges_) {
    const Cycles when = step_start + Cycles{SecondsToCycles(e.t_s, f_cpu_hz_)};
    encoder_->QueueCount(when, std::int64_t(e.count) + count_offset_);
  }
}

EchoTiming Engine::Ping(Cycles trigger_fall) noexcept {
  const auto& p = sensor_params_.sonar;
  plant::Echo echo{p.echo_delay_s, p.no_echo_width_s, false};
  try {
    const plant::State s = schedule_->StateAt(trigger_fall);
    echo = sonar_model_->Measure(plant::DistanceToCart_m(plant_params_.sonar, s.cart_pos_m));
  } catch (...) {
    if (!error_) error_ = std::current_exception();
    stop_ = yield_ = true;
    EndBatch(avr_->raw());
  }
  // A dropout fault silences the echo; the noise stream still advances, so
  // the rest of the run sees the same numbers as without the fault.
  if (sonar_dropout_) echo = {p.echo_delay_s, p.no_echo_width_s, false};
  return {Cycles{SecondsToCycles(echo.delay_s, f_cpu_hz_)}, Cycles{SecondsToCycles(echo.width_s, f_cpu_hz_)}};
}

}  // namespace cosim
