#include "cosim/rig_description.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numbers>

#include "cosim/report_text.h"
#include "cosim/scenario_parameters.h"
#include "cosim/utf8.h"
#include "plant/drivetrain.h"
#include "plant/hcsr04.h"

namespace cosim {
namespace {

// One settable parameter: its table entry and the section it is written in.
struct Entry {
  const ParameterSpec* spec;
  std::string section;  // "plant", "encoder", "sonar"
  bool sensor;
};

std::vector<Entry> Entries() {
  std::vector<Entry> entries;
  for (const ParameterSpec& p : PlantParameters()) entries.push_back({&p, "plant", false});
  for (const ParameterSpec& p : EncoderParameters()) entries.push_back({&p, "encoder", true});
  for (const ParameterSpec& p : SonarParameters()) entries.push_back({&p, "sonar", true});
  return entries;
}

// Sources by stored name ("plant.<stored>", "sensors.<stored>"); absent: `fallback`.
template <typename SourceOf>
std::vector<DescribedParameter> Parameters(const plant::PlantParams& plant, const SensorParams& sensors,
                                           SourceOf source_of) {
  std::vector<DescribedParameter> out;
  for (const Entry& e : Entries()) {
    const std::string stored(e.spec->stored_name);
    const double value = e.sensor ? SensorParameter(sensors, stored) : PlantParameter(plant, stored);
    out.push_back({e.section + "." + std::string(e.spec->yaml_name), e.spec->dimension, value / e.spec->store_scale,
                   source_of((e.sensor ? "sensors." : "plant.") + stored, e.sensor)});
  }
  return out;
}

RigDescription Complete(std::string subject, const plant::PlantParams& plant, const SensorParams& sensors,
                        std::vector<DescribedParameter> parameters) {
  plant::Validate(plant);
  RigDescription d;
  d.subject = std::move(subject);
  d.plant = plant;
  d.sensors = sensors;
  d.parameters = std::move(parameters);
  d.derived = Derive(plant, sensors);
  d.voltage_model = plant::LinearizeUprightVoltage(plant);
  d.duty_model = plant::LinearizeUprightDuty(plant);
  d.derived.voltage_unstable_pole_per_s = plant::UnstablePole_per_s(d.voltage_model.a);
  d.derived.duty_unstable_pole_per_s = plant::UnstablePole_per_s(d.duty_model.a);
  return d;
}

std::string WithUnit(double v, Dimension d) {
  const std::string unit = SiUnit(d);
  return unit.empty() ? FormatDouble(v, "%.6g") : FormatDouble(v, "%.6g") + " " + unit;
}

// The shortest decimal that reads back as exactly v (rig files round-trip),
// written out in full where it has integer digits (1000000, not 1e+06: a
// person edits rig files).
std::string RigFileNumber(double v) {
  // At least the integer digits, so 10 is "10", not "1e+01".
  const int integer_digits = std::abs(v) >= 1.0 ? int(std::floor(std::log10(std::abs(v)))) + 1 : 1;
  for (int digits = std::min(integer_digits, 17); digits <= 17; ++digits) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
    if (std::strtod(buffer, nullptr) == v) return buffer;
  }
  return FormatDouble(v, "%.17g");
}

// The figures in one list: (key, value, unit, what it is) for both formats.
struct Figure {
  const char* key;
  double value;
  const char* unit;
  const char* what;
};
std::vector<Figure> Figures(const DerivedFigures& f) {
  return {
      {"reflected_rotor_mass", f.reflected_rotor_mass_kg, "kg", "rotor inertia seen at the cart, J (N/r)^2"},
      {"effective_cart_mass", f.effective_cart_mass_kg, "kg", "cart + reflected rotor: what a force accelerates"},
      {"stall_force", f.stall_force_n, "N", "at the supply voltage, bridge drop left out"},
      {"no_load_speed", f.no_load_speed_m_per_s, "m/s", "cart speed at the supply voltage, no load"},
      {"electrical_time_constant", f.electrical_time_constant_s, "s", "motor L/R"},
      {"pendulum_natural_frequency", f.pendulum_natural_frequency_hz, "Hz", "hanging, pivot held"},
      {"pendulum_unstable_pole", f.pendulum_unstable_pole_per_s, "1/s", "upright, pivot held"},
      {"voltage_unstable_pole", f.voltage_unstable_pole_per_s, "1/s", "upright, cart free, motor shorted (0 V)"},
      {"duty_unstable_pole", f.duty_unstable_pole_per_s, "1/s", "upright, cart free, bridge braking (duty 0)"},
      {"encoder_counts_per_rad", f.encoder_counts_per_rad, "1/rad", "x4 decoding"},
      {"encoder_power_on_count", f.encoder_power_on_count, "", "the firmware's count at the starting angle"},
      {"sonar_echo_per_cm", f.sonar_echo_us_per_cm, "us/cm", "echo width per cm of distance"},
      {"track_min", f.track_min_m, "m", "cart position at the lower stop"},
      {"track_max", f.track_max_m, "m", "cart position at the upper stop"},
      {"sonar_distance_at_track_min", f.sonar_distance_at_track_min_m, "m", "sonar face to cart face"},
      {"sonar_distance_at_track_max", f.sonar_distance_at_track_max_m, "m", "sonar face to cart face"},
  };
}

struct Model {
  const char* key;
  const char* input;
  const plant::LinearModel* model;
  double pole;
};
std::vector<Model> Models(const RigDescription& d) {
  return {{"voltage", "terminal voltage [V]", &d.voltage_model, d.derived.voltage_unstable_pole_per_s},
          {"duty", "bridge duty [-1, 1] (+ forward, - reverse)", &d.duty_model, d.derived.duty_unstable_pole_per_s}};
}

}  // namespace

DerivedFigures Derive(const plant::PlantParams& p, const SensorParams& s) {
  const auto& cp = p.cart_pendulum;
  const auto& m = p.motor;
  const double r = p.belt.pulley_radius_m;
  const double v = p.bridge.supply_voltage_v;
  DerivedFigures f{};
  f.reflected_rotor_mass_kg = plant::ReflectedRotorMass_kg(m, p.belt);
  f.effective_cart_mass_kg = cp.cart_mass_kg + f.reflected_rotor_mass_kg;
  f.stall_force_n = m.gear_ratio * m.gear_efficiency * m.torque_constant_n_m_per_a * (v / m.resistance_ohm) / r;
  const double kt = m.torque_constant_n_m_per_a;
  const double motor_rate = v * kt / (m.resistance_ohm * m.viscous_friction_n_m_s_per_rad + kt * kt);
  f.no_load_speed_m_per_s = motor_rate * r / m.gear_ratio;
  f.electrical_time_constant_s = m.inductance_h / m.resistance_ohm;
  const double j_pivot = plant::PivotInertia_kg_m2(cp);
  const double omega = std::sqrt(cp.pole_mass_kg * cp.gravity_m_per_s2 * cp.pivot_to_com_m / j_pivot);
  f.pendulum_natural_frequency_hz = omega / (2.0 * std::numbers::pi);
  f.pendulum_unstable_pole_per_s = omega;
  f.encoder_counts_per_rad = 4.0 * s.encoder.pulses_per_rev / (2.0 * std::numbers::pi);
  f.encoder_power_on_count = s.encoder_power_on_count;
  f.sonar_echo_us_per_cm = plant::RoundTrip_s(0.01, s.sonar.air_temperature_c) * 1e6;
  f.track_min_m = p.track.min_cart_pos_m;
  f.track_max_m = p.track.max_cart_pos_m;
  f.sonar_distance_at_track_min_m = plant::DistanceToCart_m(p.sonar, p.track.min_cart_pos_m);
  f.sonar_distance_at_track_max_m = plant::DistanceToCart_m(p.sonar, p.track.max_cart_pos_m);
  return f;
}

RigDescription DescribePreset(const std::string& preset) {
  const auto plant = MakePlantParams(preset, {});
  const SensorParams sensors;
  return Complete("preset " + preset, plant, sensors, Parameters(plant, sensors, [&](const std::string&, bool sensor) {
                    return sensor ? std::string("default") : "preset " + preset;
                  }));
}

RigDescription DescribeRigFile(const RigFile& rig) {
  const auto plant = MakePlantParams("table1", rig.plant);
  const auto sensors = MakeSensorParams(rig.sensors);
  return Complete("rig file " + rig.path.string(), plant, sensors,
                  Parameters(plant, sensors, [&](const std::string& name, bool sensor) {
                    const auto& from = sensor ? rig.sensors : rig.plant;
                    const std::string stored = name.substr(name.find('.') + 1);
                    return from.count(stored) != 0 ? "file " + rig.path.string() : std::string("default");
                  }));
}

RigDescription DescribeScenario(const Scenario& s) {
  const auto plant = MakePlantParams(s.plant_preset, s.plant_overrides);
  const auto sensors = MakeSensorParams(s.sensor_overrides);
  return Complete("scenario " + s.source_file.string(), plant, sensors,
                  Parameters(plant, sensors, [&](const std::string& name, bool sensor) {
                    const auto it = s.override_files.find(name);
                    if (it != s.override_files.end()) {
                      return (!s.plant_file.empty() && it->second == s.plant_file ? "file " : "override ") +
                             it->second.string();
                    }
                    if (sensor || !s.plant_file.empty()) return std::string("default");
                    return "preset " + s.plant_preset;
                  }));
}

std::string DescriptionText(const RigDescription& d) {
  std::string t = d.subject + "\n\nparameters (SI; source: preset, file, override or default)\n";
  for (const DescribedParameter& p : d.parameters) {
    char line[256];
    std::snprintf(line, sizeof line, "  %-34s %-22s %s\n", p.name.c_str(), WithUnit(p.value_si, p.dimension).c_str(),
                  p.source.c_str());
    t += line;
  }
  t += "\nderived\n";
  for (const Figure& f : Figures(d.derived)) {
    char line[256];
    const std::string value = FormatDouble(f.value, "%.6g") + (f.unit[0] != '\0' ? std::string(" ") + f.unit : "");
    std::snprintf(line, sizeof line, "  %-34s %-22s %s\n", f.key, value.c_str(), f.what);
    t += line;
  }
  t += "\nlinear model at upright: dx/dt = A x + B u, x = [cart m, cart m/s, theta rad, theta rad/s],\n"
       "theta 0 upright; Coulomb friction left out, current quasi-static (L/R far below the mechanics)\n";
  for (const Model& m : Models(d)) {
    t += "\n  u = " + std::string(m.input) + "\n";
    for (int i = 0; i < 4; ++i) {
      t += "    A[" + std::to_string(i) + "] = [";
      for (int j = 0; j < 4; ++j) t += FormatDouble(m.model->a(i, j), "%12.6g") + (j < 3 ? " " : "");
      t += "]   B[" + std::to_string(i) + "] = " + FormatDouble(m.model->b[i], "%.6g") + "\n";
    }
    t += "    unstable pole " + FormatDouble(m.pole, "%.6g") + " 1/s\n";
  }
  return t;
}

std::string DescriptionJson(const RigDescription& d) {
  std::string j = "{\n  \"subject\": " + JsonString(d.subject) + ",\n  \"parameters\": [";
  for (std::size_t i = 0; i < d.parameters.size(); ++i) {
    const DescribedParameter& p = d.parameters[i];
    j += std::string(i == 0 ? "\n" : ",\n") + "    {\"name\": " + JsonString(p.name) +
         ", \"value\": " + JsonNumber(p.value_si) + ", \"unit\": " + JsonString(SiUnit(p.dimension)) +
         ", \"source\": " + JsonString(p.source) + "}";
  }
  j += "\n  ],\n  \"derived\": {";
  const auto figures = Figures(d.derived);
  for (std::size_t i = 0; i < figures.size(); ++i) {
    j += std::string(i == 0 ? "\n" : ",\n") + "    " + JsonString(figures[i].key) +
         ": {\"value\": " + JsonNumber(figures[i].value) + ", \"unit\": " + JsonString(figures[i].unit) + "}";
  }
  j += "\n  },\n  \"linear_models\": {";
  const auto models = Models(d);
  for (std::size_t k = 0; k < models.size(); ++k) {
    const Model& m = models[k];
    j += std::string(k == 0 ? "\n" : ",\n") + "    " + JsonString(m.key) + ": {\"input\": " + JsonString(m.input) +
         ", \"state\": [\"cart_position_m\", \"cart_velocity_m_per_s\", \"theta_rad\", \"theta_rate_rad_per_s\"],\n"
         "      \"a\": [";
    for (int r = 0; r < 4; ++r) {
      j += r == 0 ? "[" : ", [";
      for (int c = 0; c < 4; ++c) j += JsonNumber(m.model->a(r, c)) + (c < 3 ? ", " : "]");
    }
    j += "],\n      \"b\": [";
    for (int r = 0; r < 4; ++r) j += JsonNumber(m.model->b[r]) + (r < 3 ? ", " : "]");
    j += ",\n      \"unstable_pole_per_s\": " + JsonNumber(m.pole) + "}";
  }
  return j + "\n  }\n}\n";
}

std::string DescriptionRigFile(const RigDescription& d, const std::string& rig_name) {
  std::string y = "# A rig file (README.md, \"Rig files\"): every number in SI, written to round-trip.\n";
  y += "rig: " + JsonString(rig_name) + "\ndescription: " + JsonString("from " + d.subject) + "\n";
  const std::map<std::string, std::string> headings{
      {"plant", "cart, pole, friction, track, bridge, motor, gearbox, pulley, sonar mount, hand (every one required)"},
      {"encoder", "optional: the pivot encoder"},
      {"sonar", "optional: the HC-SR04 module"}};
  std::string section;
  for (const DescribedParameter& p : d.parameters) {
    const std::string this_section = p.name.substr(0, p.name.find('.'));
    if (this_section != section) {
      section = this_section;
      y += section + ":  # " + headings.at(section) + "\n";
    }
    const std::string unit = SiUnit(p.dimension);
    y += "  " + p.name.substr(p.name.find('.') + 1) + ": " + RigFileNumber(p.value_si) + (unit.empty() ? "" : " " + unit) +
         "\n";
  }
  return y;
}

}  // namespace cosim
