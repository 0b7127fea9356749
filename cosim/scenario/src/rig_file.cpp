#include "cosim/rig_file.h"

#include <yaml-cpp/yaml.h>

#include "cosim/scenario_parameters.h"
#include "yaml_reader.h"

namespace cosim {
namespace {

using detail::MapReader;
using detail::YamlContext;

void ReadSection(const YamlContext& ctx, const MapReader& top, std::string_view key,
                 std::span<const ParameterSpec> table, bool require_physical, std::map<std::string, double>& out) {
  std::vector<std::string_view> keys;
  for (const ParameterSpec& p : table) keys.push_back(p.yaml_name);
  const MapReader map(ctx, top.Get(key), std::string(key), keys);
  if (require_physical) {
    // A rig file stands alone: a parameter left out would silently be ours.
    for (const ParameterSpec& p : table) {
      if (p.rig_required) {
        map.Require(p.yaml_name, DimensionName(p.dimension) + ", which every rig file states");
      }
    }
  }
  detail::ReadParameters(ctx, map, table, "", out);
}

}  // namespace

RigFile LoadRigFile(const std::filesystem::path& file) {
  const YAML::Node root = detail::ParseYamlFile(file, "rig file");
  const YamlContext ctx(file.string());
  if (!root.IsDefined() || root.IsNull()) {
    ctx.Fail(YAML::Mark(), "expected a map of rig fields (rig, plant, encoder, sonar), got an empty file");
  }
  const MapReader top(ctx, root, "", {"rig", "description", "plant", "encoder", "sonar"});
  RigFile rig;
  rig.path = file;
  rig.name = detail::ReadString(ctx, top.Require("rig", "the rig's name"), "rig");
  if (top.Has("description")) rig.description = detail::ReadString(ctx, top.Get("description"), "description");
  top.Require("plant", "the rig's physical parameters");
  ReadSection(ctx, top, "plant", PlantParameters(), true, rig.plant);
  const auto min = rig.plant.find("track.min_cart_pos_m");
  const auto max = rig.plant.find("track.max_cart_pos_m");
  if (!(min->second < max->second)) {
    const YAML::Node plant = top.Get("plant");
    ctx.Expected(plant["track_max"],
                 "a `plant.track_max` beyond `plant.track_min` (" + FormatSi(min->second, Dimension::kLength) + ")");
  }
  if (top.Has("encoder")) ReadSection(ctx, top, "encoder", EncoderParameters(), false, rig.sensors);
  if (top.Has("sonar")) ReadSection(ctx, top, "sonar", SonarParameters(), false, rig.sensors);
  return rig;
}

bool IsRigFile(const std::filesystem::path& file) {
  try {
    const YAML::Node root = detail::ParseYamlFile(file, "rig file");
    return root.IsMap() && root["rig"].IsDefined();
  } catch (const std::exception&) {
    return false;
  }
}

const std::vector<std::string>& PlantPresetNames() {
  static const std::vector<std::string> names{"table1", "rig", "fig12_heavy"};
  return names;
}

}  // namespace cosim
