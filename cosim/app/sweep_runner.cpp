#include "sweep_runner.h"

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <thread>

#include "command.h"
#include "cosim/monte_carlo.h"
#include "cosim/sweep.h"

namespace cosim::app {
namespace {

RunOutcome RunOne(const PlannedRun& plan, const RunFunction& run) {
  RunOutcome out;
  try {
    out.result = run(plan);
  } catch (const std::exception& e) {
    out.error = MessageOf(e);
    out.error_exit_code = ExitCodeOf(e);
  }
  return out;
}

}  // namespace

std::vector<PlannedRun> PlanRuns(const Scenario& scenario, const std::string& file_stem, std::uint32_t mc_only_run) {
  std::vector<PlannedRun> plans;
  if (scenario.monte_carlo) {
    std::vector<MonteCarloPoint> points;
    if (mc_only_run != 0) {
      if (mc_only_run > scenario.monte_carlo->runs) {
        throw std::invalid_argument(scenario.source_file.string() + ": expected a run number in 1.." +
                                    std::to_string(scenario.monte_carlo->runs) + " for --mc-run, got " +
                                    std::to_string(mc_only_run));
      }
      points.push_back(PlanMonteCarloRun(scenario, mc_only_run));
    } else {
      points = ExpandMonteCarlo(scenario);
    }
    for (MonteCarloPoint& p : points) {
      PlannedRun plan;
      plan.scenario = std::move(p.scenario);
      plan.label = p.label;
      plan.file_stem = file_stem + "-" + p.label;
      plan.mc_run = p.run_number;
      plan.mc_seed = p.seed;
      plan.mc_values = std::move(p.values);
      plans.push_back(std::move(plan));
    }
    return plans;
  }
  if (mc_only_run != 0)
    throw std::invalid_argument(scenario.source_file.string() +
                                ": expected a `monte_carlo` section for --mc-run, got none");
  for (SweepPoint& p : ExpandSweep(scenario)) {
    PlannedRun plan;
    plan.file_stem = p.label.empty() ? file_stem : file_stem + "-" + p.label;
    plan.scenario = std::move(p.scenario);
    plan.label = std::move(p.label);
    plan.sweep_value = std::move(p.value_text);
    plans.push_back(std::move(plan));
  }
  return plans;
}

std::vector<RunOutcome> RunAll(const std::vector<PlannedRun>& plans, unsigned jobs, const RunFunction& run) {
  std::vector<RunOutcome> outcomes(plans.size());
  if (jobs == 0) jobs = std::max(1u, std::thread::hardware_concurrency());
  jobs = std::min<unsigned>(jobs, unsigned(plans.size()));
  if (jobs <= 1) {
    for (std::size_t i = 0; i < plans.size(); ++i) outcomes[i] = RunOne(plans[i], run);
    return outcomes;
  }
  // Each worker takes the next plan; the runs share nothing but this index
  // and write only their own slot.
  std::atomic<std::size_t> next{0};
  std::vector<std::jthread> workers;
  for (unsigned w = 0; w < jobs; ++w) {
    workers.emplace_back([&] {
      for (std::size_t i = next++; i < plans.size(); i = next++) outcomes[i] = RunOne(plans[i], run);
    });
  }
  workers.clear();  // joins
  return outcomes;
}

}  // namespace cosim::app
