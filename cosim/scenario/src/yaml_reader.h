#pragma once
// Strict reading of a YAML tree: every problem becomes a ScenarioError at the
// node's line and column, phrased "expected <what>, got <what>".
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cosim/scenario_loader.h"
#include "cosim/scenario_parameters.h"
#include "cosim/units.h"

namespace cosim::detail {

// "`name`": how the loader's messages quote a key or value.
std::string Backticked(std::string_view s);

// "a map", "a list", "nothing", "`10 cm`".
std::string Describe(const YAML::Node& node);

class YamlContext {
 public:
  explicit YamlContext(std::string file) : file_(std::move(file)) {}
  [[noreturn]] void Fail(const YAML::Mark& mark, const std::string& detail) const;
  [[noreturn]] void Fail(const YAML::Node& at, const std::string& detail) const { Fail(at.Mark(), detail); }
  // "expected <expected>, got <Describe(node)>"
  [[noreturn]] void Expected(const YAML::Node& node, const std::string& expected) const {
    Fail(node, "expected " + expected + ", got " + Describe(node));
  }

 private:
  std::string file_;
};

// A YAML map whose keys must come from a fixed list, each at most once.
// `path` names it in messages: "" for the top level, "plant", "steps[2]".
class MapReader {
 public:
  MapReader(const YamlContext& ctx, const YAML::Node& node, std::string path,
            const std::vector<std::string_view>& allowed);

  bool Has(std::string_view key) const;
  // The value, or an undefined node if the key is absent.
  YAML::Node Get(std::string_view key) const;
  // The value; if absent: "expected `<key>` (<expected>) in <where>, got none".
  YAML::Node Require(std::string_view key, std::string_view expected) const;
  YAML::Mark KeyMark(std::string_view key) const;

  // "plant.pole_mass", "duration".
  std::string Field(std::string_view key) const;
  // "the scenario", "`plant`".
  std::string Where() const;
  const YAML::Node& node() const { return node_; }
  const YamlContext& ctx() const { return ctx_; }
  const std::vector<std::string>& keys() const { return keys_; }  // in file order

 private:
  const YamlContext& ctx_;
  YAML::Node node_;
  std::string path_;
  std::vector<std::string> keys_;
  std::vector<YAML::Node> key_nodes_;
  std::vector<YAML::Node> values_;
};

std::string ReadString(const YamlContext& ctx, const YAML::Node& node, std::string_view field);
// One of `choices`.
std::string ReadChoice(const YamlContext& ctx, const YAML::Node& node, std::string_view field,
                       const std::vector<std::string_view>& choices);
bool ReadBool(const YamlContext& ctx, const YAML::Node& node, std::string_view field);
std::uint64_t ReadUnsigned(const YamlContext& ctx, const YAML::Node& node, std::string_view field);
// A quantity of dimension d, SI; range-checked when min/max are given.
double ReadQuantity(const YamlContext& ctx, const YAML::Node& node, std::string_view field, Dimension d);
double ReadQuantity(const YamlContext& ctx, const YAML::Node& node, std::string_view field, Dimension d, double min,
                    double max, bool min_exclusive);
// A parameter value as stored (scenario_parameters.h): range-checked in SI,
// whole if `integer`, then multiplied by store_scale.
double ReadParameterValue(const YamlContext& ctx, const YAML::Node& node, std::string_view field, Dimension d,
                          double min, double max, bool min_exclusive, bool integer, double store_scale);
// Every key of `table` present in `map` -> out[stored_prefix + stored_name], as stored.
void ReadParameters(const YamlContext& ctx, const MapReader& map, std::span<const ParameterSpec> table,
                    std::string_view stored_prefix, std::map<std::string, double>& out);
// A YAML file of at most kMaxScenarioBytes of UTF-8 text, parsed; `what`
// ("rig file") names it when it cannot be read (scenario_loader.cpp).
std::string ReadCappedFile(const std::filesystem::path& file, std::string_view what);
YAML::Node ParseYamlFile(const std::filesystem::path& file, std::string_view what);
// A YAML list (sequence); "expected a list for `<field>`, got ...".
void RequireList(const YamlContext& ctx, const YAML::Node& node, std::string_view field);

}  // namespace cosim::detail
