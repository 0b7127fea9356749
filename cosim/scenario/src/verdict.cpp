#include "cosim/verdict.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <regex>

#include "cosim/metrics.h"
#include "cosim/scenario_parameters.h"

namespace cosim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMegaCpuHz = 16'000'000.0;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

std::string Number(double v) {
  if (std::isinf(v)) return v > 0 ? "never" : "-inf";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

// One column of the samples inside [from, to].
struct Window {
  std::vector<double> t, x, theta_rad, force, duty;
  bool cut_short = false;  // the run ended before the window did
};

Window Extract(const RunResult& run, double from_s, std::optional<double> to_s) {
  Window w;
  for (const Sample& s : run.samples) {
    const double t = s[kColTime_s];
    if (t < from_s - 1e-12 || (to_s && t > *to_s + 1e-12)) continue;
    w.t.push_back(t);
    w.x.push_back(s[kColCartPosition_m]);
    w.theta_rad.push_back(s[kColTheta_deg] / kDegPerRad);
    w.force.push_back(s[kColForce_n]);
    w.duty.push_back(s[kColDuty]);
  }
  const double end_s = run.samples.empty() ? 0.0 : run.samples.back()[kColTime_s];
  w.cut_short = to_s && end_s + 1e-9 < *to_s;
  return w;
}

// The reference a step metric measures against: the expectation's own, or
// the model controller's setpoint in force at `at_s`, or (firmware, whose
// setpoint the scenario does not know) the position at the window start.
double ReferenceAt(const Scenario& scenario, const Expectation* e, double at_s, double start_position_m) {
  if (e != nullptr && e->reference_m) return *e->reference_m;
  if (scenario.controller != Scenario::Controller::kModel) return start_position_m;
  double reference = scenario.model.setpoint_m;
  for (const TimedStep& step : scenario.steps) {
    const auto* set = std::get_if<SetStep>(&step.action);
    if (set != nullptr && set->parameter == "model.setpoint_m" && step.anchor == TimedStep::Anchor::kAt &&
        step.time_s <= at_s + 1e-12) {
      reference = set->value;
    }
  }
  return reference;
}

// Metric `name` over the window, in its display unit (the unit of MetricSpec's
// dimension as the file writes it: %, s, m, deg, N, N s).
struct MetricOut {
  double value;
  std::string unit;
};
// The actuator's limit: the model's force limit, or for firmware the bridge's
// enable at 100 % duty (the motor flat out: a DC motor's force has no fixed
// limit, it falls with speed).
struct ActuatorLimit {
  bool by_duty;
  double force_limit_n;
};
MetricOut ComputeMetric(const std::string& name, const Window& w, double reference, ActuatorLimit limit) {
  if (w.t.empty()) return {std::numeric_limits<double>::quiet_NaN(), ""};
  const metrics::Step step{w.x.front(), reference};
  if (name == "overshoot") return {metrics::OvershootPercent(w.x, step), "%"};
  if (name == "undershoot") return {metrics::Undershoot(w.x, step), "m"};
  if (name == "rise_time") return {metrics::RiseTime_s(w.t, w.x, step), "s"};
  if (name == "settling_time") return {metrics::SettlingTime_s(w.t, w.x, step), "s"};
  if (name == "steady_state_error") return {metrics::SteadyStateError(w.t, w.x, reference), "m"};
  if (name == "peak_angle") return {metrics::PeakAbs(w.theta_rad) * kDegPerRad, "deg"};
  if (name == "peak_force") return {metrics::PeakAbs(w.force), "N"};
  if (name == "max_cart_travel") return {metrics::MaxTravel(w.x), "m"};
  if (name == "time_to_fall") return {metrics::TimeToFall_s(w.t, w.theta_rad), "s"};
  if (name == "control_effort") return {metrics::ControlEffort_n_s(w.t, w.force), "N s"};
  if (name == "saturation_time") {
    return {limit.by_duty ? metrics::SaturationTime_s(w.t, w.duty, 1.0)
                          : metrics::SaturationTime_s(w.t, w.force, limit.force_limit_n),
            "s"};
  }
  return {std::numeric_limits<double>::quiet_NaN(), ""};
}

// The threshold of a metric expectation in the metric's display unit.
double DisplayThreshold(const std::string& metric, double si_value) {
  return metric == "peak_angle" ? si_value * kDegPerRad : si_value;
}

bool Compare(double v, const std::string& op, double threshold) {
  if (std::isnan(v)) return false;
  if (op == "<") return v < threshold;
  if (op == "<=") return v <= threshold;
  if (op == ">") return v > threshold;
  if (op == ">=") return v >= threshold;
  if (op == "abs<") return std::abs(v) < threshold;
  if (op == "abs>") return std::abs(v) > threshold;
  return false;
}

ActuatorLimit LimitOf(const Scenario& s) {
  const bool model = s.controller == Scenario::Controller::kModel;
  return {!model, model ? s.model.force_limit_n : 0.0};
}

// The time the pendulum was last let go: the end of the last run of samples
// with `held` set; 0 if never held.
double LastRelease_s(const RunResult& run) {
  double release = 0.0;
  for (std::size_t i = 1; i < run.samples.size(); ++i) {
    if (run.samples[i - 1][kColHeld] != 0.0 && run.samples[i][kColHeld] == 0.0) release = run.samples[i][kColTime_s];
  }
  return release;
}

ExpectationResult Bound(const Expectation& e, const RunResult& run) {
  ExpectationResult r;
  const auto column = FindSampleColumn(e.condition.signal);
  std::size_t checked = 0;
  double worst = 0.0;
  for (const Sample& s : run.samples) {
    const double t = s[kColTime_s];
    if (t < e.from_s - 1e-12 || (e.to_s && t > *e.to_s + 1e-12)) continue;
    const double v = column ? s[*column] : std::numeric_limits<double>::quiet_NaN();
    ++checked;
    worst = std::max(worst, std::abs(v));
    if (!Compare(v, e.condition.op, e.condition.value)) {
      r.message = e.condition.signal + " = " + Number(v) + " at " + Number(t) + " s, expected " + e.condition.op + " " +
                  Number(e.condition.value);
      r.measured = v;
      return r;
    }
  }
  if (checked == 0) {
    r.message = "no samples in the window (the run ended at " +
                Number(run.samples.empty() ? 0.0 : run.samples.back()[kColTime_s]) + " s)";
    return r;
  }
  r.passed = true;
  r.measured = worst;
  r.message = "held at all " + std::to_string(checked) + " samples (max |" + e.condition.signal + "| " + Number(worst) + ")";
  return r;
}

ExpectationResult Metric(const Scenario& scenario, const Expectation& e, const RunResult& run) {
  ExpectationResult r;
  const Window w = Extract(run, e.from_s, e.to_s);
  if (w.t.empty()) {
    r.message = "no samples in the window";
    return r;
  }
  const double reference = ReferenceAt(scenario, &e, e.from_s, w.x.front());
  const MetricOut m = ComputeMetric(e.metric, w, reference, LimitOf(scenario));
  const double threshold = DisplayThreshold(e.metric, e.condition.value);
  r.measured = m.value;
  r.unit = m.unit;
  r.passed = Compare(m.value, e.condition.op, threshold);
  r.message = e.metric + " " + Number(m.value) + " " + m.unit + ", expected " + e.condition.op + " " + Number(threshold) +
              " " + m.unit;
  if (w.cut_short) r.message += " (the run ended before the window did)";
  return r;
}

ExpectationResult Serial(const Expectation& e, const RunResult& run) {
  ExpectationResult r;
  const std::regex re(e.pattern, std::regex::ECMAScript);
  for (const SerialLine& line : SplitLines(run.serial_from_firmware)) {
    const double t = double(line.cycle.count) / kMegaCpuHz;
    if (t < e.from_s - 1e-12 || (e.to_s && t > *e.to_s + 1e-12)) continue;
    if (std::regex_search(line.text, re)) {
      const bool want = e.kind == Expectation::Kind::kSerialSeen;
      r.passed = want;
      r.message = (want ? "seen at " : "seen, unwanted, at ") + Number(t) + " s: \"" + line.text + "\"";
      return r;
    }
  }
  r.passed = e.kind == Expectation::Kind::kSerialNotSeen;
  r.message = std::string(r.passed ? "not seen, as expected" : "never seen") + " (/" + e.pattern + "/)";
  return r;
}

ExpectationResult EncoderLoss(const RunResult& run) {
  ExpectationResult r;
  const EncoderCheck& c = run.encoder_check;
  if (!c.available) {
    r.message = "the firmware's encoder counter could not be read";
    return r;
  }
  r.measured = double(c.mismatches);
  r.passed = c.mismatches == 0 && c.samples_checked > 0;
  if (c.mismatches > 0) {
    r.message = std::to_string(c.mismatches) + " of " + std::to_string(c.samples_checked) +
                " samples differ; first at " + Number(double(c.first_mismatch->count) / kMegaCpuHz) +
                " s: sent " + std::to_string(c.first_mismatch_sent) + ", firmware " +
                std::to_string(c.first_mismatch_firmware);
  } else {
    r.message = "counter equal to the count sent at all " + std::to_string(c.samples_checked) + " settled samples";
  }
  return r;
}

}  // namespace

bool IsFirmwareFault(Outcome outcome) {
  return outcome == Outcome::kCrashed || outcome == Outcome::kHung || outcome == Outcome::kWatchdogReset ||
         outcome == Outcome::kWallClockLimit || outcome == Outcome::kEmulatorError;
}

bool OutcomeExpected(const Scenario& scenario, Outcome outcome) {
  for (const Expectation& e : scenario.expectations) {
    if (e.kind == Expectation::Kind::kOutcome && e.outcome == OutcomeName(outcome)) return true;
  }
  return false;
}

std::vector<ExpectationResult> EvaluateExpectations(const Scenario& scenario, const RunResult& run) {
  std::vector<ExpectationResult> results;
  for (const Expectation& e : scenario.expectations) {
    ExpectationResult r;
    switch (e.kind) {
      case Expectation::Kind::kBound: r = Bound(e, run); break;
      case Expectation::Kind::kMetric: r = Metric(scenario, e, run); break;
      case Expectation::Kind::kSerialSeen:
      case Expectation::Kind::kSerialNotSeen: r = Serial(e, run); break;
      case Expectation::Kind::kNoEncoderLoss: r = EncoderLoss(run); break;
      case Expectation::Kind::kNoWatchdogReset:
        r.measured = double(run.watchdog_resets);
        r.passed = run.watchdog_resets == 0;
        r.message = std::to_string(run.watchdog_resets) + " watchdog resets";
        break;
      case Expectation::Kind::kOutcome: {
        const std::string actual(OutcomeName(run.outcome));
        r.passed = actual == e.outcome;
        r.message = "outcome " + actual + (run.detail.empty() ? "" : " (" + run.detail + ")") + ", expected " + e.outcome;
        break;
      }
    }
    r.name = e.name;
    r.source_line = e.source_line;
    results.push_back(std::move(r));
  }
  return results;
}

std::vector<MetricValue> SummaryMetrics(const Scenario& scenario, const RunResult& run) {
  const double from_s = LastRelease_s(run);
  const Window w = Extract(run, from_s, std::nullopt);
  if (w.t.empty()) return {};
  const double reference = ReferenceAt(scenario, nullptr, from_s, w.x.front());
  struct Row {
    const char* metric;
    const char* name;
  };
  static constexpr Row kRows[] = {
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
  std::vector<MetricValue> out;
  out.push_back({"window_start_s", from_s});
  out.push_back({"reference_m", reference});
  for (const Row& row : kRows) out.push_back({row.name, ComputeMetric(row.metric, w, reference, LimitOf(scenario)).value});
  return out;
}

int ExitCodeFor(const Scenario& scenario, const RunResult& run, const std::vector<ExpectationResult>& results) {
  if (IsFirmwareFault(run.outcome) && !OutcomeExpected(scenario, run.outcome)) return 3;
  for (const ExpectationResult& r : results) {
    if (!r.passed) return 1;
  }
  return 0;
}

}  // namespace cosim
