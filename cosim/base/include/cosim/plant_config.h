#pragma once
// Stored names -> plant and sensor parameters, through the one table of
// cosim/parameter_table.h. The names are the plant's own field paths (as
// plant::Validate reports them, without "plant."), e.g.
// "friction.cart_viscous_n_s_per_m", "bridge.supply_voltage_v"; sensor names
// start with "encoder.", "sonar." or "hand.". Values are SI, as the scenario
// loader delivers them.
#include <map>
#include <string>
#include <vector>

#include "cosim/sensor_params.h"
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

SensorParams MakeSensorParams(const std::map<std::string, double>& overrides);
void SetSensorParameter(SensorParams& params, const std::string& name, double value);
double SensorParameter(const SensorParams& params, const std::string& name);

// Every name the two maps accept (for the loader's validation and messages).
std::vector<std::string> PlantParameterNames();
std::vector<std::string> SensorParameterNames();

}  // namespace cosim
