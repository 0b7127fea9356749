#pragma once
// Every plant and sensor parameter in one table: the name a scenario writes,
// the engine's name, its dimension and bounds, and the member it sets. The
// scenario loader, rig files, sweeps, `set` steps, `cosim describe` and the
// engine (plant_config.h) all read this table.
#include <span>
#include <string_view>

#include "cosim/dimension.h"
#include "cosim/sensor_params.h"
#include "plant/plant_params.h"

namespace cosim {

// The member a parameter sets: one of the three.
struct ParameterMember {
  double& (*plant)(plant::PlantParams&) = nullptr;
  double& (*sensor)(SensorParams&) = nullptr;
  int& (*sensor_count)(SensorParams&) = nullptr;  // a whole number: a fraction is refused
};

// A settable number: written `yaml_name: <quantity>` in its section, stored
// under `stored_name` in Scenario::plant_overrides / sensor_overrides, in the
// unit the name ends with (SI but for the few names in degrees: value = SI *
// store_scale).
struct ParameterSpec {
  std::string_view yaml_name;    // "cart_mass"; empty for a knob no scenario section names
  std::string_view stored_name;  // "cart_pendulum.cart_mass_kg"
  Dimension dimension;
  double min;  // allowed range, SI
  double max;
  bool min_exclusive;  // true: value must be > min
  double store_scale = 1.0;
  bool integer = false;
  // A physical property of the rig that a rig file (rig_file.h) must state;
  // the rest (numerical regularisation, gravity, the ideal actuator) default.
  bool rig_required = false;
  ParameterMember member{};
};

// Section `plant` of a scenario and of a rig file: every physical parameter
// of cart, pole, friction, track, bridge, motor, gearbox, pulley, sonar mount
// and hand, by the one name both use.
std::span<const ParameterSpec> PlantParameters();
std::span<const ParameterSpec> EncoderParameters();  // section `sensors.encoder`
std::span<const ParameterSpec> SonarParameters();    // section `sensors.sonar`
std::span<const ParameterSpec> HandParameters();     // section `sensors.hand`
// The knobs no scenario section names (the integrator's step, the sensors'
// datasheet timings): settable by their stored names only.
std::span<const ParameterSpec> UnnamedPlantParameters();
std::span<const ParameterSpec> UnnamedSensorParameters();

}  // namespace cosim
