#include "cosim/metrics.h"
#include "cosim/math_constants.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cosim::metrics {
namespace {

double Sign(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }

}  // namespace

void OvershootMeter::Add(double y) noexcept {
  any_ = true;
  beyond_ = std::max(beyond_, (y - step_.reference) * Sign(step_.reference - step_.initial));
}

double OvershootMeter::value() const noexcept {
  const double delta = step_.reference - step_.initial;
  if (delta == 0.0 || !any_) return 0.0;
  return 100.0 * beyond_ / std::abs(delta);
}

void UndershootMeter::Add(double y) noexcept {
  back_ = std::max(back_, (step_.initial - y) * Sign(step_.reference - step_.initial));
}

double UndershootMeter::value() const noexcept { return step_.reference == step_.initial ? 0.0 : back_; }

void ReachMeter::Add(double t, double y) noexcept {
  if (reached_) return;
  const double progress = (y - step_.initial) / (step_.reference - step_.initial);
  if (!(progress < level_)) {
    reached_ = true;
    if (!any_) {
      time_s_ = t;
    } else {
      const double f = (level_ - last_progress_) / (progress - last_progress_);
      time_s_ = last_t_ + f * (t - last_t_);
    }
  }
  any_ = true;
  last_t_ = t;
  last_progress_ = progress;
}

void RiseTimeMeter::Add(double t, double y) noexcept {
  at10_.Add(t, y);
  at90_.Add(t, y);
}

double RiseTimeMeter::value() const noexcept {
  if (step_.reference == step_.initial) return 0.0;
  if (!std::isfinite(at90_.time_s())) return kInf;
  return at90_.time_s() - at10_.time_s();
}

void SettlingMeter::Add(double t, double y) noexcept {
  if (count_++ == 0) {
    first_t_ = t;
    scale_ = std::abs(step_.reference - step_.initial);
  }
  const double error = std::abs(y - step_.reference);
  if (step_.reference == step_.initial) scale_ = std::max(scale_, error);
  if (next_pending_) {
    next_pending_ = false;
    next_t_ = t;
    next_error_ = error;
  }
  if (!(error <= Band())) {
    outside_found_ = next_pending_ = true;
    outside_t_ = t;
    outside_error_ = error;
  }
  last_error_ = error;
}

double SettlingMeter::value() const noexcept {
  if (count_ == 0) return kInf;
  const double band = Band();
  if (last_error_ > band) return kInf;
  if (!outside_found_) return 0.0;
  // The band crossing between the last sample outside and the next (inside) one.
  const double e0 = outside_error_;
  const double e1 = next_error_;
  const double f = e0 == e1 ? 1.0 : (e0 - band) / (e0 - e1);
  return outside_t_ + f * (next_t_ - outside_t_) - first_t_;
}

void SteadyStateMeter::Add(double t, double y) {
  // Anything older than tail_s before this sample is older than it before the last.
  while (!tail_.empty() && tail_.front().first < t - tail_s_) tail_.pop_front();
  tail_.emplace_back(t, y);
}

double SteadyStateMeter::value() const noexcept {
  if (tail_.empty()) return kInf;
  const double start = tail_.back().first - tail_s_;
  double sum = 0.0;
  std::size_t n = 0;
  for (const auto& [t, y] : tail_) {
    if (t < start) continue;
    sum += y;
    ++n;
  }
  return std::abs(reference_ - sum / double(n));
}

void PeakMeter::Add(double y) noexcept { peak_ = std::max(peak_, std::abs(y)); }

void TravelMeter::Add(double y) noexcept {
  if (!any_) {
    any_ = true;
    first_ = y;
  }
  travel_ = std::max(travel_, std::abs(y - first_));
}

void FallMeter::Add(double t, double theta_rad) noexcept {
  const double a = std::abs(theta_rad);
  if (!any_) first_t_ = t;
  if (!fell_ && !(a < fall_angle_rad_)) {
    fell_ = true;
    if (!any_) {
      fell_s_ = 0.0;
    } else {
      const double f = (fall_angle_rad_ - last_abs_) / (a - last_abs_);
      fell_s_ = last_t_ + f * (t - last_t_) - first_t_;
    }
  }
  any_ = true;
  last_t_ = t;
  last_abs_ = a;
}

double FallMeter::value() const noexcept { return fell_ ? fell_s_ : kInf; }

void EffortMeter::Add(double t, double abs_force_mean_n) noexcept {
  if (any_) impulse_ += abs_force_mean_n * (t - last_t_);
  any_ = true;
  last_t_ = t;
}

// The span forms.

double OvershootPercent(std::span<const double> y, Step step) {
  OvershootMeter m(step);
  for (double v : y) m.Add(v);
  return m.value();
}

double Undershoot(std::span<const double> y, Step step) {
  UndershootMeter m(step);
  for (double v : y) m.Add(v);
  return m.value();
}

double RiseTime_s(std::span<const double> t, std::span<const double> y, Step step) {
  RiseTimeMeter m(step);
  for (std::size_t i = 0; i < y.size(); ++i) m.Add(t[i], y[i]);
  return m.value();
}

double SettlingTime_s(std::span<const double> t, std::span<const double> y, Step step, double band_fraction) {
  SettlingMeter m(step, band_fraction);
  for (std::size_t i = 0; i < y.size(); ++i) m.Add(t[i], y[i]);
  return m.value();
}

double SteadyStateError(std::span<const double> t, std::span<const double> y, double reference, double tail_s) {
  SteadyStateMeter m(reference, tail_s);
  for (std::size_t i = 0; i < y.size(); ++i) m.Add(t[i], y[i]);
  return m.value();
}

double PeakAbs(std::span<const double> y) {
  PeakMeter m;
  for (double v : y) m.Add(v);
  return m.value();
}

double MaxTravel(std::span<const double> y) {
  TravelMeter m;
  for (double v : y) m.Add(v);
  return m.value();
}

double TimeToFall_s(std::span<const double> t, std::span<const double> theta_rad, double fall_angle_rad) {
  FallMeter m(fall_angle_rad);
  for (std::size_t i = 0; i < theta_rad.size(); ++i) m.Add(t[i], theta_rad[i]);
  return m.value();
}

double ControlEffort_n_s(std::span<const double> t, std::span<const double> abs_force_mean_n) {
  EffortMeter m;
  for (std::size_t i = 0; i < abs_force_mean_n.size(); ++i) m.Add(t[i], abs_force_mean_n[i]);
  return m.value();
}

}  // namespace cosim::metrics
