#include "cosim/verdict.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <regex>

#include "cosim/compare_op.h"
#include "cosim/counter_check.h"
#include "cosim/math_constants.h"
#include "cosim/metrics.h"
#include "cosim/report_text.h"
#include "cosim/scenario_parameters.h"

namespace cosim {
namespace {

double WindowEnd(const Expectation& e) { return e.to_s.value_or(std::numeric_limits<double>::infinity()); }

bool InWindow(double t, double from_s, const std::optional<double>& to_s) {
  return !(t < from_s - 1e-12 || (to_s && t > *to_s + 1e-12));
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

}  // namespace

// Every metric over one window, fed its samples in order.
class WindowMeters {
 public:
  WindowMeters(double start_position_m, double reference)
      : reference_(reference),
        overshoot_({start_position_m, reference}),
        undershoot_({start_position_m, reference}),
        rise_({start_position_m, reference}),
        settling_({start_position_m, reference}),
        steady_(reference) {}

  void Add(const Sample& s) {
    const double t = s[kColTime_s];
    const double x = s[kColCartPosition_m];
    const double theta_rad = s[kColTheta_deg] / kRadToDeg;
    const double peak_force = std::max(std::abs(s[kColForceMin_n]), std::abs(s[kColForceMax_n]));
    overshoot_.Add(x);
    undershoot_.Add(x);
    rise_.Add(t, x);
    settling_.Add(t, x);
    steady_.Add(t, x);
    angle_.Add(theta_rad);
    force_.Add(peak_force);
    travel_.Add(x);
    fall_.Add(t, theta_rad);
    effort_.Add(t, s[kColForceAbsMean_n]);
  }

  // The part of a flat-out span inside this window [from_s, to_s].
  void AddSaturation(const SaturationSpan& span, double from_s, double to_s) {
    saturated_s_ += Overlap(span, from_s, to_s);
  }

  double reference() const noexcept { return reference_; }

  MetricOut Value(const std::string& name) const {
    if (name == "overshoot") return {overshoot_.value(), "%"};
    if (name == "undershoot") return {undershoot_.value(), "m"};
    if (name == "rise_time") return {rise_.value(), "s"};
    if (name == "settling_time") return {settling_.value(), "s"};
    if (name == "steady_state_error") return {steady_.value(), "m"};
    if (name == "peak_angle") return {angle_.value() * kRadToDeg, "deg"};
    if (name == "peak_force") return {force_.value(), "N"};
    if (name == "max_cart_travel") return {travel_.value(), "m"};
    if (name == "time_to_fall") return {fall_.value(), "s"};
    if (name == "control_effort") return {effort_.value(), "N s"};
    if (name == "saturation_time") return {saturated_s_, "s"};
    return {std::numeric_limits<double>::quiet_NaN(), ""};
  }

 private:
  double reference_;
  metrics::OvershootMeter overshoot_;
  metrics::UndershootMeter undershoot_;
  metrics::RiseTimeMeter rise_;
  metrics::SettlingMeter settling_;
  metrics::SteadyStateMeter steady_;
  metrics::PeakMeter angle_, force_;
  metrics::TravelMeter travel_;
  metrics::FallMeter fall_;
  metrics::EffortMeter effort_;
  double saturated_s_ = 0.0;
};

namespace {

// The threshold of a metric expectation in the metric's display unit.
double DisplayThreshold(const std::string& metric, double si_value) {
  return metric == "peak_angle" ? si_value * kRadToDeg : si_value;
}

// What a bound's message reports: the sample nearest its limit. An upper
// bound (below, at_most) its maximum, a lower bound (above, at_least) its
// minimum, abs_below the maximum |v|, abs_above the minimum |v|.
bool IsLowerBound(CompareOp op) {
  return op == CompareOp::kAbove || op == CompareOp::kAtLeast || op == CompareOp::kAbsAbove;
}
bool IsAbsBound(CompareOp op) { return op == CompareOp::kAbsBelow || op == CompareOp::kAbsAbove; }
double BoundValue(CompareOp op, double v) { return IsAbsBound(op) ? std::abs(v) : v; }
double BoundWorst(CompareOp op, double worst, double v) {
  const double value = BoundValue(op, v);
  return IsLowerBound(op) ? std::min(worst, value) : std::max(worst, value);
}
std::string BoundWorstName(CompareOp op, const std::string& signal) {
  const std::string what = IsAbsBound(op) ? "|" + signal + "|" : signal;
  return (IsLowerBound(op) ? "min " : "max ") + what;
}

ExpectationResult EndStopHits(const Expectation& e, std::uint64_t hits, const std::vector<EndStopHit>& first) {
  ExpectationResult r;
  r.measured = double(hits);
  r.passed = hits <= e.max_end_stop_hits;
  r.message = std::to_string(hits) + (hits == 1 ? " end-stop hit" : " end-stop hits") + ", expected at most " +
              std::to_string(e.max_end_stop_hits);
  if (hits > 0) r.message += "; " + ListEndStopHits(hits, first);
  return r;
}

// The counter check in the firmware's convention (counter_check.h): a
// convention that does not fit is a scale/sign mismatch, not lost edges.
// An encoder_stuck fault changes the pins by itself: a decoder that counts
// them right can then differ from the plant's count, and the message says so.
ExpectationResult EncoderLoss(const Scenario& scenario, const RunResult& run) {
  const std::string& symbol = scenario.recording.encoder_counter_symbol;
  ExpectationResult r;
  const EncoderCheck& c = run.encoder_check;
  const CounterVerdict v = JudgeCounter(c, run.encoder_edges_sent, symbol.substr(0, symbol.find(':')), kMegaCpuHz);
  r.measured = double(c.mismatches);
  r.passed = v.passed;
  r.message = v.message;
  if (r.passed || c.mismatches == 0) return r;
  for (const TimedStep& step : scenario.steps) {
    const auto* fault = std::get_if<FaultStep>(&step.action);
    if (fault == nullptr || fault->kind != FaultKind::kEncoderChannelStuck) continue;
    r.message += "; the encoder_stuck fault at line " + std::to_string(step.source_line) +
                 " puts edges on the pins that the plant's count does not have (a decoder of the pins may be right)";
    break;
  }
  return r;
}

}  // namespace

bool IsFirmwareFault(Outcome outcome) {
  return outcome == Outcome::kCrashed || outcome == Outcome::kHung || outcome == Outcome::kWatchdogReset ||
         outcome == Outcome::kWallClockLimit || outcome == Outcome::kEmulatorError || outcome == Outcome::kInterrupted;
}

bool OutcomeExpected(const Scenario& scenario, Outcome outcome) {
  for (const Expectation& e : scenario.expectations) {
    if (e.kind == Expectation::Kind::kOutcome && e.outcome == OutcomeName(outcome)) return true;
  }
  return false;
}

// One expectation's check, as far as the recording has come.
struct VerdictBuilder::Check {
  const Expectation* e;
  std::optional<ExpectationResult> decided;  // a bound broken, a serial line matched
  // Bounds.
  std::optional<SampleColumn> column;
  std::size_t checked = 0;
  double worst = 0.0;  // the value nearest the limit so far (BoundWorst)
  // Metrics.
  std::optional<WindowMeters> window;
  // Serial lines.
  std::optional<std::regex> pattern;
  // End-stop hits in the window, the first few kept for the message.
  std::uint64_t end_stop_hits = 0;
  std::vector<EndStopHit> first_hits;
  // Flat-out spans that ended before the window's first sample made its meters.
  std::vector<SaturationSpan> early_spans;
};

VerdictBuilder::VerdictBuilder(const Scenario& scenario) : scenario_(scenario) {
  for (const Expectation& e : scenario_.expectations) {
    Check c{&e, {}, {}, 0, 0.0, {}, {}, 0, {}, {}};
    if (e.kind == Expectation::Kind::kBound) c.column = FindSampleColumn(e.condition.signal);
    if (e.kind == Expectation::Kind::kSerialSeen || e.kind == Expectation::Kind::kSerialNotSeen) {
      c.pattern.emplace(e.pattern, std::regex::ECMAScript);
    }
    checks_.push_back(std::move(c));
  }
}

VerdictBuilder::~VerdictBuilder() = default;

void VerdictBuilder::OnSample(const Sample& s) {
  const double t = s[kColTime_s];
  const bool held = s[kColHeld] != 0.0;
  // The summary counts from the last release: a release starts it afresh.
  if (samples_ > 0 && last_held_ && !held) {
    summary_.reset();
    summary_from_s_ = t;
  }
  ++samples_;
  last_held_ = held;
  end_s_ = t;
  if (!summary_) {
    const double x = s[kColCartPosition_m];
    summary_ = std::make_unique<WindowMeters>(x, ReferenceAt(scenario_, nullptr, summary_from_s_, x));
  }
  summary_->Add(s);

  for (Check& c : checks_) {
    const Expectation& e = *c.e;
    if (c.decided || !InWindow(t, e.from_s, e.to_s)) continue;
    if (e.kind == Expectation::Kind::kBound) {
      const double v = c.column ? s[*c.column] : std::numeric_limits<double>::quiet_NaN();
      c.worst = c.checked == 0 ? BoundValue(e.condition.op, v) : BoundWorst(e.condition.op, c.worst, v);
      ++c.checked;
      if (!Compare(e.condition.op, v, e.condition.value)) {
        ExpectationResult r;
        r.message = e.condition.signal + " = " + VerdictNumber(v) + " at " + VerdictNumber(t) + " s, expected " +
                    std::string(CompareSymbol(e.condition.op)) + " " + VerdictNumber(e.condition.value);
        r.measured = v;
        c.decided = std::move(r);
      }
    } else if (e.kind == Expectation::Kind::kMetric) {
      if (!c.window) {
        const double x = s[kColCartPosition_m];
        c.window.emplace(x, ReferenceAt(scenario_, &e, e.from_s, x));
        for (const SaturationSpan& span : c.early_spans) c.window->AddSaturation(span, e.from_s, WindowEnd(e));
        c.early_spans.clear();
      }
      c.window->Add(s);
    }
  }
}

void VerdictBuilder::OnEndStopHit(const EndStopHit& hit) {
  for (Check& c : checks_) {
    if (c.e->kind != Expectation::Kind::kEndStopHits || !InWindow(hit.t_s, c.e->from_s, c.e->to_s)) continue;
    ++c.end_stop_hits;
    if (c.first_hits.size() < EndStopLog::kKept) c.first_hits.push_back(hit);
  }
}

void VerdictBuilder::OnSaturationSpan(const SaturationSpan& span) {
  if (summary_) summary_->AddSaturation(span, summary_from_s_, std::numeric_limits<double>::infinity());
  for (Check& c : checks_) {
    if (c.e->kind != Expectation::Kind::kMetric) continue;
    if (c.window) {
      c.window->AddSaturation(span, c.e->from_s, WindowEnd(*c.e));
    } else if (Overlap(span, c.e->from_s, WindowEnd(*c.e)) > 0.0) {
      c.early_spans.push_back(span);
    }
  }
}

void VerdictBuilder::OnSerialFromFirmware(const SerialByte& b) {
  if (!line_open_) {
    line_cycle_ = b.cycle;
    line_.clear();
    line_open_ = true;
  }
  if (b.value != '\n') {
    line_.push_back(char(b.value));
    return;
  }
  if (!line_.empty() && line_.back() == '\r') line_.pop_back();
  line_open_ = false;
  OnSerialLine();
}

void VerdictBuilder::OnSerialLine() {
  const double t = double(line_cycle_.count) / kMegaCpuHz;
  for (Check& c : checks_) {
    if (c.decided || !c.pattern || !InWindow(t, c.e->from_s, c.e->to_s)) continue;
    if (!std::regex_search(line_, *c.pattern)) continue;
    ExpectationResult r;
    const bool want = c.e->kind == Expectation::Kind::kSerialSeen;
    r.passed = want;
    r.message = (want ? "seen at " : "seen, unwanted, at ") + VerdictNumber(t) + " s: \"" + line_ + "\"";
    c.decided = std::move(r);
  }
}

// The verdict of a check that no sample or line decided while the run went.
ExpectationResult VerdictBuilder::AtEnd(const Check& c, const RunResult& run) const {
  const Expectation& e = *c.e;
  ExpectationResult r;
  switch (e.kind) {
    case Expectation::Kind::kBound:
      if (c.checked == 0) {
        r.message = "no samples in the window (the run ended at " + VerdictNumber(end_s_) + " s)";
      } else {
        r.passed = true;
        r.measured = c.worst;
        r.message = "held at all " + std::to_string(c.checked) + " samples (" +
                    BoundWorstName(e.condition.op, e.condition.signal) + " " + VerdictNumber(c.worst) + ")";
      }
      break;
    case Expectation::Kind::kMetric: {
      if (!c.window) {
        r.message = "no samples in the window";
        break;
      }
      const MetricOut m = c.window->Value(e.metric);
      const double threshold = DisplayThreshold(e.metric, e.condition.value);
      r.measured = m.value;
      r.unit = m.unit;
      r.passed = Compare(e.condition.op, m.value, threshold);
      r.message = e.metric + " " + VerdictNumber(m.value) + " " + m.unit + ", expected " +
                  std::string(CompareSymbol(e.condition.op)) + " " + VerdictNumber(threshold) + " " + m.unit;
      if (e.to_s && end_s_ + 1e-9 < *e.to_s) r.message += " (the run ended before the window did)";
      break;
    }
    case Expectation::Kind::kSerialSeen:
    case Expectation::Kind::kSerialNotSeen:
      r.passed = e.kind == Expectation::Kind::kSerialNotSeen;
      r.message = std::string(r.passed ? "not seen, as expected" : "never seen") + " (/" + e.pattern + "/)";
      break;
    case Expectation::Kind::kNoEncoderLoss:
      r = EncoderLoss(scenario_, run);
      break;
    case Expectation::Kind::kNoWatchdogReset:
      r.measured = double(run.watchdog_resets);
      r.passed = run.watchdog_resets == 0;
      r.message = std::to_string(run.watchdog_resets) + " watchdog resets";
      break;
    case Expectation::Kind::kEndStopHits:
      r = EndStopHits(e, c.end_stop_hits, c.first_hits);
      break;
    case Expectation::Kind::kOutcome: {
      const std::string actual(OutcomeName(run.outcome));
      r.passed = actual == e.outcome;
      r.message = "outcome " + actual + (run.detail.empty() ? "" : " (" + run.detail + ")") + ", expected " + e.outcome;
      break;
    }
  }
  return r;
}

std::vector<ExpectationResult> VerdictBuilder::Expectations(const RunResult& run) {
  if (line_open_) {  // the last line, unterminated
    line_open_ = false;
    OnSerialLine();
  }
  std::vector<ExpectationResult> results;
  for (const Check& c : checks_) {
    const Expectation& e = *c.e;
    ExpectationResult r = c.decided ? *c.decided : AtEnd(c, run);
    r.name = e.name;
    r.source_line = e.source_line;
    results.push_back(std::move(r));
  }
  return results;
}

std::vector<MetricValue> VerdictBuilder::Summary() const {
  if (!summary_) return {};
  std::vector<MetricValue> out;
  out.push_back({"window_start_s", summary_from_s_});
  out.push_back({"reference_m", summary_->reference()});
  for (const metrics::SummaryMetric& row : metrics::kSummaryMetrics) {
    out.push_back({row.name, summary_->Value(row.metric).value});
  }
  return out;
}

namespace {

// The builder that saw the run, or one fed the run's kept recording now.
std::shared_ptr<VerdictBuilder> VerdictOf(const Scenario& scenario, const RunResult& run) {
  if (auto live = std::dynamic_pointer_cast<VerdictBuilder>(run.live_sink)) return live;
  auto replay = std::make_shared<VerdictBuilder>(scenario);
  for (const Sample& s : run.samples) replay->OnSample(s);
  for (const SerialByte& b : run.serial_from_firmware) replay->OnSerialFromFirmware(b);
  for (const EndStopHit& hit : run.end_stops.first) replay->OnEndStopHit(hit);  // all of them: keep_samples
  for (const SaturationSpan& span : run.saturation_spans) replay->OnSaturationSpan(span);
  return replay;
}

}  // namespace

std::vector<ExpectationResult> EvaluateExpectations(const Scenario& scenario, const RunResult& run) {
  return VerdictOf(scenario, run)->Expectations(run);
}

std::vector<MetricValue> SummaryMetrics(const Scenario& scenario, const RunResult& run) {
  return VerdictOf(scenario, run)->Summary();
}

int ExitCodeFor(const Scenario& scenario, const RunResult& run, const std::vector<ExpectationResult>& results) {
  if (run.outcome == Outcome::kInterrupted) return 128 + run.stop_signal;
  if (IsFirmwareFault(run.outcome) && !OutcomeExpected(scenario, run.outcome)) return 3;
  for (const ExpectationResult& r : results) {
    if (!r.passed) return 1;
  }
  return 0;
}

}  // namespace cosim
