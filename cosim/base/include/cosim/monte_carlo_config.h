#pragma once
// A scenario's `monte_carlo:` section as loaded (scenario_loader.cpp,
// monte_carlo_loader.cpp): how many runs, which parameters vary and how, and
// what must hold across the runs. Expanded into runs by monte_carlo.h.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cosim/compare_op_kind.h"

namespace cosim {

// One varied parameter, by its stored name (scenario_parameters.h's
// ResolvedParameter::stored, the same names a sweep varies). Values are in
// the stored unit; a relative width is a fraction of the run's nominal value
// (what the scenario without `monte_carlo:` would use).
struct MonteCarloParameter {
  enum class Kind { kNormal, kUniform, kChoice } kind = Kind::kNormal;
  std::string parameter;  // stored name, e.g. "plant.cart_pendulum.cart_mass_kg"
  std::string yaml_name;  // as written, for reports: "plant.cart_mass"
  // kNormal: mean (nullopt: the nominal value) and sigma, absolute or a
  // fraction of the mean. kUniform: [low, high] absolute, or mean +- half_width
  // (absolute or a fraction of the mean). kChoice: one of `choices`, equally likely.
  std::optional<double> mean;
  double sigma = 0.0;
  bool sigma_relative = false;
  std::optional<double> low, high;
  double half_width = 0.0;
  bool half_width_relative = false;
  std::vector<double> choices;
  // The parameter's allowed range (stored unit): a normal draw outside it is drawn again.
  double min = -1e308, max = 1e308;  // set by the loader; unbounded by default
  bool min_exclusive = false;
  bool integer = false;
  int source_line = 0;
};

// `{outcome: completed, rate_at_least: 99 %, confidence: 95 %}`: the lower end
// of the two-sided Wilson score interval at `confidence` of the share of runs
// with that outcome is at least `rate`.
struct MonteCarloRate {
  std::string name;
  std::string outcome;       // OutcomeName's text
  double rate = 0.0;         // fraction, 0..1
  double confidence = 0.95;  // fraction, in (0, 1)
  int source_line = 0;
};

// `{metric: peak_angle, quantile: 0.99, below: 5 deg}`: the empirical
// quantile (linear between order statistics, Hyndman-Fan type 7) of a summary
// metric over the runs compared with a bound.
struct MonteCarloQuantile {
  std::string name;
  std::string metric;                // as expectations name it: "peak_angle"
  double quantile = 0.5;             // in [0, 1]
  CompareOp op = CompareOp::kBelow;  // below, at_most, above or at_least
  double bound = 0.0;                // in the summary metric's unit (peak_angle_deg: deg)
  int source_line = 0;
};

struct MonteCarlo {
  std::uint32_t runs = 0;
  std::vector<MonteCarloParameter> parameters;
  std::vector<MonteCarloRate> rates;
  std::vector<MonteCarloQuantile> quantiles;
  std::uint32_t worst_runs = 5;  // how many worst runs each check lists
};

}  // namespace cosim
