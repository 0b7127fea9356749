#include "yaml_reader.h"

#include <algorithm>
#include <cmath>

#include "cosim/scenario_parameters.h"

namespace cosim::detail {

std::string Backticked(std::string_view s) { return "`" + std::string(s) + "`"; }

namespace {

template <typename List>
std::string JoinKeys(const List& keys) {
  std::string out;
  for (std::string_view k : keys) {
    if (!out.empty()) out += ", ";
    out += k;
  }
  return out;
}

}  // namespace

std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined()) return "none";
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Scalar:
      return Backticked(node.Scalar());
    case YAML::NodeType::Undefined:
      return "none";
  }
  return "something else";
}

void YamlContext::Fail(const YAML::Mark& mark, const std::string& detail) const {
  // A node without a place in the text (an empty document) has mark -1.
  throw ScenarioError(file_, std::max(mark.line, 0) + 1, std::max(mark.column, 0) + 1, detail);
}

MapReader::MapReader(const YamlContext& ctx, const YAML::Node& node, std::string path,
                     const std::vector<std::string_view>& allowed)
    : ctx_(ctx), node_(node), path_(std::move(path)) {
  if (!node.IsMap()) ctx.Expected(node, "a map for " + Where());
  for (auto it = node.begin(); it != node.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar()) ctx.Expected(key, "a plain key in " + Where());
    const std::string& name = key.Scalar();
    bool known = false;
    for (std::string_view a : allowed) known = known || a == name;
    if (!known) {
      ctx.Fail(key, "expected one of the keys " + JoinKeys(allowed) + " in " + Where() + ", got " + Backticked(name));
    }
    for (const std::string& seen : keys_) {
      if (seen == name) ctx.Fail(key, "expected each key once in " + Where() + ", got a second " + Backticked(name));
    }
    keys_.push_back(name);
    key_nodes_.push_back(key);
    values_.push_back(it->second);
  }
}

bool MapReader::Has(std::string_view key) const {
  for (const std::string& k : keys_) {
    if (k == key) return true;
  }
  return false;
}

YAML::Node MapReader::Get(std::string_view key) const {
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    if (keys_[i] == key) return values_[i];
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

YAML::Node MapReader::Require(std::string_view key, std::string_view expected) const {
  if (!Has(key)) {
    ctx_.Fail(node_, "expected " + Backticked(key) + " (" + std::string(expected) + ") in " + Where() + ", got none");
  }
  return Get(key);
}

YAML::Mark MapReader::KeyMark(std::string_view key) const {
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    if (keys_[i] == key) return key_nodes_[i].Mark();
  }
  return node_.Mark();
}

std::string MapReader::Field(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

std::string MapReader::Where() const { return path_.empty() ? "the scenario" : Backticked(path_); }

std::string ReadString(const YamlContext& ctx, const YAML::Node& node, std::string_view field) {
  if (!node.IsScalar()) ctx.Expected(node, "a string for " + Backticked(field));
  return node.Scalar();
}

std::string ReadChoice(const YamlContext& ctx, const YAML::Node& node, std::string_view field,
                       const std::vector<std::string_view>& choices) {
  const std::string value = node.IsScalar() ? node.Scalar() : std::string();
  for (std::string_view c : choices) {
    if (node.IsScalar() && c == value) return value;
  }
  ctx.Expected(node, "one of " + JoinKeys(choices) + " for " + Backticked(field));
}

bool ReadBool(const YamlContext& ctx, const YAML::Node& node, std::string_view field) {
  if (node.IsScalar() && node.Scalar() == "true") return true;
  if (node.IsScalar() && node.Scalar() == "false") return false;
  ctx.Expected(node, "true or false for " + Backticked(field));
}

std::uint64_t ReadUnsigned(const YamlContext& ctx, const YAML::Node& node, std::string_view field) {
  if (node.IsScalar()) {
    if (const auto value = ParseWholeNumber(node.Scalar())) return *value;
  }
  ctx.Expected(node, std::string(kWholeNumberRange) + " for " + Backticked(field));
}

double ReadQuantity(const YamlContext& ctx, const YAML::Node& node, std::string_view field, Dimension d) {
  if (!node.IsScalar()) ctx.Expected(node, DimensionName(d) + " for " + Backticked(field));
  try {
    return ParseQuantity(node.Scalar(), d);
  } catch (const UnitError& e) {
    ctx.Fail(node, "expected " + e.expected() + " for " + Backticked(field) + ", got " + e.got());
  }
}

double ReadQuantity(const YamlContext& ctx, const YAML::Node& node, std::string_view field, Dimension d, double min,
                    double max, bool min_exclusive) {
  const double value = ReadQuantity(ctx, node, field, d);
  if (!InRange(value, min, max, min_exclusive)) {
    ctx.Expected(node,
                 DimensionName(d) + " " + DescribeRange(min, max, min_exclusive, d) + " for " + Backticked(field));
  }
  return value;
}

double ReadParameterValue(const YamlContext& ctx, const YAML::Node& node, std::string_view field, Dimension d,
                          double min, double max, bool min_exclusive, bool integer, double store_scale) {
  const double value = ReadQuantity(ctx, node, field, d, min, max, min_exclusive);
  if (integer && value != std::floor(value)) ctx.Expected(node, "a whole number for " + Backticked(field));
  return value * store_scale;
}

void RequireList(const YamlContext& ctx, const YAML::Node& node, std::string_view field) {
  if (!node.IsSequence()) ctx.Expected(node, "a list for " + Backticked(field));
}

void ReadParameters(const YamlContext& ctx, const MapReader& map, std::span<const ParameterSpec> table,
                    std::string_view stored_prefix, std::map<std::string, double>& out) {
  for (const ParameterSpec& p : table) {
    if (!map.Has(p.yaml_name)) continue;
    out[std::string(stored_prefix) + std::string(p.stored_name)] =
        ReadParameterValue(ctx, map.Get(p.yaml_name), map.Field(p.yaml_name), p.dimension, p.min, p.max,
                           p.min_exclusive, p.integer, p.store_scale);
  }
}

}  // namespace cosim::detail
