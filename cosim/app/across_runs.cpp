#include "across_runs.h"

#include <cmath>
#include <cstdio>

#include "cosim/monte_carlo.h"
#include "cosim/sweep.h"
#include "verdict_printer.h"

namespace cosim::app {

void AddAcrossRunChecks(const Scenario& scenario, const std::vector<PlannedRun>& plans, const std::string& scenario_arg,
                        std::uint32_t mc_only_run, RunSet& set) {
  std::vector<std::vector<MetricValue>> metrics_per_run;
  std::vector<std::string> outcome_per_run;
  for (const RunReport& run : set.runs) {
    metrics_per_run.push_back(run.metrics);
    outcome_per_run.emplace_back(OutcomeName(run.outcome));
  }
  if (scenario.sweep) {
    set.trends = EvaluateTrends(*scenario.sweep, metrics_per_run);
    for (ExpectationResult& limit : EvaluateLimits(*scenario.sweep, outcome_per_run))
      set.trends.push_back(std::move(limit));
  }
  if (scenario.monte_carlo) {
    MonteCarloReport mc;
    mc.runs_total = scenario.monte_carlo->runs;
    mc.only_run = mc_only_run;
    mc.scenario_seed = scenario.seed;
    mc.command = "cosim run " + scenario_arg;
    for (const PlannedRun& plan : plans)
      mc.runs.push_back(MonteCarloRunInfo{plan.mc_run, plan.label, plan.mc_seed, plan.mc_values});
    // One run says nothing about rates or quantiles: --mc-run reproduces a run, the full set checks.
    if (mc_only_run == 0)
      mc.checks = EvaluateMonteCarlo(*scenario.monte_carlo, mc.runs, outcome_per_run, metrics_per_run);
    set.monte_carlo = std::move(mc);
  }
}

void PrintAcrossRunChecks(const RunSet& set) {
  if (!set.trends.empty()) {
    std::printf("\nsweep           %zu runs\n", set.runs.size());
    PrintExpectations(set.trends);
  }
  if (!set.monte_carlo) return;
  const MonteCarloReport& mc = *set.monte_carlo;
  if (mc.only_run != 0) {
    std::printf("\nmonte carlo     run %u of %u (seed %llu); no statistics checked for one run\n", mc.only_run,
                mc.runs_total, static_cast<unsigned long long>(mc.runs.empty() ? 0 : mc.runs.front().seed));
    return;
  }
  std::printf("\nmonte carlo     %zu runs, scenario seed %llu\n", mc.runs.size(),
              static_cast<unsigned long long>(mc.scenario_seed));
  for (const MonteCarloCheck& c : mc.checks) {
    PrintExpectations({c.result});
    for (const WorstRun& w : c.worst) {
      const MonteCarloRunInfo* info = nullptr;
      for (const MonteCarloRunInfo& r : mc.runs) {
        if (r.run_number == w.run_number) info = &r;
      }
      std::string values;
      if (info != nullptr) {
        for (const auto& [name, v] : info->values) {
          char buffer[96];
          std::snprintf(buffer, sizeof buffer, " %s=%.6g", name.c_str(), v);
          values += buffer;
        }
      }
      char value[48] = "";
      if (!std::isnan(w.value)) std::snprintf(value, sizeof value, " value %.6g,", w.value);
      std::printf("  worst run     %u:%s outcome %s, seed %llu,%s  (%s --mc-run %u)\n", w.run_number, value,
                  w.outcome.c_str(), static_cast<unsigned long long>(info ? info->seed : 0), values.c_str(),
                  mc.command.c_str(), w.run_number);
    }
  }
}

}  // namespace cosim::app
