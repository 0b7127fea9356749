#pragma once
// The names a scenario may use for recorded signals, metrics, gains and the
// initial state, each with its dimension, and the dotted names of the plant
// and sensor parameters (cosim/parameter_table.h): what the loader, the sweep
// and `set` steps share, so a name means the same thing everywhere.
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "cosim/parameter_table.h"
#include "cosim/scenario.h"
#include "cosim/units.h"

namespace cosim {

// A recorded signal: `yaml_name` in conditions, `column` the recording's
// column (cosim/sample.h), whose unit is SI * column_scale (theta_deg: 180/pi).
// Condition::value is stored in the column's unit.
struct SignalSpec {
  std::string_view yaml_name;  // "theta"
  std::string_view column;     // "theta_deg"
  Dimension dimension;
  double column_scale = 1.0;
};
std::span<const SignalSpec> Signals();
const SignalSpec* FindSignal(std::string_view yaml_name);

// A metric (metrics.h) as expectations name it.
struct MetricSpec {
  std::string_view name;  // "overshoot"
  Dimension dimension;    // of its value
};
std::span<const MetricSpec> Metrics();
const MetricSpec* FindMetric(std::string_view name);

// A parameter a `set` step or a sweep may change, by its dotted scenario name:
//   plant.<p>  sensors.encoder.<p>  sensors.sonar.<p>  model.setpoint
//   model.gains.<g>  model.force_limit  initial.<field>
// `stored` is "plant." or "sensors." + the engine's override name, or a
// model/initial field: "plant.cart_pendulum.cart_mass_kg",
// "sensors.encoder.edge_jitter_s", "model.setpoint_m", "model.gains.kp_angle",
// "initial.theta_rad"; the value is stored * store_scale like the overrides.
struct ResolvedParameter {
  std::string stored;
  Dimension dimension;
  double min;
  double max;
  bool min_exclusive;
  double store_scale = 1.0;
  bool integer = false;
};
std::optional<ResolvedParameter> ResolveParameter(std::string_view dotted_yaml_name);
// Every name ResolveParameter knows, for messages (gains listed as model.gains.<g>);
// without the initial.* names for a `set` step, which cannot change them.
enum class InitialNames { kListed, kLeftOut };
std::string KnownParameterNames(InitialNames initial = InitialNames::kListed);

// What only a sweep varies: a disturb step's size, by the step's index in
// `steps` (from 0): steps[K].disturb.force | steps[K].disturb.duration, stored
// as "steps[K].disturb.force_n" | "steps[K].disturb.duration_s".
struct StepParameter {
  std::size_t step_index;
  std::string field;  // "force_n" or "duration_s"
};
// Parses a stored name (ParseStepParameter("steps[3].disturb.force_n")) or a
// YAML one (with "force"/"duration"); nullopt for any other name.
std::optional<StepParameter> ParseStepParameter(std::string_view name);
// A serial_write step's text, by its index: "steps[K].serial_write" -> K
// (its `${value}` is what a sweep fills in); nullopt for any other name.
std::optional<std::size_t> ParseSerialStepParameter(std::string_view name);
// What a sweep parameter's name varies: "seed", "firmware",
// "steps[K].serial_write", or (any other name) a number.
SweepKind SweepKindOf(std::string_view name);
// The names of the kinds other than numbers, for a sweep's messages.
inline constexpr std::string_view kSweptTextNames = "steps[<index>].serial_write, seed, firmware";
// ResolveParameter, and the step parameters above.
std::optional<ResolvedParameter> ResolveSweepParameter(std::string_view dotted_yaml_name);
// KnownParameterNames and the step parameters, for a sweep's messages.
std::string KnownSweepParameterNames();

// "> 0 kg", "in [0, 1]" for messages, in SI.
std::string DescribeRange(double min, double max, bool min_exclusive, Dimension d);
bool InRange(double value, double min, double max, bool min_exclusive);

}  // namespace cosim
