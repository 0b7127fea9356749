#include "cosim/plant_config.h"

#include <array>
#include <cmath>
#include <span>
#include <stdexcept>
#include <vector>

#include "cosim/parameter_table.h"
#include "plant/friction.h"

namespace cosim {
namespace {

// Where each kind's stored names are looked up: built once, not per call.
using Tables = std::span<const std::span<const ParameterSpec>>;

Tables PlantTables() {
  static const std::array tables{PlantParameters(), UnnamedPlantParameters()};
  return tables;
}
Tables SensorTables() {
  static const std::array tables{EncoderParameters(), SonarParameters(), HandParameters(), UnnamedSensorParameters()};
  return tables;
}

const ParameterSpec& FindStored(Tables tables, const std::string& name, const char* what) {
  for (auto table : tables) {
    for (const ParameterSpec& p : table) {
      if (p.stored_name == name) return p;
    }
  }
  throw std::invalid_argument(std::string("unknown ") + what + " parameter '" + name + "'");
}

std::vector<std::string> StoredNames(Tables tables) {
  std::vector<std::string> names;
  for (auto table : tables) {
    for (const ParameterSpec& p : table) names.emplace_back(p.stored_name);
  }
  return names;
}

}  // namespace

void SetPlantParameter(plant::PlantParams& params, const std::string& name, double value) {
  FindStored(PlantTables(), name, "plant").member.plant(params) = value;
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

// The members are only named through a mutable reference; reading never writes.
double PlantParameter(const plant::PlantParams& params, const std::string& name) {
  return FindStored(PlantTables(), name, "plant").member.plant(const_cast<plant::PlantParams&>(params));
}

double SensorParameter(const SensorParams& params, const std::string& name) {
  const ParameterMember& member = FindStored(SensorTables(), name, "sensor").member;
  auto& mutable_params = const_cast<SensorParams&>(params);
  return member.sensor != nullptr ? member.sensor(mutable_params) : double(member.sensor_count(mutable_params));
}

void SetSensorParameter(SensorParams& params, const std::string& name, double value) {
  const ParameterMember& member = FindStored(SensorTables(), name, "sensor").member;
  if (member.sensor != nullptr) {
    member.sensor(params) = value;
    return;
  }
  if (value != std::floor(value)) throw std::invalid_argument(name + " must be an integer");
  member.sensor_count(params) = int(value);
}

SensorParams MakeSensorParams(const std::map<std::string, double>& overrides) {
  SensorParams params;
  for (const auto& [name, value] : overrides) SetSensorParameter(params, name, value);
  return params;
}

std::vector<std::string> PlantParameterNames() { return StoredNames(PlantTables()); }
std::vector<std::string> SensorParameterNames() { return StoredNames(SensorTables()); }

}  // namespace cosim
