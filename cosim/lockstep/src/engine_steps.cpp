// What a scenario's steps do to a firmware run: the engine's StepTarget. The
// meaning of each step (the hand, summed pushes, the faults' clocks, `set`
// names, conditions, the peak and the fall) is cosim::steps', shared with the
// model runner; here it meets the plant, the parts and the serial port.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "cosim/compare_op.h"
#include "cosim/engine.h"
#include "cosim/math_constants.h"
#include "cosim/parameter_path.h"

namespace cosim {
namespace {

// How often wait conditions on recorded signals are checked: fixed, so that
// the sample period cannot move the wakes.
constexpr double kConditionPoll_s = 1e-3;

std::string AtLine(int line) { return line > 0 ? " (scenario line " + std::to_string(line) + ")" : std::string(); }

// The sensor name a `set` gives SetSensorParameter (a `model.` name is not
// one: it fails there, naming itself).
std::string SensorName(const SetStep& step) {
  const ParameterPath path = SplitParameter(step.parameter);
  return path.group == ParameterPath::Group::kSensors ? path.name : step.parameter;
}

}  // namespace

void Engine::PrepareSteps() {
  stimuli_ = Stimuli(f_cpu_hz_, options_.fall_angle_rad, sensor_params_.hand_max_rate_rad_per_s);
  faults_ = TimedFaults(f_cpu_hz_);
  // Everything a step names must exist before the run starts.
  for (const TimedStep& step : scenario_.steps) {
    serial_waits_ = serial_waits_ || std::holds_alternative<WaitSerialStep>(step.action);
    if (const auto* set = std::get_if<SetStep>(&step.action)) {
      try {
        const ParameterPath path = SplitParameter(set->parameter);
        if (path.group == ParameterPath::Group::kPlant) {
          plant::PlantParams copy = plant_params_;
          SetPlantParameter(copy, path.name, set->value);
        } else {
          SensorParams copy = sensor_params_;
          SetSensorParameter(copy, SensorName(*set), set->value);
        }
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("set '" + set->parameter + "'" + AtLine(step.source_line) + ": " + e.what());
      }
    }
    if (const auto* wait = std::get_if<WaitUntilStep>(&step.action); wait != nullptr && !wait->condition.pin) {
      const std::string& signal = wait->condition.signal;
      const bool known = FindSampleColumn(signal).has_value() ||
                         std::find(result_.firmware_columns.begin(), result_.firmware_columns.end(), signal) !=
                             result_.firmware_columns.end();
      if (!known) {
        throw std::invalid_argument("wait_until" + AtLine(step.source_line) + ": no recorded signal '" + signal + "'");
      }
    }
  }
  sequencer_ =
      std::make_unique<StepSequencer>(scenario_.steps, double(f_cpu_hz_), FromSeconds(kConditionPoll_s, f_cpu_hz_));
}

void Engine::Hold(double angle_rad, Cycles now) {
  stimuli_.Hold(angle_rad, schedule_->plant().state().theta_rad, now);
  schedule_->plant().SetSurroundings(stimuli_.surroundings());
}

void Engine::UpdateStimuli(Cycles now) {
  if (stimuli_.Update(now)) schedule_->plant().SetSurroundings(stimuli_.surroundings());
}

void Engine::Release(Cycles) {
  stimuli_.Release();
  schedule_->plant().SetSurroundings(stimuli_.surroundings());
  result_.max_abs_theta_deg = stimuli_.fall().peak_deg();
}

void Engine::Disturb(const DisturbStep& step, Cycles now) {
  stimuli_.Disturb(step, now);
  schedule_->plant().SetSurroundings(stimuli_.surroundings());
}

void Engine::InjectDisturbance(const DisturbStep& step, Cycles at) {
  if (at.count % quantum_.count != 0) {
    throw std::invalid_argument("a disturbance at cycle " + std::to_string(at.count) +
                                " is not at a quantum boundary (every " + std::to_string(quantum_.count) + " cycles)");
  }
  if (at < EarliestInjectable()) {
    throw std::invalid_argument("a disturbance at cycle " + std::to_string(at.count) +
                                " comes too late: the run has planned up to cycle " +
                                std::to_string(EarliestInjectable().count));
  }
  const auto later = std::upper_bound(injected_.begin(), injected_.end(), at,
                                      [](Cycles c, const auto& entry) { return c < entry.first; });
  injected_.insert(later, {at, step});
}

Cycles Engine::EarliestInjectable() const noexcept {
  return schedule_->CeilToQuantum(std::max(schedule_->farthest_end(), schedule_->start() + quantum_));
}

void Engine::UpdateTimedEffects(Cycles now) {
  if (!faults_.Expire(now).empty()) ApplyFaults(now);
}

// What the faults acting now do; of each kind the latest begun is in force.
void Engine::ApplyFaults(Cycles now) {
  for (const char channel : {'A', 'B'}) {
    const FaultStep* stuck = faults_.Latest(FaultKind::kEncoderChannelStuck, channel);
    const std::optional<bool> level = stuck ? std::optional<bool>(stuck->stuck_level) : std::nullopt;
    std::optional<bool>& applied = stuck_levels_[channel == 'A' ? 0 : 1];
    if (level == applied) continue;
    applied = level;
    if (level) {
      encoder_->Stick(channel, *level);
    } else {
      encoder_->Unstick(channel);
    }
  }
  sonar_dropout_ = faults_.Latest(FaultKind::kSonarDropout) != nullptr;
  if (SupplyNow_v() != applied_supply_v_) ApplyPlantParams(now);
}

// The supply the steps set, or the one a sag holds it down to.
double Engine::SupplyNow_v() const noexcept {
  const FaultStep* sag = faults_.Latest(FaultKind::kMotorSupplySag);
  return sag ? sag->supply_v : plant_params_.bridge.supply_voltage_v;
}

void Engine::ApplyPlantParams(Cycles now) {
  plant::PlantParams p = plant_params_;
  p.bridge.supply_voltage_v = applied_supply_v_ = SupplyNow_v();
  schedule_->SetParams(p, now);
}

void Engine::SerialWrite(const std::string& text, Cycles) { serial_->Send(text); }

void Engine::Set(const SetStep& step, Cycles now) {
  const ParameterPath path = SplitParameter(step.parameter);
  if (path.group == ParameterPath::Group::kPlant) {
    SetPlantParameter(plant_params_, path.name, step.value);
    ApplyPlantParams(now);
    return;
  }
  SetSensorParameter(sensor_params_, SensorName(step), step.value);
  stimuli_.SetHandRate(sensor_params_.hand_max_rate_rad_per_s);
  if (step.parameter.find("encoder.") != std::string::npos) {
    encoder_model_ = std::make_unique<plant::Encoder>(sensor_params_.encoder,
                                                      plant::Rng(scenario_.seed, kEncoderStream + 16 * ++set_count_));
  } else if (step.parameter.find("sonar.") != std::string::npos) {
    sonar_model_ = std::make_unique<plant::Hcsr04Model>(sensor_params_.sonar,
                                                        plant::Rng(scenario_.seed, kSonarStream + 16 * ++set_count_));
    sonar_->SetTiming(sensor_params_.sonar.min_trigger_high_s, sensor_params_.sonar.min_cycle_s,
                      sensor_params_.sonar.lockout_s);
  }
}

void Engine::PressPin(const PinStep& step, Cycles now) { switches_->Press(step, now); }

void Engine::Fault(const FaultStep& step, Cycles now) {
  faults_.Begin(step, now);
  ApplyFaults(now);
}

bool Engine::SerialLineMatches(const std::regex& pattern, std::size_t& cursor) {
  // Run indices: the port has forgotten the bytes before `base` (never past a cursor).
  const auto& bytes = serial_->from_firmware();
  const std::size_t base = serial_->from_firmware_dropped();
  std::string line;
  std::size_t start = cursor;
  bool found = false;
  for (std::size_t i = cursor; i < base + bytes.size(); ++i) {
    if (bytes[i - base].value != '\n') continue;
    line.clear();
    for (std::size_t j = start; j < i; ++j) line.push_back(char(bytes[j - base].value));
    if (!line.empty() && line.back() == '\r') line.pop_back();
    start = i + 1;
    if (std::regex_search(line, pattern)) {
      found = true;
      break;
    }
  }
  cursor = serial_cursor_ = start;
  return found;
}

bool Engine::ConditionHolds(const Condition& c) {
  if (c.pin) return (avr_->PinIrq(c.pin->port, c.pin->bit)->value != 0) == (c.value != 0.0);
  // The signals at this wake (instant values: a period mean would depend on
  // the sample period).
  if (!have_snapshot_) {
    sampler_->FillInstant(snapshot_, snapshot_.cycle);
    FillPartColumns(snapshot_);
    have_snapshot_ = true;
  }
  double value = 0.0;
  if (auto column = FindSampleColumn(c.signal)) {
    value = snapshot_[*column];
  } else {
    const auto it = std::find(result_.firmware_columns.begin(), result_.firmware_columns.end(), c.signal);
    if (it == result_.firmware_columns.end()) return false;
    value = snapshot_.firmware[std::size_t(it - result_.firmware_columns.begin())];
  }
  return Compare(c.op, value, c.value);
}

// At each sample: the recorded (wrapped) angle, so the fall is where the CSV shows it.
void Engine::WatchFall(const Sample& sample, Cycles now) {
  const double theta_rad = sample[kColTheta_deg] / kRadToDeg;
  const bool fell = stimuli_.Observe(sample[kColTime_s], theta_rad);
  result_.max_abs_theta_deg = stimuli_.fall().peak_deg();
  if (!fell) return;
  result_.fell_at_s = stimuli_.fall().fell_at_s();
  if (options_.stop_on_fall) {
    result_.simulated = now;
    Stop(Outcome::kFell, "the pendulum fell at t = " + std::to_string(sample[kColTime_s]) + " s", std::nullopt);
  }
}

}  // namespace cosim
