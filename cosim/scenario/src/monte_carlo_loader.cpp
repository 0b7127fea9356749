// `monte_carlo:` (monte_carlo_config.h): runs, the varied parameters with
// their distributions, and the statistical expectations across the runs.
#include <algorithm>
#include <cmath>

#include "cosim/compare_op.h"
#include "cosim/math_constants.h"
#include "cosim/scenario_parameters.h"
#include "cosim/sweep.h"
#include "loader_sections.h"

namespace cosim::detail {
namespace {

// Every run is planned (a Scenario each) before any runs: a bound on memory.
constexpr std::uint64_t kMaxRuns = 100'000;

bool IsPercent(const YAML::Node& node) { return node.IsScalar() && node.Scalar().find('%') != std::string::npos; }

// A fraction written as a percentage ("99 %") or a plain number in [0, 1].
double ReadFraction(const YamlContext& ctx, const YAML::Node& node, const std::string& field, bool open_interval) {
  const double v = IsPercent(node) ? ReadQuantity(ctx, node, field, Dimension::kPercent) / 100.0
                                   : ReadQuantity(ctx, node, field, Dimension::kDimensionless);
  const bool ok = open_interval ? v > 0.0 && v < 1.0 : v >= 0.0 && v <= 1.0;
  if (!ok) {
    ctx.Fail(node, "expected a fraction " +
                       std::string(open_interval ? "in (0, 1) (0 % < c < 100 %)" : "in [0, 1] (0 % to 100 %)") +
                       " for " + Backticked(field) + ", got " + node.Scalar());
  }
  return v;
}

// A width: the parameter's quantity (stored unit), or a percentage of the
// nominal value. Returns the value and whether it is relative.
std::pair<double, bool> ReadWidth(const YamlContext& ctx, const YAML::Node& node, const std::string& field,
                                  const ResolvedParameter& r) {
  if (IsPercent(node)) {
    const double pct = ReadQuantity(ctx, node, field, Dimension::kPercent);
    if (!(pct >= 0.0))
      ctx.Fail(node, "expected a percentage >= 0 % for " + Backticked(field) + ", got " + node.Scalar());
    return {pct / 100.0, true};
  }
  const double v = ReadQuantity(ctx, node, field, r.dimension) * r.store_scale;
  if (!(v >= 0.0)) ctx.Fail(node, "expected a width >= 0 for " + Backticked(field) + ", got " + node.Scalar());
  return {v, false};
}

// A dimensionless parameter (a probability) may also be written as a percentage.
double ReadValue(const YamlContext& ctx, const YAML::Node& node, const std::string& field, const ResolvedParameter& r) {
  if (r.dimension == Dimension::kDimensionless && !r.integer && IsPercent(node)) {
    const double v = ReadQuantity(ctx, node, field, Dimension::kPercent) / 100.0;
    if (!InRange(v, r.min, r.max, r.min_exclusive)) {
      ctx.Fail(node, "expected a value " + DescribeRange(r.min, r.max, r.min_exclusive, r.dimension) + " for " +
                         Backticked(field) + ", got " + node.Scalar());
    }
    return v * r.store_scale;
  }
  return ReadParameterValue(ctx, node, field, r.dimension, r.min, r.max, r.min_exclusive, r.integer, r.store_scale);
}

void CheckStep(const YamlContext& ctx, const YAML::Node& param, const std::string& stored,
               const std::vector<TimedStep>& steps) {
  const auto step = ParseStepParameter(stored);
  if (!step) return;
  if (step->step_index >= steps.size() || !std::holds_alternative<DisturbStep>(steps[step->step_index].action)) {
    ctx.Fail(param, "expected a disturb step's parameter (the scenario has " + std::to_string(steps.size()) +
                        " steps) for a Monte Carlo parameter, got " + param.Scalar());
  }
}

// The parameter's distribution: normal, uniform (a range or mean +/- half width) or a choice.
void ReadDistribution(const YamlContext& ctx, const MapReader& map, const ResolvedParameter& r,
                      MonteCarloParameter& p) {
  if (map.Has("normal")) {
    p.kind = MonteCarloParameter::Kind::kNormal;
    const MapReader normal(ctx, map.Get("normal"), map.Field("normal"), {"mean", "sigma"});
    if (normal.Has("mean")) p.mean = ReadValue(ctx, normal.Get("mean"), normal.Field("mean"), r);
    std::tie(p.sigma, p.sigma_relative) =
        ReadWidth(ctx, normal.Require("sigma", "a standard deviation, e.g. `10 %` or `5 g`"), normal.Field("sigma"), r);
  } else if (map.Has("uniform")) {
    p.kind = MonteCarloParameter::Kind::kUniform;
    const YAML::Node u = map.Get("uniform");
    const std::string field = map.Field("uniform");
    if (u.IsSequence()) {
      if (u.size() != 2) ctx.Expected(u, "a range [low, high] for " + Backticked(field));
      p.low = ReadValue(ctx, u[0], field + "[0]", r);
      p.high = ReadValue(ctx, u[1], field + "[1]", r);
      if (!(*p.low <= *p.high))
        ctx.Fail(u, "expected low <= high in " + Backticked(field) + ", got " + u[0].Scalar() + " > " + u[1].Scalar());
    } else {
      const MapReader uniform(ctx, u, field, {"mean", "plus_minus"});
      if (uniform.Has("mean")) p.mean = ReadValue(ctx, uniform.Get("mean"), uniform.Field("mean"), r);
      std::tie(p.half_width, p.half_width_relative) = ReadWidth(
          ctx, uniform.Require("plus_minus", "a half width, e.g. `20 %` or `1 cm`"), uniform.Field("plus_minus"), r);
    }
  } else {
    p.kind = MonteCarloParameter::Kind::kChoice;
    const YAML::Node c = map.Get("choice");
    RequireList(ctx, c, map.Field("choice"));
    if (c.size() == 0) ctx.Expected(c, "at least one value for " + Backticked(map.Field("choice")));
    for (std::size_t i = 0; i < c.size(); ++i) {
      p.choices.push_back(ReadValue(ctx, c[i], map.Field("choice") + "[" + std::to_string(i) + "]", r));
    }
  }
}

MonteCarloParameter ReadParameter(const YamlContext& ctx, const YAML::Node& node, const std::string& path,
                                  const std::vector<TimedStep>& steps) {
  const MapReader map(ctx, node, path, {"parameter", "normal", "uniform", "choice"});
  MonteCarloParameter p;
  p.source_line = node.Mark().line + 1;
  const YAML::Node param = map.Require("parameter", "the dotted name of what to vary, e.g. plant.cart_mass");
  p.yaml_name = ReadString(ctx, param, map.Field("parameter"));
  if (SweepKindOf(p.yaml_name) != SweepKind::kNumber) {
    // A Monte Carlo draws numbers; the seed is its own (one per run).
    ctx.Expected(param, "a numeric parameter for " + Backticked(map.Field("parameter")) +
                            " (a Monte Carlo gives each run its own seed; firmware files and serial text are "
                            "`sweep:`'s to vary)");
  }
  const auto r = ResolveSweepParameter(p.yaml_name);
  if (!r)
    ctx.Expected(param,
                 "a parameter name (" + KnownSweepParameterNames() + ") for " + Backticked(map.Field("parameter")));
  p.parameter = r->stored;
  CheckStep(ctx, param, p.parameter, steps);
  p.min = r->min * r->store_scale;
  p.max = r->max * r->store_scale;
  p.min_exclusive = r->min_exclusive;
  p.integer = r->integer;
  const int kinds = int(map.Has("normal")) + int(map.Has("uniform")) + int(map.Has("choice"));
  if (kinds != 1) {
    ctx.Fail(node, "expected exactly one distribution (normal, uniform or choice) in " + map.Where() + ", got " +
                       std::to_string(kinds));
  }
  ReadDistribution(ctx, map, *r, p);
  return p;
}

std::string OperatorOf(const MapReader& map) {
  std::string found;
  for (const char* key : {"below", "at_most", "above", "at_least"}) {
    if (!map.Has(key)) continue;
    if (!found.empty())
      map.ctx().Fail(map.KeyMark(key),
                     "expected one comparison (below, at_most, above, at_least) in " + map.Where() + ", got a second");
    found = key;
  }
  if (found.empty()) {
    map.ctx().Fail(map.node(),
                   "expected a comparison (below, at_most, above, at_least) in " + map.Where() + ", got none");
  }
  return found;
}

// An `outcome` rate expectation; returns its name.
std::string ReadRate(const YamlContext& ctx, const MapReader& map, int line, MonteCarlo& mc) {
  MonteCarloRate rate;
  rate.source_line = line;
  rate.outcome = ReadChoice(ctx, map.Get("outcome"), map.Field("outcome"), OutcomeNames());
  rate.rate = ReadFraction(ctx, map.Require("rate_at_least", "a rate, e.g. `99 %`"), map.Field("rate_at_least"), false);
  if (map.Has("confidence")) rate.confidence = ReadFraction(ctx, map.Get("confidence"), map.Field("confidence"), true);
  for (const char* key : {"metric", "quantile", "below", "at_most", "above", "at_least"}) {
    if (map.Has(key))
      ctx.Fail(map.KeyMark(key), "expected no " + Backticked(key) + " with `outcome` in " + map.Where() + ", got one");
  }
  rate.name = map.Has("name")
                  ? ReadString(ctx, map.Get("name"), map.Field("name"))
                  : "outcome " + rate.outcome + " rate at least " + map.Get("rate_at_least").Scalar() + " (Wilson, " +
                        (map.Has("confidence") ? map.Get("confidence").Scalar() : "95 %") + ")";
  mc.rates.push_back(rate);
  return rate.name;
}

// A metric quantile expectation; returns its name.
std::string ReadQuantile(const YamlContext& ctx, const MapReader& map, int line, MonteCarlo& mc) {
  MonteCarloQuantile q;
  q.source_line = line;
  const YAML::Node m = map.Require("metric", "a metric, e.g. peak_angle (or `outcome` for a rate)");
  q.metric = ReadString(ctx, m, map.Field("metric"));
  const MetricSpec* spec = FindMetric(q.metric);
  if (spec == nullptr) {
    std::string known;
    for (const MetricSpec& s : Metrics()) known += (known.empty() ? "" : ", ") + std::string(s.name);
    ctx.Expected(m, "a metric (" + known + ") for " + Backticked(map.Field("metric")));
  }
  q.quantile =
      ReadFraction(ctx, map.Require("quantile", "a quantile in [0, 1], e.g. 0.99"), map.Field("quantile"), false);
  for (const char* key : {"rate_at_least", "confidence"}) {
    if (map.Has(key))
      ctx.Fail(map.KeyMark(key), "expected no " + Backticked(key) + " with `metric` in " + map.Where() + ", got one");
  }
  const std::string op = OperatorOf(map);
  q.op = *CompareOpFromKey(op);
  q.bound = ReadQuantity(ctx, map.Get(op), map.Field(op), spec->dimension);
  // The summary metrics keep angles in degrees (verdict.h); the rest are SI.
  if (SummaryMetricName(q.metric).ends_with("_deg")) q.bound *= kRadToDeg;
  q.name = map.Has("name")
               ? ReadString(ctx, map.Get("name"), map.Field("name"))
               : q.metric + " quantile " + map.Get("quantile").Scalar() + " " + op + " " + map.Get(op).Scalar();
  mc.quantiles.push_back(q);
  return q.name;
}

void ReadExpectation(const YamlContext& ctx, const YAML::Node& node, const std::string& path, MonteCarlo& mc,
                     std::vector<std::string>& names) {
  const MapReader map(ctx, node, path,
                      {"name", "outcome", "rate_at_least", "confidence", "metric", "quantile", "below", "at_most",
                       "above", "at_least"});
  const int line = node.Mark().line + 1;
  const std::string name = map.Has("outcome") ? ReadRate(ctx, map, line, mc) : ReadQuantile(ctx, map, line, mc);
  if (std::count(names.begin(), names.end(), name) > 0) {
    ctx.Fail(map.Has("name") ? map.Get("name") : node,
             "expected a name no other Monte Carlo expectation has (JUnit shows each once), got a second " +
                 Backticked(name));
  }
  names.push_back(name);
}

}  // namespace

void ReadMonteCarlo(const YamlContext& ctx, const YAML::Node& node, const std::vector<TimedStep>& steps,
                    MonteCarlo& mc) {
  const MapReader map(ctx, node, "monte_carlo", {"runs", "parameters", "expect", "worst_runs"});
  const YAML::Node runs = map.Require("runs", "the number of runs, e.g. 200");
  const std::uint64_t n = ReadUnsigned(ctx, runs, "monte_carlo.runs");
  if (n < 1 || n > kMaxRuns)
    ctx.Fail(runs, "expected 1 to " + std::to_string(kMaxRuns) + " runs for `monte_carlo.runs`, got " + runs.Scalar());
  mc.runs = std::uint32_t(n);
  if (map.Has("worst_runs")) {
    const std::uint64_t w = ReadUnsigned(ctx, map.Get("worst_runs"), "monte_carlo.worst_runs");
    if (w > 1000)
      ctx.Fail(map.Get("worst_runs"),
               "expected at most 1000 for `monte_carlo.worst_runs`, got " + map.Get("worst_runs").Scalar());
    mc.worst_runs = std::uint32_t(w);
  }
  if (map.Has("parameters")) {
    const YAML::Node list = map.Get("parameters");
    RequireList(ctx, list, "monte_carlo.parameters");
    for (std::size_t i = 0; i < list.size(); ++i) {
      MonteCarloParameter p = ReadParameter(ctx, list[i], "monte_carlo.parameters[" + std::to_string(i) + "]", steps);
      for (const MonteCarloParameter& other : mc.parameters) {
        if (other.parameter == p.parameter) {
          ctx.Fail(list[i]["parameter"],
                   "expected each parameter once in `monte_carlo.parameters`, got a second " + Backticked(p.yaml_name));
        }
      }
      mc.parameters.push_back(std::move(p));
    }
  }
  if (map.Has("expect")) {
    const YAML::Node list = map.Get("expect");
    RequireList(ctx, list, "monte_carlo.expect");
    std::vector<std::string> names;
    for (std::size_t i = 0; i < list.size(); ++i) {
      ReadExpectation(ctx, list[i], "monte_carlo.expect[" + std::to_string(i) + "]", mc, names);
    }
  }
}

}  // namespace cosim::detail
