// Samples: the plant's columns at a cycle (instant, and means and extremes
// over the period), the firmware's variables, the encoder counter check,
// the bridge's full-drive spans.
#include "cosim/engine.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cosim/csv_recorder.h"
#include "engine_units.h"

namespace cosim {

using engine_units::WrapAngle;

void Engine::FeedSaturation(Cycles upto) {
  const Cycles from = std::max(step_start_, saturation_fed_);
  if (upto <= from) return;
  const double base_s = ToSeconds(step_start_, f_cpu_hz_);
  plant_->ForEachDuty(PlanSeconds(from), PlanSeconds(upto), [&](double a_s, double b_s, double duty) {
    const int direction = duty == 1.0 ? 1 : (duty == -1.0 ? -1 : 0);
    EmitSaturation(saturation_.Feed(base_s + a_s, base_s + b_s, direction));
  });
  saturation_fed_ = upto;
}

void Engine::EmitSaturation(const std::optional<SaturationSpan>& span) {
  if (!span) return;
  if (options_.keep_samples) result_.saturation_spans.push_back(*span);
  if (options_.sink != nullptr) options_.sink->OnSaturationSpan(*span);
}

void Engine::FoldWindow(Cycles now) {
  if (!have_sample_) return;
  const Cycles from = std::max(step_start_, last_sample_.cycle);
  if (now > from) plant_->ForceRangeOfPieces(PlanSeconds(from), PlanSeconds(now), window_lo_n_, window_hi_n_);
}

void Engine::FillPlantColumns(Sample& sample, Cycles now, bool period) {
  const plant::Observation o = plant_->ObserveAt(PlanSeconds(now));
  const plant::State& s = o.state;
  const plant::Actuation& a = o.actuation;
  const plant::Disturbance& d = plant_->disturbance();
  sample.cycle = now;
  sample[kColTime_s] = ToSeconds(now, f_cpu_hz_);
  sample[kColCartPosition_m] = s.cart_pos_m;
  sample[kColCartVelocity_m_per_s] = s.cart_vel_m_per_s;
  sample[kColTheta_deg] = WrapAngle(s.theta_rad) * kRadToDeg;
  sample[kColThetaRate_deg_per_s] = s.theta_dot_rad_per_s * kRadToDeg;
  sample[kColForce_n] = a.force_n;
  sample[kColBridge_v] = a.terminal_v;
  sample[kColMotorCurrent_a] = a.current_a;
  sample[kColDutyNow] = a.duty;
  plant::Actuation mean = a;
  double abs_force_mean_n = std::fabs(a.force_n);
  double lo_n = a.force_n, hi_n = a.force_n;
  if (period && have_sample_ && now > last_sample_.cycle) {
    mean =
        plant::MeanOver(last_integral_, o.integral, ToSeconds(now - last_sample_.cycle, f_cpu_hz_), abs_force_mean_n);
    const Cycles from = std::max(step_start_, last_sample_.cycle);
    plant_->ForceRangeOfPieces(PlanSeconds(from), PlanSeconds(now), window_lo_n_, window_hi_n_);
    // The stages estimate the force inside a sub-step; the true extremes
    // bound the mean, so the mean widens them where the estimate fell short.
    lo_n = std::min({lo_n, window_lo_n_, last_sample_[kColForce_n], mean.force_n});
    hi_n = std::max({hi_n, window_hi_n_, last_sample_[kColForce_n], mean.force_n});
  }
  if (period) last_integral_ = o.integral;
  sample[kColForceMean_n] = mean.force_n;
  sample[kColForceAbsMean_n] = abs_force_mean_n;
  sample[kColForceMin_n] = lo_n;
  sample[kColForceMax_n] = hi_n;
  sample[kColBridgeMean_v] = mean.terminal_v;
  sample[kColMotorCurrentMean_a] = mean.current_a;
  sample[kColDuty] = mean.duty;
  sample[kColEncoderCountSent] = double(encoder_->count_sent());
  sample[kColEncoderEdgesSent] = double(encoder_->edges_sent());
  sample[kColEchoWidth_us] = ToSeconds(sonar_->last_echo_width(), f_cpu_hz_) * 1e6;
  sample[kColDisturbanceCart_n] = d.cart_force_n;
  sample[kColDisturbancePendulum_n] = d.pendulum_force_n;
  sample[kColHeld] = hand_.holding() ? 1.0 : 0.0;
  sample.firmware_count = int(firmware_vars_.size());
  for (std::size_t i = 0; i < firmware_vars_.size(); ++i) {
    sample.firmware[i] = avr_->Read(firmware_vars_[i]).value_or(0.0);
  }
}

// The firmware's counter against the count sent, once no edge is in flight.
void Engine::CheckEncoderCounter(const Sample& sample, Cycles now) {
  if (!counter_check_) return;
  const bool settled =
      encoder_->edges_sent() == 0 || (now - encoder_->last_edge()).count >= options_.encoder_settle_cycles;
  const auto firmware = std::int64_t(sample.firmware[std::size_t(encoder_counter_index_)]);
  for (const std::int64_t turn : encoder_->turns()) counter_check_->Moved(turn);
  encoder_->ClearTurns();
  counter_check_->Observe(now, firmware, encoder_->count_sent(), settled);
}

void Engine::TakeSample(Cycles now) {
  if (have_sample_ && now <= last_sample_.cycle) return;  // the end wake and a sample timer at one cycle
  Sample sample;
  FillPlantColumns(sample, now, true);
  last_sample_ = sample;
  window_lo_n_ = std::numeric_limits<double>::infinity();
  window_hi_n_ = -std::numeric_limits<double>::infinity();
  have_sample_ = true;
  CheckEncoderCounter(sample, now);
  WatchFall(sample, now);

  if (csv_) csv_->Add(sample);
  if (options_.keep_samples) result_.samples.push_back(sample);
  if (options_.sink != nullptr) options_.sink->OnSample(sample);
}

}  // namespace cosim
