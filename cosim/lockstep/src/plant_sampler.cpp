#include "cosim/plant_sampler.h"

#include <algorithm>
#include <cmath>

#include "engine_units.h"

namespace cosim {

using engine_units::WrapAngle;

PlantSampler::PlantSampler(const PlantSchedule& schedule, std::uint32_t f_cpu_hz,
                           std::function<void(const SaturationSpan&)> on_span)
    : schedule_(schedule), f_cpu_hz_(f_cpu_hz), on_span_(std::move(on_span)), saturation_(kMinBridgeSpan_s) {}

plant::Observation PlantSampler::Fill(Sample& sample, Cycles now) const {
  const plant::Observation o = schedule_.plant().ObserveAt(schedule_.Seconds(now));
  const plant::State& s = o.state;
  const plant::Actuation& a = o.actuation;
  const plant::Disturbance& d = schedule_.plant().disturbance();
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
  sample[kColDisturbanceCart_n] = d.cart_force_n;
  sample[kColDisturbancePendulum_n] = d.pendulum_force_n;
  // With nothing to average over, the period's values are the instant ones.
  sample[kColForceMean_n] = a.force_n;
  sample[kColForceAbsMean_n] = std::fabs(a.force_n);
  sample[kColForceMin_n] = a.force_n;
  sample[kColForceMax_n] = a.force_n;
  sample[kColBridgeMean_v] = a.terminal_v;
  sample[kColMotorCurrentMean_a] = a.current_a;
  sample[kColDuty] = a.duty;
  return o;
}

void PlantSampler::FillInstant(Sample& sample, Cycles now) const { Fill(sample, now); }

void PlantSampler::FillPeriod(Sample& sample, Cycles now) {
  const plant::Observation o = Fill(sample, now);
  if (last_ && now > last_->cycle) {
    double abs_force_mean_n = 0.0;
    const plant::Actuation mean =
        plant::MeanOver(last_integral_, o.integral, ToSeconds(now - last_->cycle, f_cpu_hz_), abs_force_mean_n);
    const Cycles from = std::max(schedule_.start(), last_->cycle);
    schedule_.plant().ForceRangeOfPieces(schedule_.Seconds(from), schedule_.Seconds(now), window_lo_n_, window_hi_n_);
    // The stages estimate the force inside a sub-step; the true extremes
    // bound the mean, so the mean widens them where the estimate fell short.
    const double force_n = o.actuation.force_n, last_force_n = (*last_)[kColForce_n];
    sample[kColForceMean_n] = mean.force_n;
    sample[kColForceAbsMean_n] = abs_force_mean_n;
    sample[kColForceMin_n] = std::min({force_n, window_lo_n_, last_force_n, mean.force_n});
    sample[kColForceMax_n] = std::max({force_n, window_hi_n_, last_force_n, mean.force_n});
    sample[kColBridgeMean_v] = mean.terminal_v;
    sample[kColMotorCurrentMean_a] = mean.current_a;
    sample[kColDuty] = mean.duty;
  }
  last_integral_ = o.integral;
}

void PlantSampler::Recorded(const Sample& sample) {
  last_ = sample;
  window_lo_n_ = std::numeric_limits<double>::infinity();
  window_hi_n_ = -std::numeric_limits<double>::infinity();
}

void PlantSampler::FoldWindow(Cycles now) {
  if (!last_) return;
  const Cycles from = std::max(schedule_.start(), last_->cycle);
  if (now > from) {
    schedule_.plant().ForceRangeOfPieces(schedule_.Seconds(from), schedule_.Seconds(now), window_lo_n_, window_hi_n_);
  }
}

void PlantSampler::FeedSaturation(Cycles upto) {
  const Cycles from = std::max(schedule_.start(), saturation_fed_);
  if (upto <= from) return;
  const double base_s = ToSeconds(schedule_.start(), f_cpu_hz_);
  schedule_.plant().ForEachDuty(schedule_.Seconds(from), schedule_.Seconds(upto),
                                [&](double a_s, double b_s, double duty) {
                                  const int direction = duty == 1.0 ? 1 : (duty == -1.0 ? -1 : 0);
                                  if (auto span = saturation_.Feed(base_s + a_s, base_s + b_s, direction))
                                    on_span_(*span);
                                });
  saturation_fed_ = upto;
}

void PlantSampler::CloseSaturation() {
  if (auto span = saturation_.Close()) on_span_(*span);
}

}  // namespace cosim
