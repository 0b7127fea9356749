#include "cosim/parameter_table.h"

#include <array>

#include "cosim/math_constants.h"

namespace cosim {
namespace {

using D = Dimension;
using P = plant::PlantParams;
using S = SensorParams;

constexpr ParameterSpec Plant(ParameterSpec p, double& (*member)(P&)) {
  p.member.plant = member;
  return p;
}
// A physical parameter every rig file states.
constexpr ParameterSpec Rig(ParameterSpec p, double& (*member)(P&)) {
  p.rig_required = true;
  return Plant(p, member);
}
constexpr ParameterSpec Sensor(ParameterSpec p, double& (*member)(S&)) {
  p.member.sensor = member;
  return p;
}
constexpr ParameterSpec SensorCount(ParameterSpec p, int& (*member)(S&)) {
  p.member.sensor_count = member;
  return p;
}

constexpr std::array kPlant{
    Rig({"cart_mass", "cart_pendulum.cart_mass_kg", D::kMass, 0.0, kInf, true},
        [](P& p) -> double& { return p.cart_pendulum.cart_mass_kg; }),
    Rig({"pole_mass", "cart_pendulum.pole_mass_kg", D::kMass, 0.0, kInf, true},
        [](P& p) -> double& { return p.cart_pendulum.pole_mass_kg; }),
    Rig({"pole_length", "cart_pendulum.pole_length_m", D::kLength, 0.0, kInf, true},
        [](P& p) -> double& { return p.cart_pendulum.pole_length_m; }),
    Rig({"pivot_to_com", "cart_pendulum.pivot_to_com_m", D::kLength, 0.0, kInf, true},
        [](P& p) -> double& { return p.cart_pendulum.pivot_to_com_m; }),
    Rig({"pole_inertia", "cart_pendulum.pole_inertia_com_kg_m2", D::kInertia, 0.0, kInf, false},
        [](P& p) -> double& { return p.cart_pendulum.pole_inertia_com_kg_m2; }),
    Plant({"gravity", "cart_pendulum.gravity_m_per_s2", D::kAcceleration, 0.0, 100.0, false},
          [](P& p) -> double& { return p.cart_pendulum.gravity_m_per_s2; }),
    Rig({"cart_viscous_friction", "friction.cart_viscous_n_s_per_m", D::kLinearDamping, 0.0, kInf, false},
        [](P& p) -> double& { return p.friction.cart_viscous_n_s_per_m; }),
    Rig({"cart_coulomb_friction", "friction.cart_coulomb_n", D::kForce, 0.0, kInf, false},
        [](P& p) -> double& { return p.friction.cart_coulomb_n; }),
    Rig({"pivot_viscous_friction", "friction.pivot_viscous_n_m_s_per_rad", D::kRotaryDamping, 0.0, kInf, false},
        [](P& p) -> double& { return p.friction.pivot_viscous_n_m_s_per_rad; }),
    Rig({"pivot_coulomb_friction", "friction.pivot_coulomb_n_m", D::kTorque, 0.0, kInf, false},
        [](P& p) -> double& { return p.friction.pivot_coulomb_n_m; }),
    // Widths of the smooth Coulomb step (plant/friction.h): numerical, not the rig's.
    Plant({"cart_coulomb_speed", "friction.cart_coulomb_speed_m_per_s", D::kVelocity, 0.0, kInf, true},
          [](P& p) -> double& { return p.friction.cart_coulomb_speed_m_per_s; }),
    Plant({"pivot_coulomb_rate", "friction.pivot_coulomb_rate_rad_per_s", D::kAngularVelocity, 0.0, kInf, true},
          [](P& p) -> double& { return p.friction.pivot_coulomb_rate_rad_per_s; }),
    Rig({"track_min", "track.min_cart_pos_m", D::kLength, -kInf, kInf, false},
        [](P& p) -> double& { return p.track.min_cart_pos_m; }),
    Rig({"track_max", "track.max_cart_pos_m", D::kLength, -kInf, kInf, false},
        [](P& p) -> double& { return p.track.max_cart_pos_m; }),
    Rig({"track_restitution", "track.restitution", D::kDimensionless, 0.0, 1.0, false},
        [](P& p) -> double& { return p.track.restitution; }),
    Plant({"track_rest_speed", "track.rest_speed_m_per_s", D::kVelocity, 0.0, kInf, false},
          [](P& p) -> double& { return p.track.rest_speed_m_per_s; }),
    Rig({"supply_voltage", "bridge.supply_voltage_v", D::kVoltage, 0.0, 48.0, true},
        [](P& p) -> double& { return p.bridge.supply_voltage_v; }),
    Rig({"bridge_drop_knee", "bridge.drop_knee_v", D::kVoltage, 0.0, kInf, false},
        [](P& p) -> double& { return p.bridge.drop_knee_v; }),
    Rig({"bridge_drop_knee_current", "bridge.drop_knee_current_a", D::kCurrent, 0.0, kInf, true},
        [](P& p) -> double& { return p.bridge.drop_knee_current_a; }),
    Rig({"bridge_drop_resistance", "bridge.drop_resistance_ohm", D::kResistance, 0.0, kInf, false},
        [](P& p) -> double& { return p.bridge.drop_resistance_ohm; }),
    Rig({"bridge_diode_forward", "bridge.diode_forward_v", D::kVoltage, 0.0, kInf, false},
        [](P& p) -> double& { return p.bridge.diode_forward_v; }),
    Rig({"pulley_radius", "belt.pulley_radius_m", D::kLength, 0.0, kInf, true},
        [](P& p) -> double& { return p.belt.pulley_radius_m; }),
    Rig({"gear_ratio", "motor.gear_ratio", D::kDimensionless, 0.0, kInf, true},
        [](P& p) -> double& { return p.motor.gear_ratio; }),
    Rig({"gear_efficiency", "motor.gear_efficiency", D::kDimensionless, 0.0, 1.0, true},
        [](P& p) -> double& { return p.motor.gear_efficiency; }),
    Rig({"motor_resistance", "motor.resistance_ohm", D::kResistance, 0.0, kInf, true},
        [](P& p) -> double& { return p.motor.resistance_ohm; }),
    Rig({"motor_inductance", "motor.inductance_h", D::kInductance, 0.0, kInf, false},
        [](P& p) -> double& { return p.motor.inductance_h; }),
    Rig({"motor_torque_constant", "motor.torque_constant_n_m_per_a", D::kTorqueConstant, 0.0, kInf, true},
        [](P& p) -> double& { return p.motor.torque_constant_n_m_per_a; }),
    Rig({"motor_viscous_friction", "motor.viscous_friction_n_m_s_per_rad", D::kRotaryDamping, 0.0, kInf, false},
        [](P& p) -> double& { return p.motor.viscous_friction_n_m_s_per_rad; }),
    Rig({"rotor_inertia", "motor.rotor_inertia_kg_m2", D::kInertia, 0.0, kInf, false},
        [](P& p) -> double& { return p.motor.rotor_inertia_kg_m2; }),
    Plant({"ideal_force_limit", "ideal.max_force_n", D::kForce, 0.0, kInf, true},
          [](P& p) -> double& { return p.ideal.max_force_n; }),
    Rig({"sonar_position", "sonar_mount.sonar_face_pos_m", D::kLength, -kInf, kInf, false},
        [](P& p) -> double& { return p.sonar.sonar_face_pos_m; }),
    Rig({"cart_face_offset", "sonar_mount.cart_face_offset_m", D::kLength, -kInf, kInf, false},
        [](P& p) -> double& { return p.sonar.cart_face_offset_m; }),
    Rig({"hand_frequency", "hand.natural_frequency_hz", D::kFrequency, 0.0, kInf, true},
        [](P& p) -> double& { return p.hand.natural_frequency_hz; }),
    Rig({"hand_damping", "hand.damping_ratio", D::kDimensionless, 0.0, kInf, false},
        [](P& p) -> double& { return p.hand.damping_ratio; }),
};

constexpr std::array kEncoder{
    SensorCount({"ppr", "encoder.pulses_per_rev", D::kDimensionless, 0.0, 100000.0, true, 1.0, true},
                [](S& s) -> int& { return s.encoder.pulses_per_rev; }),
    Sensor({"jitter", "encoder.edge_jitter_s", D::kTime, 0.0, 1e-3, false},
           [](S& s) -> double& { return s.encoder.edge_jitter_s; }),
    Sensor({"phase_error", "encoder.b_phase_error_deg", D::kAngle, -1.5707963267948966, 1.5707963267948966, false,
            kRadToDeg},
           [](S& s) -> double& { return s.encoder.b_phase_error_deg; }),
    Sensor({"power_on_count", "encoder.power_on_count", D::kDimensionless, -1e9, 1e9, false, 1.0, true},
           [](S& s) -> double& { return s.encoder_power_on_count; }),
};

constexpr std::array kSonar{
    Sensor({"temperature", "sonar.air_temperature_c", D::kTemperature, -40.0, 85.0, false},
           [](S& s) -> double& { return s.sonar.air_temperature_c; }),
    Sensor({"jitter", "sonar.jitter_sigma_s", D::kTime, 0.0, 1e-2, false},
           [](S& s) -> double& { return s.sonar.jitter_sigma_s; }),
    Sensor({"outlier_probability", "sonar.outlier_probability", D::kDimensionless, 0.0, 1.0, false},
           [](S& s) -> double& { return s.sonar.outlier_probability; }),
    Sensor({"dropout_probability", "sonar.dropout_probability", D::kDimensionless, 0.0, 1.0, false},
           [](S& s) -> double& { return s.sonar.dropout_probability; }),
    // The module's echo cycle (datasheet: 60 ms trigger to trigger): sooner pings are noted;
    // a ping sooner than `lockout` after the last answered one gets no echo (cosim/hcsr04.h).
    Sensor({"echo_cycle", "sonar.min_cycle_s", D::kTime, 0.0, 1.0, false},
           [](S& s) -> double& { return s.sonar.min_cycle_s; }),
    Sensor({"lockout", "sonar.lockout_s", D::kTime, 0.0, 1.0, false},
           [](S& s) -> double& { return s.sonar.lockout_s; }),
};

constexpr std::array kHand{
    Sensor({"max_rate", "hand.max_rate_rad_per_s", D::kAngularVelocity, 0.0, 1000.0, true},
           [](S& s) -> double& { return s.hand_max_rate_rad_per_s; }),
};

// Set by their stored names only (tests, the engine's own defaults): no range here.
constexpr std::array kUnnamedPlant{
    Plant({"", "integrator.max_substep_s", D::kTime, 0.0, kInf, true},
          [](P& p) -> double& { return p.integrator.max_substep_s; }),
};

constexpr std::array kUnnamedSensor{
    Sensor({"", "encoder.zero_angle_rad", D::kAngle, -kInf, kInf, false},
           [](S& s) -> double& { return s.encoder.zero_angle_rad; }),
    SensorCount({"", "encoder.dark_slot_a", D::kDimensionless, -kInf, kInf, false, 1.0, true},
                [](S& s) -> int& { return s.encoder.dark_slot_a; }),
    Sensor({"", "sonar.min_trigger_high_s", D::kTime, 0.0, kInf, false},
           [](S& s) -> double& { return s.sonar.min_trigger_high_s; }),
    Sensor({"", "sonar.echo_delay_s", D::kTime, 0.0, kInf, false},
           [](S& s) -> double& { return s.sonar.echo_delay_s; }),
    Sensor({"", "sonar.min_range_m", D::kLength, 0.0, kInf, false},
           [](S& s) -> double& { return s.sonar.min_range_m; }),
    Sensor({"", "sonar.max_range_m", D::kLength, 0.0, kInf, false},
           [](S& s) -> double& { return s.sonar.max_range_m; }),
    Sensor({"", "sonar.no_echo_width_s", D::kTime, 0.0, kInf, false},
           [](S& s) -> double& { return s.sonar.no_echo_width_s; }),
    Sensor({"", "sonar.width_resolution_s", D::kTime, 0.0, kInf, false},
           [](S& s) -> double& { return s.sonar.width_resolution_s; }),
};

}  // namespace

std::span<const ParameterSpec> PlantParameters() { return kPlant; }
std::span<const ParameterSpec> EncoderParameters() { return kEncoder; }
std::span<const ParameterSpec> SonarParameters() { return kSonar; }
std::span<const ParameterSpec> HandParameters() { return kHand; }
std::span<const ParameterSpec> UnnamedPlantParameters() { return kUnnamedPlant; }
std::span<const ParameterSpec> UnnamedSensorParameters() { return kUnnamedSensor; }

}  // namespace cosim
