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

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

// A physical parameter every rig file states.
constexpr ParameterSpec Rig(ParameterSpec p) {
  p.rig_required = true;
  return p;
}

// stored_name: cosim/plant_config.cpp's field names (the engine sets them 1:1;
// a test checks every one resolves there).
constexpr std::array kPlant{
    Rig({"cart_mass", "cart_pendulum.cart_mass_kg", D::kMass, 0.0, kInf, true}),
    Rig({"pole_mass", "cart_pendulum.pole_mass_kg", D::kMass, 0.0, kInf, true}),
    Rig({"pole_length", "cart_pendulum.pole_length_m", D::kLength, 0.0, kInf, true}),
    Rig({"pivot_to_com", "cart_pendulum.pivot_to_com_m", D::kLength, 0.0, kInf, true}),
    Rig({"pole_inertia", "cart_pendulum.pole_inertia_com_kg_m2", D::kInertia, 0.0, kInf, false}),
    ParameterSpec{"gravity", "cart_pendulum.gravity_m_per_s2", D::kAcceleration, 0.0, 100.0, false},
    Rig({"cart_viscous_friction", "friction.cart_viscous_n_s_per_m", D::kLinearDamping, 0.0, kInf, false}),
    Rig({"cart_coulomb_friction", "friction.cart_coulomb_n", D::kForce, 0.0, kInf, false}),
    Rig({"pivot_viscous_friction", "friction.pivot_viscous_n_m_s_per_rad", D::kRotaryDamping, 0.0, kInf, false}),
    Rig({"pivot_coulomb_friction", "friction.pivot_coulomb_n_m", D::kTorque, 0.0, kInf, false}),
    // Widths of the smooth Coulomb step (plant/friction.h): numerical, not the rig's.
    ParameterSpec{"cart_coulomb_speed", "friction.cart_coulomb_speed_m_per_s", D::kVelocity, 0.0, kInf, true},
    ParameterSpec{"pivot_coulomb_rate", "friction.pivot_coulomb_rate_rad_per_s", D::kAngularVelocity, 0.0, kInf, true},
    Rig({"track_min", "track.min_cart_pos_m", D::kLength, -kInf, kInf, false}),
    Rig({"track_max", "track.max_cart_pos_m", D::kLength, -kInf, kInf, false}),
    Rig({"track_restitution", "track.restitution", D::kDimensionless, 0.0, 1.0, false}),
    ParameterSpec{"track_rest_speed", "track.rest_speed_m_per_s", D::kVelocity, 0.0, kInf, false},
    Rig({"supply_voltage", "bridge.supply_voltage_v", D::kVoltage, 0.0, 48.0, true}),
    Rig({"bridge_drop_knee", "bridge.drop_knee_v", D::kVoltage, 0.0, kInf, false}),
    Rig({"bridge_drop_knee_current", "bridge.drop_knee_current_a", D::kCurrent, 0.0, kInf, true}),
    Rig({"bridge_drop_resistance", "bridge.drop_resistance_ohm", D::kResistance, 0.0, kInf, false}),
    Rig({"bridge_diode_forward", "bridge.diode_forward_v", D::kVoltage, 0.0, kInf, false}),
    Rig({"pulley_radius", "belt.pulley_radius_m", D::kLength, 0.0, kInf, true}),
    Rig({"gear_ratio", "motor.gear_ratio", D::kDimensionless, 0.0, kInf, true}),
    Rig({"gear_efficiency", "motor.gear_efficiency", D::kDimensionless, 0.0, 1.0, true}),
    Rig({"motor_resistance", "motor.resistance_ohm", D::kResistance, 0.0, kInf, true}),
    Rig({"motor_inductance", "motor.inductance_h", D::kInductance, 0.0, kInf, false}),
    Rig({"motor_torque_constant", "motor.torque_constant_n_m_per_a", D::kTorqueConstant, 0.0, kInf, true}),
    Rig({"motor_viscous_friction", "motor.viscous_friction_n_m_s_per_rad", D::kRotaryDamping, 0.0, kInf, false}),
    Rig({"rotor_inertia", "motor.rotor_inertia_kg_m2", D::kInertia, 0.0, kInf, false}),
    ParameterSpec{"ideal_force_limit", "ideal.max_force_n", D::kForce, 0.0, kInf, true},
    Rig({"sonar_position", "sonar_mount.sonar_face_pos_m", D::kLength, -kInf, kInf, false}),
    Rig({"cart_face_offset", "sonar_mount.cart_face_offset_m", D::kLength, -kInf, kInf, false}),
    Rig({"hand_frequency", "hand.natural_frequency_hz", D::kFrequency, 0.0, kInf, true}),
    Rig({"hand_damping", "hand.damping_ratio", D::kDimensionless, 0.0, kInf, false}),
};

constexpr std::array kEncoder{
    ParameterSpec{"ppr", "encoder.pulses_per_rev", D::kDimensionless, 0.0, 100000.0, true, 1.0, true},
    ParameterSpec{"jitter", "encoder.edge_jitter_s", D::kTime, 0.0, 1e-3, false},
    ParameterSpec{"phase_error", "encoder.b_phase_error_deg", D::kAngle, -1.5707963267948966, 1.5707963267948966, false,
                  kRadToDeg},
    ParameterSpec{"power_on_count", "encoder.power_on_count", D::kDimensionless, -1e9, 1e9, false, 1.0, true},
};

constexpr std::array kSonar{
    ParameterSpec{"temperature", "sonar.air_temperature_c", D::kTemperature, -40.0, 85.0, false},
    ParameterSpec{"jitter", "sonar.jitter_sigma_s", D::kTime, 0.0, 1e-2, false},
    ParameterSpec{"outlier_probability", "sonar.outlier_probability", D::kDimensionless, 0.0, 1.0, false},
    ParameterSpec{"dropout_probability", "sonar.dropout_probability", D::kDimensionless, 0.0, 1.0, false},
    // The module's echo cycle (datasheet: 60 ms trigger to trigger): sooner pings are noted;
    // a ping sooner than `lockout` after the last answered one gets no echo (cosim/hcsr04.h).
    ParameterSpec{"echo_cycle", "sonar.min_cycle_s", D::kTime, 0.0, 1.0, false},
    ParameterSpec{"lockout", "sonar.lockout_s", D::kTime, 0.0, 1.0, false},
};

// The hand that holds and releases the pendulum: how fast it moves it.
constexpr std::array kHand{
    ParameterSpec{"max_rate", "hand.max_rate_rad_per_s", D::kAngularVelocity, 0.0, 1000.0, true},
};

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

std::span<const ParameterSpec> PlantParameters() { return kPlant; }
std::span<const ParameterSpec> EncoderParameters() { return kEncoder; }
std::span<const ParameterSpec> SonarParameters() { return kSonar; }
std::span<const ParameterSpec> HandParameters() { return kHand; }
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
  if (strip("plant.")) return FromTable(kPlant, "plant.", name);
  if (strip("sensors.encoder.")) return FromTable(kEncoder, "sensors.", name);
  if (strip("sensors.sonar.")) return FromTable(kSonar, "sensors.", name);
  if (strip("sensors.hand.")) return FromTable(kHand, "sensors.", name);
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

std::string KnownParameterNames() {
  std::string names;
  auto add = [&names](std::string_view prefix, std::string_view name) {
    if (!names.empty()) names += ", ";
    names += std::string(prefix) + std::string(name);
  };
  for (const auto& p : kPlant) add("plant.", p.yaml_name);
  for (const auto& p : kEncoder) add("sensors.encoder.", p.yaml_name);
  for (const auto& p : kSonar) add("sensors.sonar.", p.yaml_name);
  for (const auto& p : kHand) add("sensors.hand.", p.yaml_name);
  add("model.", "setpoint");
  add("model.", "force_limit");
  add("model.gains.", "<kp|ki|kd|n>_<angle|pos>");
  for (const auto& f : kInitial) add("initial.", f.yaml_name);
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
