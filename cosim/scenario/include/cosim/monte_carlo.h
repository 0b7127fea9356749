#pragma once
// A scenario with `monte_carlo:` (monte_carlo_config.h) is many independent
// runs, each with its own seed (so its own sensor noise) and its own draw of
// the varied parameters; this turns it into those runs and checks the
// statistics across their results (Wilson bounds on outcome rates, metric
// quantiles), naming the worst runs so each can be re-run alone.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "cosim/scenario.h"
#include "cosim/verdict.h"
#include "plant/rng.h"

namespace cosim {

// Run `run_number` (1-based)'s seed: a SplitMix64 mix of the scenario's seed
// and the number, so a run's seed does not depend on how many runs there are.
std::uint64_t MonteCarloRunSeed(std::uint64_t scenario_seed, std::uint32_t run_number);

struct MonteCarloPoint {
  Scenario scenario;  // monte_carlo removed, its seed and values applied
  std::string label;  // "mc07": the run number zero-padded to the count's digits
  std::uint32_t run_number = 0;
  std::uint64_t seed = 0;
  std::vector<std::pair<std::string, double>> values;  // yaml name -> value drawn (stored unit)
};

// Run `run_number` of the scenario's Monte Carlo alone (what --mc-run N runs);
// the same as ExpandMonteCarlo(scenario)[run_number - 1]. Throws
// std::invalid_argument for a number outside 1..runs.
MonteCarloPoint PlanMonteCarloRun(const Scenario& scenario, std::uint32_t run_number);
std::vector<MonteCarloPoint> ExpandMonteCarlo(const Scenario& scenario);

// One draw from `p` for a run whose nominal value is `nominal`. Normal draws
// outside the parameter's range are drawn again (a truncated normal).
double DrawParameter(const MonteCarloParameter& p, double nominal, plant::Rng& rng);

// The two-sided normal quantile for a confidence: 0.95 -> 1.959964.
double ConfidenceZ(double confidence);
// The lower end of the Wilson score interval for `successes` of `trials` at z.
double WilsonLowerBound(std::uint64_t successes, std::uint64_t trials, double z);
// The q-quantile of `values` (any order), linear between order statistics
// (Hyndman-Fan 7, numpy's default); +inf ("never") sorts last and an
// interpolation touching it is +inf. NaN for no values.
double EmpiricalQuantile(std::vector<double> values, double q);

// What the report says about a Monte Carlo.
struct MonteCarloRunInfo {
  std::uint32_t run_number = 0;
  std::string label;
  std::uint64_t seed = 0;
  std::vector<std::pair<std::string, double>> values;
};
struct WorstRun {
  std::uint32_t run_number = 0;
  double value = 0.0;  // the metric (quantile checks) or nan (rate checks: a run with another outcome)
  std::string outcome;
};
struct MonteCarloCheck {
  ExpectationResult result;
  std::vector<WorstRun> worst;  // worst first
};
struct MonteCarloReport {
  std::uint32_t runs_total = 0;  // the section's `runs`
  std::uint32_t only_run = 0;    // --mc-run N: N (no checks evaluated), else 0
  std::uint64_t scenario_seed = 0;
  std::string command;  // "cosim run <file>" for the reproduction lines
  std::vector<MonteCarloRunInfo> runs;
  std::vector<MonteCarloCheck> checks;
};

// The section's checks over the runs' outcomes (OutcomeName's text) and
// summary metrics, in run order.
std::vector<MonteCarloCheck> EvaluateMonteCarlo(const MonteCarlo& mc, const std::vector<MonteCarloRunInfo>& runs,
                                                const std::vector<std::string>& outcomes,
                                                const std::vector<std::vector<MetricValue>>& metrics);

}  // namespace cosim
