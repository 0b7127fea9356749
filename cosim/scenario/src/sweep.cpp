#include "cosim/sweep.h"

#include "cosim/metrics.h"
#include "cosim/plant_config.h"
#include "cosim/scenario_parameters.h"
#include "cosim/report_text.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace cosim {
namespace {

std::string LastPart(const std::string& dotted) {
  const std::size_t dot = dotted.rfind('.');
  return dot == std::string::npos ? dotted : dotted.substr(dot + 1);
}

}  // namespace

void ApplyParameter(Scenario& s, const std::string& name, double value) {
  auto strip = [&name](std::string_view prefix) -> std::optional<std::string> {
    if (!name.starts_with(prefix)) return std::nullopt;
    return name.substr(prefix.size());
  };
  if (auto plant_field = strip("plant.")) {
    s.plant_overrides[*plant_field] = value;
  } else if (auto sensor_field = strip("sensors.")) {
    s.sensor_overrides[*sensor_field] = value;
  } else if (name == "model.setpoint_m") {
    s.model.setpoint_m = value;
  } else if (name == "model.force_limit_n") {
    s.model.force_limit_n = value;
  } else if (auto gain_name = strip("model.gains.")) {
    s.model.gains[*gain_name] = value;
  } else if (name == "initial.cart_position_m") {
    s.initial.cart_position_m = value;
  } else if (name == "initial.cart_velocity_m_per_s") {
    s.initial.cart_velocity_m_per_s = value;
  } else if (name == "initial.theta_rad") {
    s.initial.theta_rad = value;
  } else if (name == "initial.theta_rate_rad_per_s") {
    s.initial.theta_rate_rad_per_s = value;
  } else if (const auto step = ParseStepParameter(name); step && step->step_index < s.steps.size()) {
    auto* disturb = std::get_if<DisturbStep>(&s.steps[step->step_index].action);
    if (disturb == nullptr) throw std::invalid_argument("sweep: step of '" + name + "' is no disturb step");
    (step->field == "force_n" ? disturb->force_n : disturb->duration_s) = value;
  } else {
    throw std::invalid_argument("sweep: cannot set parameter '" + name + "'");
  }
}

double ParameterValue(const Scenario& s, const std::string& name) {
  auto strip = [&name](std::string_view prefix) -> std::optional<std::string> {
    if (!name.starts_with(prefix)) return std::nullopt;
    return name.substr(prefix.size());
  };
  if (auto rest = strip("plant.")) return PlantParameter(MakePlantParams(s.plant_preset, s.plant_overrides), *rest);
  if (auto rest = strip("sensors.")) return SensorParameter(MakeSensorParams(s.sensor_overrides), *rest);
  if (name == "model.setpoint_m") return s.model.setpoint_m;
  if (name == "model.force_limit_n") return s.model.force_limit_n;
  if (auto rest = strip("model.gains.")) {
    const auto it = s.model.gains.find(*rest);
    return it == s.model.gains.end() ? 0.0 : it->second;  // a missing gain is 0 (scenario.h)
  }
  if (name == "initial.cart_position_m") return s.initial.cart_position_m;
  if (name == "initial.cart_velocity_m_per_s") return s.initial.cart_velocity_m_per_s;
  if (name == "initial.theta_rad") return s.initial.theta_rad;
  if (name == "initial.theta_rate_rad_per_s") return s.initial.theta_rate_rad_per_s;
  if (const auto step = ParseStepParameter(name); step && step->step_index < s.steps.size()) {
    const auto* disturb = std::get_if<DisturbStep>(&s.steps[step->step_index].action);
    if (disturb == nullptr) throw std::invalid_argument("sweep: step of '" + name + "' is no disturb step");
    return step->field == "force_n" ? disturb->force_n : disturb->duration_s;
  }
  throw std::invalid_argument("sweep: cannot read parameter '" + name + "'");
}

namespace {

// A value's text as part of a file name: what a shell or a file system might
// read otherwise (a space, a slash, a newline) becomes '_'; the run's index
// keeps two values that map alike apart.
std::string FilenameSafe(std::string_view text) {
  constexpr std::size_t kMaxChars = 40;
  std::string out;
  for (const char c : text.substr(0, kMaxChars)) {
    const bool safe = std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '-' || c == '+' || c == '_';
    out += safe ? c : '_';
  }
  return out;
}

// The value as the run's label writes it: a number's shortest exact text, a
// firmware file's stem, a seed's digits, serial text made filename-safe.
std::string LabelValue(const Sweep& sweep, const SweepValue& value) {
  switch (sweep.kind) {
    case SweepKind::kNumber:
      return ShortestDouble(*value.number);
    case SweepKind::kSeed:
      return value.text;
    case SweepKind::kFirmware:
      return FilenameSafe(std::filesystem::path(value.text).stem().string());
    case SweepKind::kSerialText:
      break;
  }
  return FilenameSafe(value.text);
}

std::uint64_t SeedOf(const std::string& text) {
  std::uint64_t seed = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), seed);
  if (ec != std::errc{} || end != text.data() + text.size())
    throw std::invalid_argument("sweep: no seed '" + text + "'");
  return seed;
}

// Every `${value}` of the swept serial_write step becomes the value's text.
void FillSerialTemplate(Scenario& s, const std::string& parameter, const std::string& text) {
  const auto index = ParseSerialStepParameter(parameter);
  auto* serial = index && *index < s.steps.size() ? std::get_if<SerialWriteStep>(&s.steps[*index].action) : nullptr;
  if (serial == nullptr) throw std::invalid_argument("sweep: '" + parameter + "' names no serial_write step");
  std::string filled;
  for (std::size_t i = 0; i < serial->text.size();) {
    if (serial->text.compare(i, kSweptValuePlaceholder.size(), kSweptValuePlaceholder) == 0) {
      filled += text;
      i += kSweptValuePlaceholder.size();
    } else {
      filled += serial->text[i++];
    }
  }
  serial->text = std::move(filled);
}

}  // namespace

void ApplySweepValue(Scenario& s, const Sweep& sweep, const SweepValue& value) {
  switch (sweep.kind) {
    case SweepKind::kNumber:
      return ApplyParameter(s, sweep.parameter, *value.number);
    case SweepKind::kSeed:
      s.seed = SeedOf(value.text);
      return;
    case SweepKind::kFirmware:
      s.firmware = value.text;
      return;
    case SweepKind::kSerialText:
      return FillSerialTemplate(s, sweep.parameter, value.text);
  }
}

std::vector<SweepPoint> ExpandSweep(const Scenario& scenario) {
  if (!scenario.sweep) return {SweepPoint{scenario, "", ""}};
  std::vector<SweepPoint> points;
  const Sweep& sweep = *scenario.sweep;
  // The index makes a label unique even for a value listed twice; padded so
  // that the files list in sweep order.
  const int width = int(std::to_string(sweep.values.size()).size());
  for (std::size_t i = 0; i < sweep.values.size(); ++i) {
    const SweepValue& value = sweep.values[i];
    std::string index = std::to_string(i + 1);
    index.insert(0, std::size_t(width) - index.size(), '0');
    SweepPoint p{scenario, index + "-" + LastPart(sweep.parameter) + "=" + LabelValue(sweep, value),
                 sweep.kind == SweepKind::kNumber ? "" : value.text};
    p.scenario.sweep.reset();
    ApplySweepValue(p.scenario, sweep, value);
    points.push_back(std::move(p));
  }
  return points;
}

std::string SummaryMetricName(const std::string& metric) {
  for (const metrics::SummaryMetric& m : metrics::kSummaryMetrics) {
    if (metric == m.metric) return m.name;
  }
  return {};
}

namespace {
// The loader lets only sweeps whose every value is a number have trends and limits.
double NumberOf(const SweepValue& value) { return value.number.value_or(std::nan("")); }
}  // namespace

std::vector<ExpectationResult> EvaluateTrends(const Sweep& sweep,
                                              const std::vector<std::vector<MetricValue>>& metrics_per_run) {
  std::vector<ExpectationResult> results;
  for (const SweepTrend& trend : sweep.trends) {
    ExpectationResult r;
    r.name = trend.name;
    r.source_line = trend.source_line;
    const std::string summary = SummaryMetricName(trend.metric);
    r.unit = summary.substr(summary.find('_', trend.metric.size()) + 1);
    std::vector<double> values;
    for (const auto& run : metrics_per_run) {
      double v = std::nan("");
      for (const MetricValue& m : run) {
        if (m.name == summary) v = m.value;
      }
      values.push_back(v);
    }
    r.passed = values.size() >= 2;
    std::string list;
    for (std::size_t i = 0; i < values.size(); ++i) {
      list += (i == 0 ? "" : ", ") + VerdictNumber(values[i]);
      if (std::isnan(values[i])) r.passed = false;
      if (i == 0) continue;
      const bool ok = trend.increasing ? values[i] > values[i - 1] : values[i] < values[i - 1];
      if (!ok) r.passed = false;
    }
    r.message = trend.metric + " " + list + " " + r.unit + " for " + LastPart(sweep.parameter) + " = ";
    for (std::size_t i = 0; i < sweep.values.size(); ++i)
      r.message += (i == 0 ? "" : ", ") + VerdictNumber(NumberOf(sweep.values[i]));
    r.message += std::string(", expected strictly ") + (trend.increasing ? "increasing" : "decreasing");
    results.push_back(std::move(r));
  }
  return results;
}

std::vector<ExpectationResult> EvaluateLimits(const Sweep& sweep, const std::vector<std::string>& outcome_per_run) {
  std::vector<ExpectationResult> results;
  const std::size_t n = std::min(sweep.values.size(), outcome_per_run.size());
  for (const SweepLimit& limit : sweep.limits) {
    ExpectationResult r;
    r.name = limit.name;
    r.source_line = limit.source_line;
    r.unit = limit.unit;
    std::size_t first_other = 0;
    while (first_other < n && outcome_per_run[first_other] == limit.outcome) ++first_other;
    const std::string expected = ", expected the last in [" + VerdictNumber(limit.low) + ", " + VerdictNumber(limit.high) + "] " +
                                 limit.unit + " for " + LastPart(sweep.parameter);
    if (first_other == 0) {
      r.passed = false;
      r.message = "outcome " + outcome_per_run.front() + " already at the first value " +
                  VerdictNumber(NumberOf(sweep.values[0])) + " " + limit.unit + expected;
    } else if (first_other == n) {
      r.passed = false;
      r.message = "outcome " + limit.outcome + " at every value up to " + VerdictNumber(NumberOf(sweep.values[n - 1])) + " " +
                  limit.unit + " (the limit lies beyond the sweep)" + expected;
    } else {
      const double last = NumberOf(sweep.values[first_other - 1]);
      r.passed = last >= limit.low && last <= limit.high;
      r.message = "outcome " + limit.outcome + " up to " + VerdictNumber(last) + " " + limit.unit + " (" +
                  VerdictNumber(NumberOf(sweep.values[first_other])) + " " + limit.unit + ": " + outcome_per_run[first_other] +
                  ")" + expected;
    }
    results.push_back(std::move(r));
  }
  return results;
}

}  // namespace cosim
