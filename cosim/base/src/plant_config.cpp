#include "cosim/plant_config.h"

#include <cmath>
#include <functional>
#include <stdexcept>
#include <utility>

#include "plant/friction.h"

namespace cosim {
namespace {

template <typename Params>
struct Field {
  const char* name;
  std::function<void(Params&, double)> set;
  std::function<double(const Params&)> get;
};

// The accessor only names the member; get never writes through it.
template <typename Params, typename Member>
Field<Params> Double(const char* name, Member member) {
  return {name, [member](Params& p, double v) { std::invoke(member, p) = v; },
          [member](const Params& p) { return double(std::invoke(member, const_cast<Params&>(p))); }};
}

const std::vector<Field<plant::PlantParams>>& PlantFields() {
  using P = plant::PlantParams;
  static const std::vector<Field<P>> fields = {
      Double<P>("cart_pendulum.cart_mass_kg", [](P& p) -> double& { return p.cart_pendulum.cart_mass_kg; }),
      Double<P>("cart_pendulum.pole_mass_kg", [](P& p) -> double& { return p.cart_pendulum.pole_mass_kg; }),
      Double<P>("cart_pendulum.pole_length_m", [](P& p) -> double& { return p.cart_pendulum.pole_length_m; }),
      Double<P>("cart_pendulum.pivot_to_com_m", [](P& p) -> double& { return p.cart_pendulum.pivot_to_com_m; }),
      Double<P>("cart_pendulum.pole_inertia_com_kg_m2",
                [](P& p) -> double& { return p.cart_pendulum.pole_inertia_com_kg_m2; }),
      Double<P>("cart_pendulum.gravity_m_per_s2", [](P& p) -> double& { return p.cart_pendulum.gravity_m_per_s2; }),
      Double<P>("friction.cart_viscous_n_s_per_m", [](P& p) -> double& { return p.friction.cart_viscous_n_s_per_m; }),
      Double<P>("friction.cart_coulomb_n", [](P& p) -> double& { return p.friction.cart_coulomb_n; }),
      Double<P>("friction.pivot_viscous_n_m_s_per_rad",
                [](P& p) -> double& { return p.friction.pivot_viscous_n_m_s_per_rad; }),
      Double<P>("friction.pivot_coulomb_n_m", [](P& p) -> double& { return p.friction.pivot_coulomb_n_m; }),
      Double<P>("friction.cart_coulomb_speed_m_per_s",
                [](P& p) -> double& { return p.friction.cart_coulomb_speed_m_per_s; }),
      Double<P>("friction.pivot_coulomb_rate_rad_per_s",
                [](P& p) -> double& { return p.friction.pivot_coulomb_rate_rad_per_s; }),
      Double<P>("track.min_cart_pos_m", [](P& p) -> double& { return p.track.min_cart_pos_m; }),
      Double<P>("track.max_cart_pos_m", [](P& p) -> double& { return p.track.max_cart_pos_m; }),
      Double<P>("track.restitution", [](P& p) -> double& { return p.track.restitution; }),
      Double<P>("track.rest_speed_m_per_s", [](P& p) -> double& { return p.track.rest_speed_m_per_s; }),
      Double<P>("motor.resistance_ohm", [](P& p) -> double& { return p.motor.resistance_ohm; }),
      Double<P>("motor.inductance_h", [](P& p) -> double& { return p.motor.inductance_h; }),
      Double<P>("motor.torque_constant_n_m_per_a", [](P& p) -> double& { return p.motor.torque_constant_n_m_per_a; }),
      Double<P>("motor.viscous_friction_n_m_s_per_rad",
                [](P& p) -> double& { return p.motor.viscous_friction_n_m_s_per_rad; }),
      Double<P>("motor.rotor_inertia_kg_m2", [](P& p) -> double& { return p.motor.rotor_inertia_kg_m2; }),
      Double<P>("motor.gear_ratio", [](P& p) -> double& { return p.motor.gear_ratio; }),
      Double<P>("motor.gear_efficiency", [](P& p) -> double& { return p.motor.gear_efficiency; }),
      Double<P>("belt.pulley_radius_m", [](P& p) -> double& { return p.belt.pulley_radius_m; }),
      Double<P>("bridge.supply_voltage_v", [](P& p) -> double& { return p.bridge.supply_voltage_v; }),
      Double<P>("bridge.drop_knee_v", [](P& p) -> double& { return p.bridge.drop_knee_v; }),
      Double<P>("bridge.drop_knee_current_a", [](P& p) -> double& { return p.bridge.drop_knee_current_a; }),
      Double<P>("bridge.drop_resistance_ohm", [](P& p) -> double& { return p.bridge.drop_resistance_ohm; }),
      Double<P>("bridge.diode_forward_v", [](P& p) -> double& { return p.bridge.diode_forward_v; }),
      Double<P>("ideal.max_force_n", [](P& p) -> double& { return p.ideal.max_force_n; }),
      Double<P>("hand.natural_frequency_hz", [](P& p) -> double& { return p.hand.natural_frequency_hz; }),
      Double<P>("hand.damping_ratio", [](P& p) -> double& { return p.hand.damping_ratio; }),
      Double<P>("sonar_mount.sonar_face_pos_m", [](P& p) -> double& { return p.sonar.sonar_face_pos_m; }),
      Double<P>("sonar_mount.cart_face_offset_m", [](P& p) -> double& { return p.sonar.cart_face_offset_m; }),
      Double<P>("integrator.max_substep_s", [](P& p) -> double& { return p.integrator.max_substep_s; }),
  };
  return fields;
}

const std::vector<Field<SensorParams>>& SensorFields() {
  using S = SensorParams;
  auto integer = [](const char* name, auto member) -> Field<S> {
    return {name,
            [name, member](S& s, double v) {
              if (v != std::floor(v)) throw std::invalid_argument(std::string(name) + " must be an integer");
              std::invoke(member, s) = int(v);
            },
            [member](const S& s) { return double(std::invoke(member, const_cast<S&>(s))); }};
  };
  static const std::vector<Field<S>> fields = {
      integer("encoder.pulses_per_rev", [](S& s) -> int& { return s.encoder.pulses_per_rev; }),
      Double<S>("encoder.zero_angle_rad", [](S& s) -> double& { return s.encoder.zero_angle_rad; }),
      Double<S>("encoder.b_phase_error_deg", [](S& s) -> double& { return s.encoder.b_phase_error_deg; }),
      Double<S>("encoder.edge_jitter_s", [](S& s) -> double& { return s.encoder.edge_jitter_s; }),
      integer("encoder.dark_slot_a", [](S& s) -> int& { return s.encoder.dark_slot_a; }),
      Double<S>("encoder.power_on_count", [](S& s) -> double& { return s.encoder_power_on_count; }),
      Double<S>("sonar.min_trigger_high_s", [](S& s) -> double& { return s.sonar.min_trigger_high_s; }),
      Double<S>("sonar.echo_delay_s", [](S& s) -> double& { return s.sonar.echo_delay_s; }),
      Double<S>("sonar.min_range_m", [](S& s) -> double& { return s.sonar.min_range_m; }),
      Double<S>("sonar.max_range_m", [](S& s) -> double& { return s.sonar.max_range_m; }),
      Double<S>("sonar.no_echo_width_s", [](S& s) -> double& { return s.sonar.no_echo_width_s; }),
      Double<S>("sonar.air_temperature_c", [](S& s) -> double& { return s.sonar.air_temperature_c; }),
      Double<S>("sonar.width_resolution_s", [](S& s) -> double& { return s.sonar.width_resolution_s; }),
      Double<S>("sonar.jitter_sigma_s", [](S& s) -> double& { return s.sonar.jitter_sigma_s; }),
      Double<S>("sonar.outlier_probability", [](S& s) -> double& { return s.sonar.outlier_probability; }),
      Double<S>("sonar.dropout_probability", [](S& s) -> double& { return s.sonar.dropout_probability; }),
      Double<S>("sonar.min_cycle_s", [](S& s) -> double& { return s.sonar.min_cycle_s; }),
      Double<S>("sonar.lockout_s", [](S& s) -> double& { return s.sonar.lockout_s; }),
      Double<S>("hand.max_rate_rad_per_s", [](S& s) -> double& { return s.hand_max_rate_rad_per_s; }),
  };
  return fields;
}

template <typename Params>
void SetByName(const std::vector<Field<Params>>& fields, Params& params, const std::string& name, double value,
               const char* what) {
  for (const auto& field : fields) {
    if (name == field.name) {
      field.set(params, value);
      return;
    }
  }
  throw std::invalid_argument(std::string("unknown ") + what + " parameter '" + name + "'");
}

template <typename Params>
double GetByName(const std::vector<Field<Params>>& fields, const Params& params, const std::string& name,
                 const char* what) {
  for (const auto& field : fields) {
    if (name == field.name) return field.get(params);
  }
  throw std::invalid_argument(std::string("unknown ") + what + " parameter '" + name + "'");
}

template <typename Params>
std::vector<std::string> Names(const std::vector<Field<Params>>& fields) {
  std::vector<std::string> names;
  for (const auto& f : fields) names.emplace_back(f.name);
  return names;
}

}  // namespace

void SetPlantParameter(plant::PlantParams& params, const std::string& name, double value) {
  SetByName(PlantFields(), params, name, value, "plant");
}

plant::PlantParams MakePlantParams(const std::string& preset, const std::map<std::string, double>& overrides) {
  plant::PlantParams params;
  if (preset == "table1") {
    params = plant::Table1();
  } else if (preset == "rig") {
    params = plant::Table1();
    params.friction = plant::RigFriction();
  } else if (preset == "fig12_heavy") {
    params = plant::Fig12Heavy();
  } else {
    throw std::invalid_argument("unknown plant preset '" + preset + "' (table1, rig, fig12_heavy)");
  }
  for (const auto& [name, value] : overrides) SetPlantParameter(params, name, value);
  return params;
}

double PlantParameter(const plant::PlantParams& params, const std::string& name) {
  return GetByName(PlantFields(), params, name, "plant");
}

double SensorParameter(const SensorParams& params, const std::string& name) {
  return GetByName(SensorFields(), params, name, "sensor");
}

void SetSensorParameter(SensorParams& params, const std::string& name, double value) {
  SetByName(SensorFields(), params, name, value, "sensor");
}

SensorParams MakeSensorParams(const std::map<std::string, double>& overrides) {
  SensorParams params;
  for (const auto& [name, value] : overrides) SetSensorParameter(params, name, value);
  return params;
}

std::vector<std::string> PlantParameterNames() { return Names(PlantFields()); }
std::vector<std::string> SensorParameterNames() { return Names(SensorFields()); }

}  // namespace cosim
