#pragma once
// Scenario names -> plant and sensor parameters. The names are the plant's
// own field paths (as plant::Validate reports them, without "plant."), e.g.
// "friction.cart_viscous_n_s_per_m", "bridge.supply_voltage_v"; sensor
// names start with "encoder." or "sonar.". Values are SI, as the scenario
// loader delivers them.
#include <map>
#include <string>
#include <vector>

#include "plant/encoder.h"
#include "plant/hcsr04.h"
#include "plant/plant_params.h"

namespace cosim {

// Presets: "table1" (Table I, frictionless like the paper's simulation),
// "rig" (Table I with plant::RigFriction(), the experimental rig),
// "fig12_heavy" (0.6 kg / 0.5 m pendulum). Throws std::invalid_argument
// naming an unknown preset or parameter.
plant::PlantParams MakePlantParams(const std::string& preset, const std::map<std::string, double>& overrides);
// Sets one plant parameter by name; throws std::invalid_argument if unknown.
void SetPlantParameter(plant::PlantParams& params, const std::string& name, double value);
// Reads one by the same name (cosim describe, the preset/rig-file comparison).
double PlantParameter(const plant::PlantParams& params, const std::string& name);

// The sensors' settings a scenario can change, with the engine's own knobs.
struct SensorParams {
  plant::EncoderParams encoder;
  plant::Hcsr04Params sonar;
  // The firmware's count at power-on, i.e. the count of the starting angle in
  // its frame (the paper: hanging = -1200). "encoder.power_on_count".
  double encoder_power_on_count = -1200;
  // How fast the "hand" moves the pendulum to a held angle [rad/s];
  // "hand.max_rate_rad_per_s". A person: about half a turn per second.
  double hand_max_rate_rad_per_s = 3.14159265358979323846;
};
SensorParams MakeSensorParams(const std::map<std::string, double>& overrides);
void SetSensorParameter(SensorParams& params, const std::string& name, double value);
double SensorParameter(const SensorParams& params, const std::string& name);

// Every name the two maps accept (for the loader's validation and messages).
std::vector<std::string> PlantParameterNames();
std::vector<std::string> SensorParameterNames();

}  // namespace cosim
