#include "cosim/monte_carlo.h"

#include <boost/math/distributions/normal.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "cosim/compare_op.h"
#include "cosim/scenario_parameters.h"
#include "cosim/sweep.h"
#include "cosim/report_text.h"

namespace cosim {
namespace {

// The stream the parameter draws take from a run's seed; the engine's noise
// sources use their own streams of the same seed (plant/rng.h).
constexpr std::uint64_t kParameterStream = 0x4D43'5041'5241'4D53ull;  // "MCPARAMS"

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

double MetricOf(const std::vector<MetricValue>& metrics, const std::string& name) {
  for (const MetricValue& m : metrics) {
    if (m.name == name) return m.value;
  }
  return std::nan("");
}

}  // namespace

std::uint64_t MonteCarloRunSeed(std::uint64_t scenario_seed, std::uint32_t run_number) {
  return SplitMix64(SplitMix64(scenario_seed) ^ (std::uint64_t(run_number) * 0xD1B54A32D192ED03ull));
}

double DrawParameter(const MonteCarloParameter& p, double nominal, plant::Rng& rng) {
  using Kind = MonteCarloParameter::Kind;
  double v = 0.0;
  if (p.kind == Kind::kChoice) {
    // Uniform01 < 1, so the index stays below the count.
    v = p.choices[std::size_t(rng.Uniform01() * double(p.choices.size()))];
  } else if (p.kind == Kind::kUniform) {
    const double mean = p.mean.value_or(nominal);
    const double half = p.half_width_relative ? p.half_width * std::abs(mean) : p.half_width;
    const double lo = p.low.value_or(mean - half), hi = p.high.value_or(mean + half);
    v = rng.Uniform(lo, hi);
  } else {
    const double mean = p.mean.value_or(nominal);
    const double sigma = p.sigma_relative ? p.sigma * std::abs(mean) : p.sigma;
    for (int attempt = 0;; ++attempt) {
      v = rng.Normal(mean, sigma);
      if (p.integer) v = std::round(v);
      if (InRange(v, p.min, p.max, p.min_exclusive)) break;
      if (attempt == 10000) {
        throw std::invalid_argument("monte_carlo: " + p.yaml_name + ": 10000 normal draws around " + VerdictNumber(mean) +
                                    " all outside its range");
      }
    }
  }
  if (p.integer) v = std::round(v);
  // A uniform or choice draw is what was asked for: outside the range it is
  // an error, not silently moved (the loader checks absolute bounds; a
  // relative width only meets its nominal value here).
  if (!InRange(v, p.min, p.max, p.min_exclusive)) {
    throw std::invalid_argument("monte_carlo: " + p.yaml_name + ": drew " + VerdictNumber(v) + ", outside its range " + "[" +
                                VerdictNumber(p.min) + ", " + VerdictNumber(p.max) + "] (a width too large for its nominal value " +
                                VerdictNumber(nominal) + "?)");
  }
  return v;
}

MonteCarloPoint PlanMonteCarloRun(const Scenario& scenario, std::uint32_t run_number) {
  if (!scenario.monte_carlo) throw std::invalid_argument("the scenario has no monte_carlo section");
  const MonteCarlo& mc = *scenario.monte_carlo;
  if (run_number < 1 || run_number > mc.runs) {
    throw std::invalid_argument("expected a Monte Carlo run number in 1.." + std::to_string(mc.runs) + ", got " +
                                std::to_string(run_number));
  }
  MonteCarloPoint p;
  p.run_number = run_number;
  p.seed = MonteCarloRunSeed(scenario.seed, run_number);
  std::string number = std::to_string(run_number);
  number.insert(0, std::to_string(mc.runs).size() - number.size(), '0');
  p.label = "mc" + number;
  p.scenario = scenario;
  p.scenario.monte_carlo.reset();
  p.scenario.seed = p.seed;  // every noise source of the run follows it
  plant::Rng rng(p.seed, kParameterStream);
  // Nominal values come from the scenario as written, so one parameter's
  // draw never shifts another's reference.
  for (const MonteCarloParameter& param : mc.parameters) {
    const double value = DrawParameter(param, ParameterValue(scenario, param.parameter), rng);
    ApplyParameter(p.scenario, param.parameter, value);
    p.values.emplace_back(param.yaml_name, value);
  }
  return p;
}

std::vector<MonteCarloPoint> ExpandMonteCarlo(const Scenario& scenario) {
  std::vector<MonteCarloPoint> points;
  if (!scenario.monte_carlo) return points;
  for (std::uint32_t n = 1; n <= scenario.monte_carlo->runs; ++n) points.push_back(PlanMonteCarloRun(scenario, n));
  return points;
}

double ConfidenceZ(double confidence) {
  return boost::math::quantile(boost::math::normal(), 1.0 - (1.0 - confidence) / 2.0);
}

double WilsonLowerBound(std::uint64_t successes, std::uint64_t trials, double z) {
  if (trials == 0) return 0.0;
  const double n = double(trials), p = double(successes) / n, z2 = z * z;
  const double centre = p + z2 / (2.0 * n);
  const double spread = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  return std::max(0.0, (centre - spread) / (1.0 + z2 / n));
}

double EmpiricalQuantile(std::vector<double> values, double q) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const double h = (double(values.size()) - 1.0) * q;
  const std::size_t lo = std::size_t(std::floor(h));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  const double frac = h - double(lo);
  if (frac == 0.0) return values[lo];
  if (std::isinf(values[lo]) || std::isinf(values[hi])) return std::numeric_limits<double>::infinity();
  return values[lo] + frac * (values[hi] - values[lo]);
}

namespace {

// A rate check: the Wilson lower bound of the outcome's share.
MonteCarloCheck RateCheck(const MonteCarlo& mc, const MonteCarloRate& rate, const std::vector<MonteCarloRunInfo>& runs,
                          const std::vector<std::string>& outcomes, std::size_t n) {
  MonteCarloCheck c;
  c.result.name = rate.name;
  c.result.source_line = rate.source_line;
  c.result.unit = "%";
  std::uint64_t hits = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (outcomes[i] == rate.outcome) {
      ++hits;
    } else if (c.worst.size() < mc.worst_runs) {
      c.worst.push_back(WorstRun{runs[i].run_number, std::nan(""), outcomes[i]});
    }
  }
  const double bound = WilsonLowerBound(hits, n, ConfidenceZ(rate.confidence));
  c.result.measured = 100.0 * bound;
  c.result.passed = n > 0 && bound >= rate.rate;
  c.result.message = "outcome " + rate.outcome + " in " + std::to_string(hits) + " of " + std::to_string(n) +
                     " runs: rate >= " + VerdictNumber(100.0 * bound) + " % at " + VerdictNumber(100.0 * rate.confidence) +
                     " % confidence (Wilson), expected at least " + VerdictNumber(100.0 * rate.rate) + " %";
  return c;
}

// A quantile check of a metric; the worst runs are those furthest on the
// failing side of the bound.
MonteCarloCheck QuantileCheck(const MonteCarlo& mc, const MonteCarloQuantile& quantile,
                              const std::vector<MonteCarloRunInfo>& runs, const std::vector<std::string>& outcomes,
                              const std::vector<std::vector<MetricValue>>& metrics, std::size_t n) {
  MonteCarloCheck c;
  c.result.name = quantile.name;
  c.result.source_line = quantile.source_line;
  const std::string summary = SummaryMetricName(quantile.metric);
  c.result.unit = summary.substr(summary.find('_', quantile.metric.size()) + 1);
  std::vector<double> values;
  std::vector<std::size_t> order;
  bool missing = false;
  for (std::size_t i = 0; i < n; ++i) {
    const double v = MetricOf(metrics[i], summary);
    if (std::isnan(v)) {
      missing = true;
      continue;
    }
    values.push_back(v);
    order.push_back(i);
  }
  const double q = EmpiricalQuantile(values, quantile.quantile);
  c.result.measured = q;
  c.result.passed = !missing && !values.empty() && Compare(quantile.op, q, quantile.bound);
  // Worst: the runs furthest on the failing side of the bound.
  const bool high_is_bad = quantile.op == CompareOp::kBelow || quantile.op == CompareOp::kAtMost;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const double va = MetricOf(metrics[a], summary), vb = MetricOf(metrics[b], summary);
    return high_is_bad ? va > vb : va < vb;
  });
  for (std::size_t k = 0; k < order.size() && k < mc.worst_runs; ++k) {
    c.worst.push_back(WorstRun{runs[order[k]].run_number, MetricOf(metrics[order[k]], summary), outcomes[order[k]]});
  }
  char q_text[32];
  std::snprintf(q_text, sizeof q_text, "%g", quantile.quantile);
  c.result.message = quantile.metric + " quantile " + q_text + " over " + std::to_string(values.size()) +
                     " runs: " + VerdictNumber(q) + " " + c.result.unit + ", expected " + std::string(CompareSymbol(quantile.op)) + " " +
                     VerdictNumber(quantile.bound) + " " + c.result.unit +
                     (missing ? " (a run has no value for the metric)" : "");
  return c;
}

}  // namespace

std::vector<MonteCarloCheck> EvaluateMonteCarlo(const MonteCarlo& mc, const std::vector<MonteCarloRunInfo>& runs,
                                                const std::vector<std::string>& outcomes,
                                                const std::vector<std::vector<MetricValue>>& metrics) {
  std::vector<MonteCarloCheck> checks;
  const std::size_t n = std::min({runs.size(), outcomes.size(), metrics.size()});
  for (const MonteCarloRate& rate : mc.rates) checks.push_back(RateCheck(mc, rate, runs, outcomes, n));
  for (const MonteCarloQuantile& quantile : mc.quantiles) {
    checks.push_back(QuantileCheck(mc, quantile, runs, outcomes, metrics, n));
  }
  return checks;
}

}  // namespace cosim
