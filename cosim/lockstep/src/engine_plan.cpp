// The plant's schedule: a plan ahead of the firmware, cut (and the plant
// rewound) at the first bridge change inside it; the encoder edges it makes;
// the state at a cycle, which the sonar's echo reads.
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

Cycles Engine::CeilToQuantum(Cycles c) const noexcept {
  const std::uint64_t q = quantum_.count;
  if (c.count > ~std::uint64_t{0} - q) return Cycles{~std::uint64_t{0} / q * q};
  return Cycles{(c.count + q - 1) / q * q};
}

void Engine::CutPlan(Cycles at) {
  if (at < plan_end_) {
    ++result_.plan_cuts;
    const std::uint64_t lasted = (at - step_start_).count / quantum_.count;
    plan_quanta_ = std::max<std::uint64_t>(1, std::min(plan_quanta_, lasted));
    plant_->RewindTo(double((at - step_start_).count) / double(f_cpu_hz_));
    encoder_->DropAfter(at);
  } else {
    plan_quanta_ = std::min<std::uint64_t>(options_.plan_ahead_quanta, 2 * plan_quanta_);
  }
  // The plan is final up to here: its hits stay. A cart the motor presses
  // against a stop touches it again and again at a fraction of a mm/s: those
  // touches are it resting there, not hits.
  for (const plant::EndStopEvent& event : plant_->end_stop_events()) {
    if (event.impact_speed_m_per_s < kEndStopHitSpeed_m_per_s) continue;
    const EndStopHit hit{ToSeconds(step_start_, f_cpu_hz_) + event.t_s, event.stop == plant::EndStop::kMax,
                         event.impact_speed_m_per_s};
    result_.end_stops.Add(hit, options_.keep_samples);
    if (options_.sink != nullptr) options_.sink->OnEndStopHit(hit);
  }
}

void Engine::Plan(Cycles now) {
  Cycles horizon = now + Cycles{plan_quanta_ * quantum_.count};
  if (const std::optional<Cycles> edge = motor_->PredictedEdge()) {
    // End with the quantum the next edge is expected in: its wake then finds
    // the edge measured, and nothing planned past it is thrown away. An edge
    // late by up to two quanta is waited for a quantum at a time.
    const Cycles edge_quantum_end = CeilToQuantum(*edge + Cycles{1});
    const Cycles full = now + Cycles{options_.plan_ahead_quanta * quantum_.count};
    if (edge_quantum_end > now) {
      horizon = std::min(full, edge_quantum_end);
    } else if ((now - edge_quantum_end).count < 2 * quantum_.count) {
      horizon = now + quantum_;
    }
  }
  horizon = std::min(horizon, CeilToQuantum(sequencer_->next_due()));
  if (!injected_.empty()) horizon = std::min(horizon, injected_.front().first);
  horizon = std::min(horizon, CeilToQuantum(NextEffectEnd()));
  horizon = std::min(horizon, CeilToQuantum(end_));
  // Half the plant's trace for sub-steps, the rest for splits at end-stop impacts.
  const double max_plan_s = double(plant::StepTrace::kMaxPieces / 2) * plant_->substep_s();
  const std::uint64_t max_plan_quanta = std::uint64_t(max_plan_s / quantum_s_);
  horizon = std::min(horizon, now + Cycles{max_plan_quanta * quantum_.count});
  horizon = std::max(horizon, now + quantum_);

  const auto input = [](const BridgeQuantum& b) { return ToPlantInput(b); };
  const BridgeQuantum held = motor_->Held();
  const double span_s = double((horizon - now).count) / double(f_cpu_hz_);
  if (last_bridge_ == held || horizon == now + quantum_) {
    plant_->Advance(span_s, input(last_bridge_));
  } else {
    plant_->Advance(quantum_s_, input(last_bridge_));
    plant_->Continue(span_s - quantum_s_, input(held));
  }
  step_start_ = now;
  plan_end_ = horizon;
  farthest_plan_end_ = std::max(farthest_plan_end_, horizon);
  QueueEncoderEdges(now);

  // A pin that changed after `now` but before this wake ran (OnBridgeChange).
  next_wake_ = changed_quantum_end_ > now ? std::min(horizon, changed_quantum_end_) : horizon;
}

void Engine::QueueEncoderEdges(Cycles step_start) {
  if (!scenario_.wiring.rig_attached) return;
  encoder_model_->CountChangesInStep(plant_->last_step(), edges_);
  for (const plant::EncoderEdge& e : edges_) {
    const Cycles when = step_start + Cycles{SecondsToCycles(e.t_s, f_cpu_hz_)};
    encoder_->QueueCount(when, std::int64_t(e.count) + count_offset_);
  }
}

double Engine::PlanSeconds(Cycles cycle) const noexcept {
  return double((cycle - step_start_).count) / double(f_cpu_hz_);
}

plant::State Engine::StateAtCycle(Cycles cycle) const noexcept {
  const Cycles end = plan_end_;
  const Cycles c = cycle < step_start_ ? step_start_ : (cycle > end ? end : cycle);
  return plant_->StateAt(double((c - step_start_).count) / double(f_cpu_hz_));
}

EchoTiming Engine::Ping(Cycles trigger_fall) noexcept {
  const auto& p = sensor_params_.sonar;
  plant::Echo echo{p.echo_delay_s, p.no_echo_width_s, false};
  try {
    const plant::State s = StateAtCycle(trigger_fall);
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
