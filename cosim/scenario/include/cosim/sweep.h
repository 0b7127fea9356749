#pragma once
// A scenario with a `sweep:` is several independent runs, one per value of
// the swept parameter; this turns it into those runs' scenarios, and checks
// the sweep's trends (a metric growing with the value) across their results.
#include <string>
#include <vector>

#include "cosim/scenario.h"
#include "cosim/verdict.h"

namespace cosim {

struct SweepPoint {
  Scenario scenario;  // the sweep removed, its value applied
  // "2-setpoint_m=0.25": the 1-based index (zero-padded to the count's
  // digits), the stored name's last part and the value's shortest exact text;
  // unique within the sweep. "" without a sweep. For the other kinds the value
  // is a firmware file's stem, a seed's digits, or serial text with anything
  // but letters, digits and . - + _ made '_': "1-firmware=pendulum_firmware_kp27",
  // "2-seed=7", "3-serial_write=30.5".
  std::string label;
  // The value's text as the reports show it (SweepValue::text), for the kinds
  // other than numbers; "" for a number, whose label is exact already.
  std::string value_text;
};

// One point per value, in the order listed; a scenario without a sweep is
// one point with an empty label. Throws std::invalid_argument for a stored
// parameter name it cannot apply (the loader only produces ones it can).
std::vector<SweepPoint> ExpandSweep(const Scenario& scenario);

// Gives a run of the sweep its value: ApplyParameter for a number; the seed,
// the firmware file, or the swept serial_write step's `${value}`s for the others.
void ApplySweepValue(Scenario& scenario, const Sweep& sweep, const SweepValue& value);

// Sets a parameter by its stored name (ResolvedParameter::stored), before the
// run: "plant.<engine name>", "sensors.<engine name>", "model.setpoint_m",
// "model.force_limit_n", "model.gains.<g>", "initial.<field>".
void ApplyParameter(Scenario& scenario, const std::string& stored_name, double value);
// The value a run of `scenario` would use for a parameter by its stored name
// (the preset's or rig file's, overridden by the scenario's): what a Monte
// Carlo's relative widths are relative to. Throws like ApplyParameter.
double ParameterValue(const Scenario& scenario, const std::string& stored_name);

// The summary metric (SummaryMetrics) an expectation's metric name means:
// "overshoot" -> "overshoot_percent". Empty if none.
std::string SummaryMetricName(const std::string& metric);

// Each trend of the sweep checked over the runs' summary metrics
// (metrics_per_run[i] belongs to sweep.values[i]).
std::vector<ExpectationResult> EvaluateTrends(const Sweep& sweep,
                                              const std::vector<std::vector<MetricValue>>& metrics_per_run);

// Each limit of the sweep checked over the runs' outcomes (OutcomeName's text;
// outcome_per_run[i] belongs to sweep.values[i]).
std::vector<ExpectationResult> EvaluateLimits(const Sweep& sweep, const std::vector<std::string>& outcome_per_run);

}  // namespace cosim
