#pragma once
// The loader's section readers (one file each), sharing yaml_reader.h.
#include <yaml-cpp/yaml.h>

#include <array>
#include <filesystem>

#include "cosim/scenario.h"
#include "yaml_reader.h"

namespace cosim::detail {

// What later sections need to know about earlier ones.
struct LoadFacts {
  double duration_s = 0.0;
  bool model_controller = false;
};

// `eeprom: {initial: erased | firmware | FILE, keep: FILE}`, files relative
// to the scenario; `check_files`: the initial file is read now.
void ReadEeprom(const YamlContext& ctx, const YAML::Node& node, const std::filesystem::path& source_file,
                const std::filesystem::path& firmware, bool check_files, EepromConfig& eeprom);
void ReadSteps(const YamlContext& ctx, const YAML::Node& node, const LoadFacts& facts, std::vector<TimedStep>& steps);
void ReadExpectations(const YamlContext& ctx, const YAML::Node& node, const LoadFacts& facts,
                      std::vector<Expectation>& expectations);
// `compare:` (compare_config.h); after `recording:`, whose firmware symbols name columns.
void ReadCompare(const YamlContext& ctx, const YAML::Node& node, const Scenario& s, CompareConfig& compare);
// `signal: theta` + one of below/above/at_most/at_least/abs_below/abs_above.
// The reader `map` must allow those keys.
Condition ReadCondition(const MapReader& map);
// The operator keys ReadCondition accepts.
inline constexpr std::array<std::string_view, 6> kConditionKeys{"below",    "above",     "at_most",
                                                                "at_least", "abs_below", "abs_above"};
// The operator key present in `map` (exactly one, else an error); "" if none is
// allowed to be absent and none is there.
std::string ReadOperatorKey(const MapReader& map, bool required);
// `monte_carlo:` (monte_carlo_config.h); `steps` for its step parameters.
void ReadMonteCarlo(const YamlContext& ctx, const YAML::Node& node, const std::vector<TimedStep>& steps,
                    MonteCarlo& mc);
// The outcomes an expectation may name.
const std::vector<std::string_view>& OutcomeNames();
// The comparison the operator key `key` of `map` names ("below" -> kBelow ...);
// any other key is an error at its place in the file.
CompareOp ReadCompareOp(const MapReader& map, std::string_view key);

}  // namespace cosim::detail
