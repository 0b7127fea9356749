#pragma once
// Metrics of a run, each defined once here (and in the table of README.md,
// "How to write a scenario" - keep the two in step).
// They take plain vectors of sample times and values, so they work on the
// engine's recording and on a model-in-the-loop run alike. Samples are
// assumed in increasing time; crossings are interpolated linearly between
// samples. "Never" (not settled, not fallen, never reached) is +infinity.
//
// Each metric is a meter fed the window's samples one at a time (so a run of
// any length is measured in constant memory; SteadyStateMeter keeps its last
// tail_s); the span functions run the meter over the spans.
#include <cstddef>
#include <deque>
#include <limits>
#include <span>
#include <utility>

namespace cosim::metrics {

// A step of the cart position from `initial` to `reference` (SI, m).
struct Step {
  double initial = 0.0;
  double reference = 0.0;
};

// Largest excursion beyond the reference in the direction of the step, in %
// of the step size: 100 * max(0, max_t (y - r) * sign(r - y0)) / |r - y0|.
// 0 for a zero step.
double OvershootPercent(std::span<const double> y, Step step);

// Largest excursion against the direction of the step, below the start
// (the non-minimum-phase "initial backward motion"), same unit as y:
// max(0, max_t (y0 - y) * sign(r - y0)). 0 for a zero step.
double Undershoot(std::span<const double> y, Step step);

// 10-90 % rise time: from the first time y reaches y0 + 0.1 (r - y0) to the
// first time it reaches y0 + 0.9 (r - y0). +inf if 90 % is never reached;
// 0 for a zero step.
double RiseTime_s(std::span<const double> t, std::span<const double> y, Step step);

// 2 % settling time, measured from t.front(): the last time y is outside the
// band r +- 0.02 * B, where B = |r - y0| for a step, or, for a zero step (a
// disturbance response), B = max_t |y - r|. 0 if y never leaves the band;
// +inf if it is outside at the last sample.
double SettlingTime_s(std::span<const double> t, std::span<const double> y, Step step, double band_fraction = 0.02);

// |r - mean(y)| over the last `tail_s` seconds of the window (the whole
// window if it is shorter), so sensor noise does not decide it.
double SteadyStateError(std::span<const double> t, std::span<const double> y, double reference, double tail_s = 1.0);

// max_t |y|: peak angle (y = theta, 0 upright) and peak force.
double PeakAbs(std::span<const double> y);

// max_t |y - y.front()|: largest cart travel from where the window starts.
double MaxTravel(std::span<const double> y);

// First time |theta| reaches `fall_angle_rad` (default 90 deg: the pendulum
// lies horizontal), minus t.front(); +inf if it never does.
double TimeToFall_s(std::span<const double> t, std::span<const double> theta_rad,
                    double fall_angle_rad = 1.5707963267948966);

// Integral of |F| dt, in N s: the impulse the actuator spends. Each sample
// carries the mean of |F| over the period before it (the recording's
// force_abs_mean_n, from the plant's exact integral), so the sum is exact.
double ControlEffort_n_s(std::span<const double> t, std::span<const double> abs_force_mean_n);

// saturation_time is not a sample metric: it is the flat-out spans' overlap
// with the window (saturation.h).

// The meters behind the functions above, in the same order.
class OvershootMeter {
 public:
  explicit OvershootMeter(Step step) : step_(step) {}
  void Add(double y) noexcept;
  double value() const noexcept;

 private:
  Step step_;
  double beyond_ = 0.0;
  bool any_ = false;
};

class UndershootMeter {
 public:
  explicit UndershootMeter(Step step) : step_(step) {}
  void Add(double y) noexcept;
  double value() const noexcept;

 private:
  Step step_;
  double back_ = 0.0;
};

// The first time the step-normalised progress reaches `level`, interpolated.
class ReachMeter {
 public:
  ReachMeter(Step step, double level) : step_(step), level_(level) {}
  void Add(double t, double y) noexcept;
  double time_s() const noexcept { return time_s_; }  // +inf: not (yet) reached

 private:
  Step step_;
  double level_;
  double time_s_ = std::numeric_limits<double>::infinity();
  bool reached_ = false;
  bool any_ = false;
  double last_t_ = 0.0, last_progress_ = 0.0;
};

class RiseTimeMeter {
 public:
  explicit RiseTimeMeter(Step step) : step_(step), at10_(step, 0.1), at90_(step, 0.9) {}
  void Add(double t, double y) noexcept;
  double value() const noexcept;

 private:
  Step step_;
  ReachMeter at10_, at90_;
};

class SettlingMeter {
 public:
  explicit SettlingMeter(Step step, double band_fraction = 0.02) : step_(step), band_fraction_(band_fraction) {}
  void Add(double t, double y) noexcept;
  double value() const noexcept;

 private:
  double Band() const noexcept { return band_fraction_ * scale_; }
  Step step_;
  double band_fraction_;
  std::size_t count_ = 0;
  double first_t_ = 0.0;
  double scale_ = 0.0;  // a zero step's: the largest error so far
  double last_error_ = 0.0;
  // The last sample outside the band (as the band stands when it arrives:
  // for a zero step the band only grows, and the sample that sets it last is
  // itself outside, so the last one found is the last one outside the final
  // band) and the sample after it.
  bool outside_found_ = false, next_pending_ = false;
  double outside_t_ = 0.0, outside_error_ = 0.0, next_t_ = 0.0, next_error_ = 0.0;
};

class SteadyStateMeter {
 public:
  explicit SteadyStateMeter(double reference, double tail_s = 1.0) : reference_(reference), tail_s_(tail_s) {}
  void Add(double t, double y);
  double value() const noexcept;

 private:
  double reference_;
  double tail_s_;
  std::deque<std::pair<double, double>> tail_;  // (t, y) not older than tail_s before the newest
};

class PeakMeter {
 public:
  void Add(double y) noexcept;
  double value() const noexcept { return peak_; }

 private:
  double peak_ = 0.0;
};

class TravelMeter {
 public:
  void Add(double y) noexcept;
  double value() const noexcept { return travel_; }

 private:
  bool any_ = false;
  double first_ = 0.0;
  double travel_ = 0.0;
};

class FallMeter {
 public:
  explicit FallMeter(double fall_angle_rad = 1.5707963267948966) : fall_angle_rad_(fall_angle_rad) {}
  void Add(double t, double theta_rad) noexcept;
  double value() const noexcept;

 private:
  double fall_angle_rad_;
  bool any_ = false, fell_ = false;
  double first_t_ = 0.0, last_t_ = 0.0, last_abs_ = 0.0, fell_s_ = 0.0;
};

class EffortMeter {
 public:
  void Add(double t, double abs_force_mean_n) noexcept;
  double value() const noexcept { return impulse_; }

 private:
  bool any_ = false;
  double last_t_ = 0.0;
  double impulse_ = 0.0;
};

// The run summary's metrics in report order: the name an expectation uses
// and the name in the JSON summary, with its unit.
struct SummaryMetric {
  const char* metric;
  const char* name;
};
inline constexpr SummaryMetric kSummaryMetrics[] = {
    {"overshoot", "overshoot_percent"},
    {"undershoot", "undershoot_m"},
    {"rise_time", "rise_time_s"},
    {"settling_time", "settling_time_s"},
    {"steady_state_error", "steady_state_error_m"},
    {"peak_angle", "peak_angle_deg"},
    {"peak_force", "peak_force_n"},
    {"max_cart_travel", "max_cart_travel_m"},
    {"time_to_fall", "time_to_fall_s"},
    {"control_effort", "control_effort_n_s"},
    {"saturation_time", "saturation_time_s"},
};

}  // namespace cosim::metrics
