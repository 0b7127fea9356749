#include "cosim/mil_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "cosim/compare_op.h"
#include "cosim/csv_recorder.h"
#include "cosim/math_constants.h"
#include "cosim/model_controller.h"
#include "cosim/parameter_path.h"
#include "cosim/plant_config.h"
#include "cosim/step_sequencer.h"
#include "cosim/stimuli.h"
#include "plant/dynamics.h"

namespace cosim {
namespace {

constexpr double kFallAngleRad = std::numbers::pi / 2;

// Plant (5) + controller (4) states + the integrals of F and |F| (2) as one
// vector for RK4 (which makes Simpson's rule of the last two: the recording's
// period means are exact for a held force and to RK4's order otherwise).
using Augmented = Eigen::Matrix<double, 11, 1>;
constexpr int kForceIntegral = 9;
constexpr int kAbsForceIntegral = 10;

class MilRun final : private StepTarget {
 public:
  MilRun(const Scenario& scenario, const MilOptions& options)
      : scenario_(scenario),
        options_(options),
        params_(MakePlantParams(scenario.plant_preset, scenario.plant_overrides)),
        dyn_(params_),
        controller_(scenario.model, params_),
        setpoint_m_(scenario.model.setpoint_m),
        sensors_(MakeSensorParams(scenario.sensor_overrides)),
        stimuli_(kMegaCpuHz, kFallAngleRad, sensors_.hand_max_rate_rad_per_s) {
    const double step_s = scenario.model.integration_step_s;
    step_ = Cycles{std::uint64_t(std::llround(step_s * kMegaCpuHz))};
    if (step_.count == 0) throw std::invalid_argument("model.integration_step_s is below one CPU cycle");
    h_s_ = ToSeconds(step_, kMegaCpuHz);
    sample_every_ = std::max<std::uint64_t>(1, std::llround(scenario.recording.sample_period_s / h_s_));
    control_every_ = scenario.model.sample_time_s > 0.0
                         ? std::max<std::uint64_t>(1, std::llround(scenario.model.sample_time_s / h_s_))
                         : 0;
    total_steps_ = std::uint64_t(std::llround(scenario.duration_s / h_s_));
    const InitialState& i = scenario.initial;
    y_ << i.cart_position_m, i.cart_velocity_m_per_s, i.theta_rad, i.theta_rate_rad_per_s, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0;
  }

  RunResult Run() {
    const auto wall_start = std::chrono::steady_clock::now();
    StepSequencer sequencer(scenario_.steps, kMegaCpuHz, step_);
    if (!options_.out_dir.empty()) {
      std::filesystem::create_directories(options_.out_dir);
      result_.csv_path = options_.out_dir / (options_.file_stem + ".csv");
      csv_ = std::make_unique<CsvRecorder>(result_.csv_path, std::vector<std::string>{"setpoint_m"});
    }
    result_.firmware_columns = {"setpoint_m"};
    held_force_n_ = Force(y_);
    std::uint64_t last_step = total_steps_;
    const std::uint64_t poll_every = std::max<std::uint64_t>(1, std::uint64_t(1e-3 / h_s_));
    int stop_signal = 0;
    for (std::uint64_t k = 0;; ++k) {
      const Cycles now{k * step_.count};
      sequencer.Poll(now, *this, result_.step_notes);
      stimuli_.Update(now);
      if (control_every_ > 0 && k % control_every_ == 0) held_force_n_ = Force(y_);
      const bool fell_before = result_.fell_at_s.has_value();
      WatchFall(now);
      const bool stop = options_.stop_on_fall && !fell_before && result_.fell_at_s.has_value();
      if (k % sample_every_ == 0 || stop) Record(now);
      if (k == total_steps_ || stop) {
        last_step = k;
        break;
      }
      if (options_.stop_requested && k % poll_every == 0 && (stop_signal = options_.stop_requested()) != 0) {
        last_step = k;
        break;
      }
      const Augmented before = y_;
      WatchSaturation(ToSeconds(now, kMegaCpuHz));
      Step();
      WatchEndStops(before, ToSeconds(now, kMegaCpuHz));
    }
    EmitSaturation(saturation_.Close());
    if (csv_) csv_->Commit();
    result_.simulated = Cycles{last_step * step_.count};
    result_.simulated_s = ToSeconds(result_.simulated, kMegaCpuHz);
    result_.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    result_.realtime_factor = result_.wall_s > 0 ? result_.simulated_s / result_.wall_s : 0.0;
    result_.final_cart_position_m = y_[0];
    result_.final_theta_deg = y_[2] * kRadToDeg;
    result_.detail = "reached the end time";
    if (result_.fell_at_s) {
      result_.outcome = Outcome::kFell;
      result_.detail = "the pendulum fell at " + std::to_string(*result_.fell_at_s) + " s";
    }
    if (stop_signal != 0) {
      result_.outcome = Outcome::kInterrupted;
      result_.stop_signal = stop_signal;
      result_.detail = "stopped by signal " + std::to_string(stop_signal);
    }
    return std::move(result_);
  }

 private:
  static MeasuredState Measure(const Augmented& y) { return {y[0], y[1], y[2], y[3]}; }
  static ControllerState Controller(const Augmented& y) { return {{y[5], y[6]}, {y[7], y[8]}}; }

  double Force(const Augmented& y) const { return controller_.Force(Controller(y), Measure(y), setpoint_m_); }

  // d/dt of the closed loop; in sampled mode the force is the held one and
  // the controller states are advanced separately.
  Augmented Derivative(const Augmented& y) const {
    plant::Drive drive;
    drive.kind = plant::Drive::Kind::kIdealForce;
    drive.force_n = control_every_ > 0 ? held_force_n_ : Force(y);
    const plant::StateVector plant_state = y.head<5>();
    Augmented d;
    const plant::Evaluation e = dyn_.Evaluate(plant_state, drive, plant::Contact::kNone, stimuli_.surroundings());
    d.head<5>() = e.dydt;
    if (control_every_ > 0) {
      d.segment<4>(5).setZero();
    } else {
      const ControllerState c = controller_.Derivatives(Controller(y), Measure(y), setpoint_m_);
      d.segment<4>(5) << c.angle.integral, c.angle.filtered, c.position.integral, c.position.filtered;
    }
    d[kForceIntegral] = e.actuator_force_n;
    d[kAbsForceIntegral] = std::abs(e.actuator_force_n);
    return d;
  }

  void Step() {
    const Augmented y0 = y_;
    const double h = h_s_;
    const Augmented k1 = Derivative(y0);
    const Augmented k2 = Derivative(y0 + 0.5 * h * k1);
    const Augmented k3 = Derivative(y0 + 0.5 * h * k2);
    const Augmented k4 = Derivative(y0 + h * k3);
    y_ = y0 + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    if (control_every_ > 0) {
      // Exact (first-order-hold) update of the sampled controller over the step.
      const ControllerState c = controller_.Advance(Controller(y0), Measure(y0), Measure(y_), setpoint_m_, h);
      y_.segment<4>(5) << c.angle.integral, c.angle.filtered, c.position.integral, c.position.filtered;
    }
    const double force = CurrentForce();
    window_lo_n_ = std::min(window_lo_n_, force);
    window_hi_n_ = std::max(window_hi_n_, force);
  }

  double CurrentForce() const { return control_every_ > 0 ? held_force_n_ : Force(y_); }

  Sample MakeSample(Cycles now) const {
    Sample s;
    s.cycle = now;
    s[kColTime_s] = ToSeconds(now, kMegaCpuHz);
    s[kColCartPosition_m] = y_[0];
    s[kColCartVelocity_m_per_s] = y_[1];
    s[kColTheta_deg] = y_[2] * kRadToDeg;
    s[kColThetaRate_deg_per_s] = y_[3] * kRadToDeg;
    const double force = CurrentForce();
    s[kColForce_n] = force;
    s[kColForceMean_n] = s[kColForceAbsMean_n] = s[kColForceMin_n] = s[kColForceMax_n] = force;
    s[kColForceAbsMean_n] = std::abs(force);
    if (have_sample_ && now > last_sample_.cycle) {
      const double span_s = ToSeconds(now - last_sample_.cycle, kMegaCpuHz);
      s[kColForceMean_n] = (y_[kForceIntegral] - last_integral_n_s_) / span_s;
      s[kColForceAbsMean_n] = (y_[kAbsForceIntegral] - last_abs_integral_n_s_) / span_s;
      s[kColForceMin_n] = std::min({force, window_lo_n_, last_sample_[kColForce_n]});
      s[kColForceMax_n] = std::max({force, window_hi_n_, last_sample_[kColForce_n]});
    }
    // The count an ideal 600 ppr x4 encoder would show, upright = 0.
    s[kColEncoderCountSent] = std::floor(y_[2] / (2.0 * std::numbers::pi) * 2400.0);
    const plant::Surroundings& around = stimuli_.surroundings();
    s[kColDisturbanceCart_n] = around.disturbance.cart_force_n;
    s[kColDisturbancePendulum_n] = around.disturbance.pendulum_force_n;
    s[kColHeld] = around.hand.holding ? 1.0 : 0.0;
    s.firmware[0] = setpoint_m_;
    s.firmware_count = 1;
    return s;
  }

  void Record(Cycles now) {
    const Sample s = MakeSample(now);
    have_sample_ = true;
    last_integral_n_s_ = y_[kForceIntegral];
    last_abs_integral_n_s_ = y_[kAbsForceIntegral];
    window_lo_n_ = std::numeric_limits<double>::infinity();
    window_hi_n_ = -std::numeric_limits<double>::infinity();
    if (csv_) csv_->Add(s);
    if (options_.keep_samples) result_.samples.push_back(s);
    if (options_.sink != nullptr) options_.sink->OnSample(s);
    last_sample_ = s;
  }

  // At every integration step: the fall is found to the step.
  void WatchFall(Cycles now) {
    if (stimuli_.Observe(ToSeconds(now, kMegaCpuHz), y_[2])) result_.fell_at_s = stimuli_.fall().fell_at_s();
    result_.max_abs_theta_deg = stimuli_.fall().peak_deg();
  }

  // The model's cart has no rail (ideal actuator, as in the paper's Simulink
  // model): it passes the stops. A hit is the cart crossing a stop's position
  // from inside the track, so `max_end_stop_hits` asks whether the rig's cart
  // would have hit one; its time and speed are interpolated in the step.
  void WatchEndStops(const Augmented& before, double step_start_s) {
    const plant::TrackParams& track = params_.track;
    const double x0 = before[0], x1 = y_[0];
    const bool far = x0 <= track.max_cart_pos_m && x1 > track.max_cart_pos_m;
    const bool near = x0 >= track.min_cart_pos_m && x1 < track.min_cart_pos_m;
    if (!far && !near) return;
    const double stop_m = far ? track.max_cart_pos_m : track.min_cart_pos_m;
    const double fraction = (stop_m - x0) / (x1 - x0);
    const double speed = std::abs(before[1] + fraction * (y_[1] - before[1]));
    const EndStopHit hit{step_start_s + fraction * h_s_, far, speed};
    result_.end_stops.Add(hit, options_.keep_samples);
    if (options_.sink != nullptr) options_.sink->OnEndStopHit(hit);
  }

  // The ideal actuator at its force limit over the step (the force it starts
  // with: held in sampled mode).
  void WatchSaturation(double step_start_s) {
    const double force = CurrentForce();
    const bool at_limit = std::abs(force) >= 0.999 * scenario_.model.force_limit_n;
    const int direction = at_limit ? (force > 0.0 ? 1 : -1) : 0;
    EmitSaturation(saturation_.Feed(step_start_s, step_start_s + h_s_, direction));
  }

  void EmitSaturation(const std::optional<SaturationSpan>& span) {
    if (!span) return;
    if (options_.keep_samples) result_.saturation_spans.push_back(*span);
    if (options_.sink != nullptr) options_.sink->OnSaturationSpan(*span);
  }

  // StepTarget
  void Hold(double angle_rad, Cycles now) override { stimuli_.Hold(angle_rad, y_[2], now); }
  void Release(Cycles) override {
    stimuli_.Release();
    result_.max_abs_theta_deg = stimuli_.fall().peak_deg();
  }
  void Disturb(const DisturbStep& step, Cycles now) override { stimuli_.Disturb(step, now); }
  void SerialWrite(const std::string&, Cycles) override {}
  void Fault(const FaultStep&, Cycles) override {}
  void PressPin(const PinStep&, Cycles) override {}  // refused at load: a model run has no pins
  bool SerialLineMatches(const std::regex&, std::size_t&) override { return false; }
  void Set(const SetStep& step, Cycles) override {
    const ParameterPath path = SplitParameter(step.parameter);
    const bool model = path.group == ParameterPath::Group::kModel;
    if (model && path.name == "setpoint_m") {
      setpoint_m_ = step.value;
    } else if (model && path.name == "force_limit_n") {
      controller_.SetForceLimit(step.value);
    } else if (model && path.name.starts_with("gains.")) {
      controller_.SetGain(path.name.substr(6), step.value);
    } else if (path.group == ParameterPath::Group::kPlant) {
      SetPlantParameter(params_, path.name, step.value);
      dyn_ = plant::Dynamics(params_);  // the stimuli are the run's: they stay
    } else if (path.group == ParameterPath::Group::kSensors && path.name == "hand.max_rate_rad_per_s") {
      SetSensorParameter(sensors_, path.name, step.value);
      stimuli_.SetHandRate(sensors_.hand_max_rate_rad_per_s);
    } else {
      result_.step_notes.push_back("set " + step.parameter + ": no effect on a model run (no sensors)");
    }
  }
  bool ConditionHolds(const Condition& c) override {
    const Sample s = MakeSample(Cycles{0});
    const auto column = FindSampleColumn(c.signal);
    if (!column) return false;
    return Compare(c.op, s[*column], c.value);
  }

  const Scenario& scenario_;
  MilOptions options_;
  plant::PlantParams params_;
  plant::Dynamics dyn_;
  ModelController controller_;
  double setpoint_m_;
  Cycles step_{0};
  double h_s_ = 0.0;
  std::uint64_t sample_every_ = 1;
  std::uint64_t control_every_ = 0;
  std::uint64_t total_steps_ = 0;
  Augmented y_;
  double held_force_n_ = 0.0;
  SaturationTracker saturation_{0.0};  // the model's force is exact: no PWM to span
  // The window since the last sample (the recording's period columns).
  bool have_sample_ = false;
  double last_integral_n_s_ = 0.0, last_abs_integral_n_s_ = 0.0;
  double window_lo_n_ = 0.0, window_hi_n_ = 0.0;
  SensorParams sensors_;  // only the hand's rate matters here: the model has no sensors
  Stimuli stimuli_;       // the hand, the pushes, the fall watch
  std::unique_ptr<CsvRecorder> csv_;
  RunResult result_;
  Sample last_sample_;
};

}  // namespace

RunResult RunModelInTheLoop(const Scenario& scenario, const MilOptions& options) {
  if (scenario.controller != Scenario::Controller::kModel) {
    throw std::invalid_argument(scenario.source_file.string() + ": not a `controller: model` scenario");
  }
  MilRun run(scenario, options);
  return run.Run();
}

}  // namespace cosim
