#include "plant/hcsr04.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace plant {

namespace {
void Check(bool ok, const char* field, const char* rule, double value) {
  if (!ok)
    throw std::invalid_argument(std::string("hcsr04.") + field + " must be " + rule + ", got " + std::to_string(value));
}
bool Probability(double p) { return p >= 0.0 && p <= 1.0; }
}  // namespace

Hcsr04Params Hcsr04TypicalNoise() {
  Hcsr04Params p;
  p.jitter_sigma_s = 10e-6;
  p.outlier_probability = 0.01;
  p.dropout_probability = 0.005;
  return p;
}

Hcsr04Model::Hcsr04Model(const Hcsr04Params& params, Rng rng) : params_(params), rng_(rng) {
  Check(params_.min_trigger_high_s > 0.0, "min_trigger_high_s", "> 0", params_.min_trigger_high_s);
  Check(params_.echo_delay_s >= 0.0, "echo_delay_s", ">= 0", params_.echo_delay_s);
  Check(params_.min_range_m >= 0.0, "min_range_m", ">= 0", params_.min_range_m);
  Check(params_.max_range_m > params_.min_range_m, "max_range_m", "> min_range_m", params_.max_range_m);
  Check(params_.no_echo_width_s > 0.0, "no_echo_width_s", "> 0", params_.no_echo_width_s);
  Check(SpeedOfSound_m_per_s(params_.air_temperature_c) > 0.0, "air_temperature_c", "> -546.7",
        params_.air_temperature_c);
  Check(params_.width_resolution_s >= 0.0, "width_resolution_s", ">= 0", params_.width_resolution_s);
  Check(params_.jitter_sigma_s >= 0.0, "jitter_sigma_s", ">= 0", params_.jitter_sigma_s);
  Check(Probability(params_.outlier_probability), "outlier_probability", "in [0, 1]", params_.outlier_probability);
  Check(Probability(params_.dropout_probability), "dropout_probability", "in [0, 1]", params_.dropout_probability);
  Check(params_.min_cycle_s >= 0.0, "min_cycle_s", ">= 0", params_.min_cycle_s);
  Check(params_.lockout_s >= 0.0, "lockout_s", ">= 0", params_.lockout_s);
}

double Hcsr04Model::Quantise(double width_s) const {
  const double q = params_.width_resolution_s;
  return q > 0.0 ? q * std::round(width_s / q) : width_s;
}

Echo Hcsr04Model::Measure(double distance_m) {
  const Hcsr04Params& p = params_;
  const bool noisy = p.jitter_sigma_s > 0.0 || p.outlier_probability > 0.0 || p.dropout_probability > 0.0;
  // A fixed number of draws per reading: a reading's noise does not depend on
  // whether the previous one was out of range.
  double u_drop = 1.0, u_outlier = 1.0, u_where = 0.0, jitter = 0.0;
  if (noisy) {
    u_drop = rng_.Uniform01();
    u_outlier = rng_.Uniform01();
    u_where = rng_.Uniform01();
    jitter = rng_.Normal(0.0, p.jitter_sigma_s);
  }
  const Echo none{p.echo_delay_s, p.no_echo_width_s, false};
  if (u_drop < p.dropout_probability) return none;
  if (u_outlier < p.outlier_probability) distance_m = p.min_range_m + u_where * (p.max_range_m - p.min_range_m);
  if (!InRange(distance_m)) return none;
  double width = RoundTrip_s(distance_m, p.air_temperature_c) + jitter;
  if (width < 0.0) width = 0.0;
  return {p.echo_delay_s, Quantise(width), true};
}

}  // namespace plant
