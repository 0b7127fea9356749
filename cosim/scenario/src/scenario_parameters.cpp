#include "cosim/scenario_parameters.h"
#include "cosim/math_constants.h"
#include "cosim/report_text.h"

#include <array>
#include <charconv>
#include <cstdio>
#include <limits>

namespace cosim {
namespace {

using D = Dimension;

// column: cosim/sample.h's CSV header names.
constexpr std::array kSignals{
    SignalSpec{"cart_position", "cart_position_m", D::kLength},
    SignalSpec{"cart_velocity", "cart_velocity_m_per_s", D::kVelocity},
    SignalSpec{"theta", "theta_deg", D::kAngle, kRadToDeg},
    SignalSpec{"theta_rate", "theta_rate_deg_per_s", D::kAngularVelocity, kRadToDeg},
    SignalSpec{"force", "force_n", D::kForce},
    SignalSpec{"bridge_voltage", "bridge_v", D::kVoltage},
    SignalSpec{"motor_current", "motor_current_a", D::kCurrent},
    SignalSpec{"duty", "duty", D::kDimensionless},
    SignalSpec{"encoder_count", "encoder_count_sent", D::kDimensionless},
    SignalSpec{"cart_disturbance", "disturbance_cart_n", D::kForce},
    SignalSpec{"pendulum_disturbance", "disturbance_pendulum_n", D::kForce},
};

constexpr std::array kMetrics{
    MetricSpec{"overshoot", D::kPercent},
    MetricSpec{"undershoot", D::kLength},
    MetricSpec{"rise_time", D::kTime},
    MetricSpec{"settling_time", D::kTime},
    MetricSpec{"steady_state_error", D::kLength},
    MetricSpec{"peak_angle", D::kAngle},
    MetricSpec{"peak_force", D::kForce},
    MetricSpec{"max_cart_travel", D::kLength},
    MetricSpec{"time_to_fall", D::kTime},
    MetricSpec{"control_effort", D::kImpulse},
    MetricSpec{"saturation_time", D::kTime},
};

constexpr std::array<std::string_view, 8> kGains{"kp_angle", "ki_angle", "kd_angle", "n_angle",
                                                 "kp_pos",   "ki_pos",   "kd_pos",   "n_pos"};

struct InitialField {
  std::string_view yaml_name;
  std::string_view stored;
  Dimension dimension;
};
constexpr std::array kInitial{
    InitialField{"cart_position", "cart_position_m", D::kLength},
    InitialField{"cart_velocity", "cart_velocity_m_per_s", D::kVelocity},
    InitialField{"theta", "theta_rad", D::kAngle},
    InitialField{"theta_rate", "theta_rate_rad_per_s", D::kAngularVelocity},
};

std::optional<ResolvedParameter> FromTable(std::span<const ParameterSpec> table, std::string_view prefix,
                                           std::string_view name) {
  for (const ParameterSpec& p : table) {
    if (p.yaml_name == name) {
      return ResolvedParameter{std::string(prefix) + std::string(p.stored_name),
                               p.dimension,
                               p.min,
                               p.max,
                               p.min_exclusive,
                               p.store_scale,
                               p.integer};
    }
  }
  return std::nullopt;
}

}  // namespace

std::span<const SignalSpec> Signals() { return kSignals; }
std::span<const MetricSpec> Metrics() { return kMetrics; }

const SignalSpec* FindSignal(std::string_view yaml_name) {
  for (const SignalSpec& s : kSignals) {
    if (s.yaml_name == yaml_name) return &s;
  }
  return nullptr;
}

const MetricSpec* FindMetric(std::string_view name) {
  for (const MetricSpec& m : kMetrics) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

std::optional<ResolvedParameter> ResolveParameter(std::string_view name) {
  auto strip = [&name](std::string_view prefix) {
    if (!name.starts_with(prefix)) return false;
    name.remove_prefix(prefix.size());
    return true;
  };
  if (strip("plant.")) return FromTable(PlantParameters(), "plant.", name);
  if (strip("sensors.encoder.")) return FromTable(EncoderParameters(), "sensors.", name);
  if (strip("sensors.sonar.")) return FromTable(SonarParameters(), "sensors.", name);
  if (strip("sensors.hand.")) return FromTable(HandParameters(), "sensors.", name);
  if (name == "model.setpoint") return ResolvedParameter{"model.setpoint_m", D::kLength, -kInf, kInf, false};
  if (name == "model.force_limit") {
    return ResolvedParameter{"model.force_limit_n", D::kForce, 0.0, kInf, true};
  }
  if (strip("model.gains.")) {
    for (std::string_view g : kGains) {
      if (g == name) {
        // Filter coefficients are rates (1/s) and must be positive.
        const bool filter = g.starts_with("n_");
        return ResolvedParameter{"model.gains." + std::string(g), D::kDimensionless, filter ? 0.0 : -kInf, kInf,
                                 filter};
      }
    }
    return std::nullopt;
  }
  if (strip("initial.")) {
    for (const InitialField& f : kInitial) {
      if (f.yaml_name == name) {
        return ResolvedParameter{"initial." + std::string(f.stored), f.dimension, -kInf, kInf, false};
      }
    }
  }
  return std::nullopt;
}

namespace {
// "steps[12]..." -> 12, with `name` left at what follows the `]`.
std::optional<std::size_t> TakeStepIndex(std::string_view& name) {
  constexpr std::string_view kPrefix = "steps[";
  if (!name.starts_with(kPrefix)) return std::nullopt;
  name.remove_prefix(kPrefix.size());
  std::size_t index = 0;
  const auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), index);
  if (ec != std::errc{} || end == name.data() || end == name.data() + name.size() || *end != ']') return std::nullopt;
  name.remove_prefix(std::size_t(end - name.data()) + 1);
  return index;
}
}  // namespace

std::optional<StepParameter> ParseStepParameter(std::string_view name) {
  const auto index = TakeStepIndex(name);
  constexpr std::string_view kDisturb = ".disturb.";
  if (!index || !name.starts_with(kDisturb)) return std::nullopt;
  name.remove_prefix(kDisturb.size());
  if (name == "force" || name == "force_n") return StepParameter{*index, "force_n"};
  if (name == "duration" || name == "duration_s") return StepParameter{*index, "duration_s"};
  return std::nullopt;
}

std::optional<std::size_t> ParseSerialStepParameter(std::string_view name) {
  const auto index = TakeStepIndex(name);
  if (!index || name != ".serial_write") return std::nullopt;
  return index;
}

SweepKind SweepKindOf(std::string_view name) {
  if (name == "seed") return SweepKind::kSeed;
  if (name == "firmware") return SweepKind::kFirmware;
  if (ParseSerialStepParameter(name)) return SweepKind::kSerialText;
  return SweepKind::kNumber;
}

std::optional<ResolvedParameter> ResolveSweepParameter(std::string_view name) {
  const bool yaml_step_name = name.ends_with(".force") || name.ends_with(".duration");
  if (const auto step = ParseStepParameter(name); step && yaml_step_name) {
    const std::string stored = "steps[" + std::to_string(step->step_index) + "].disturb." + step->field;
    if (step->field == "force_n") return ResolvedParameter{stored, D::kForce, -kInf, kInf, false};
    return ResolvedParameter{stored, D::kTime, 0.0, kInf, true};
  }
  return ResolveParameter(name);
}

std::string KnownSweepParameterNames() { return KnownParameterNames() + ", steps[<index>].disturb.<force|duration>"; }

std::string KnownParameterNames(InitialNames initial) {
  std::string names;
  auto add = [&names](std::string_view prefix, std::string_view name) {
    if (!names.empty()) names += ", ";
    names += std::string(prefix) + std::string(name);
  };
  for (const auto& p : PlantParameters()) add("plant.", p.yaml_name);
  for (const auto& p : EncoderParameters()) add("sensors.encoder.", p.yaml_name);
  for (const auto& p : SonarParameters()) add("sensors.sonar.", p.yaml_name);
  for (const auto& p : HandParameters()) add("sensors.hand.", p.yaml_name);
  add("model.", "setpoint");
  add("model.", "force_limit");
  add("model.gains.", "<kp|ki|kd|n>_<angle|pos>");
  if (initial == InitialNames::kListed) {
    for (const auto& f : kInitial) add("initial.", f.yaml_name);
  }
  return names;
}

std::string DescribeRange(double min, double max, bool min_exclusive, Dimension d) {
  const std::string unit = SiUnit(d).empty() ? "" : " " + SiUnit(d);
  const bool has_min = min > -kInf;
  const bool has_max = max < kInf;
  if (has_min && has_max) {
    return std::string("in ") + (min_exclusive ? "(" : "[") + FormatDouble(min, "%g") + ", " + FormatDouble(max, "%g") +
           "]" + unit;
  }
  if (has_min) return (min_exclusive ? "> " : ">= ") + FormatDouble(min, "%g") + unit;
  if (has_max) return "<= " + FormatDouble(max, "%g") + unit;
  return "finite";
}

bool InRange(double value, double min, double max, bool min_exclusive) {
  if (min_exclusive ? !(value > min) : !(value >= min)) return false;
  return value <= max;
}

}  // namespace cosim
