#pragma once
// A rig file: one physical rig (cart, pole, friction, track, bridge, motor,
// gearbox, pulley, sonar mount, hand, and optionally the encoder and the
// sonar module) in YAML, with the units a scenario uses:
//
//   rig: my_rig                  # a name for reports
//   description: ...             # optional
//   plant:   {cart_mass: 0.8 kg, ...}   # every rig_required name of PlantParameters()
//   encoder: {ppr: 1024, ...}           # optional, EncoderParameters() names
//   sonar:   {temperature: 25 degC}     # optional, SonarParameters() names
//
// A scenario names one with `plant: {file: my_rig.yaml}` (relative to the
// scenario); its other `plant:` keys and its `sensors:` apply on top. The
// presets ship as such files (scenarios/rigs/, installed under
// share/pendulum-cosim/rigs/). Problems are ScenarioErrors at the rig file's
// line and column.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace cosim {

struct RigFile {
  std::filesystem::path path;
  std::string name;
  std::string description;
  // Stored names (cosim/plant_config.h), values as stored.
  std::map<std::string, double> plant;
  std::map<std::string, double> sensors;
};

RigFile LoadRigFile(const std::filesystem::path& file);
// Whether a YAML file is a rig file (a top-level `rig:` key) rather than a
// scenario; false for anything that is not a readable YAML map.
bool IsRigFile(const std::filesystem::path& file);

// The presets plant_config.h compiles in: table1, rig, fig12_heavy.
const std::vector<std::string>& PlantPresetNames();

}  // namespace cosim
