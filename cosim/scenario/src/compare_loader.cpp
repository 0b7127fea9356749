// The `compare:` section: tolerances against a baseline run (compare_config.h).
//
//   compare:
//     signals: {theta_deg: 0.2 deg, cart_position_m: 1 mm, duty_now: ignore}
//     metrics: 2 %                          # relative change of a summary metric
//     serial: exact                         # or ignore
//     profile: {relative: 10 %, absolute: 1 us}
#include <limits>

#include "cosim/compare_defaults.h"
#include "cosim/math_constants.h"
#include "cosim/sample.h"
#include "loader_sections.h"

namespace cosim::detail {
namespace {

// The dimension a tolerance of a column is written in, and how many SI units
// one of the column's units is (1 deg = pi/180 rad).
struct ColumnDimension {
  Dimension dimension;
  double si_per_unit;
};

ColumnDimension DimensionOf(std::string_view unit) {
  if (unit == "deg") return {Dimension::kAngle, kDegToRad};
  if (unit == "deg/s") return {Dimension::kAngularVelocity, kDegToRad};
  if (unit == "m") return {Dimension::kLength, 1.0};
  if (unit == "m/s") return {Dimension::kVelocity, 1.0};
  if (unit == "N") return {Dimension::kForce, 1.0};
  if (unit == "V") return {Dimension::kVoltage, 1.0};
  if (unit == "A") return {Dimension::kCurrent, 1.0};
  if (unit == "us") return {Dimension::kTime, 1e-6};
  if (unit == "s") return {Dimension::kTime, 1.0};
  return {Dimension::kDimensionless, 1.0};
}

std::vector<std::string> RecordedColumns(const Scenario& s) {
  std::vector<std::string> columns;
  for (const SampleColumnSpec& c : kSampleColumns) {
    if (c.name != "time_s") columns.emplace_back(c.name);
  }
  for (const std::string& symbol : s.recording.firmware_symbols) columns.push_back("fw_" + symbol);
  return columns;
}

double ReadFraction(const YamlContext& ctx, const YAML::Node& node, std::string_view field) {
  return ReadQuantity(ctx, node, field, Dimension::kPercent, 0.0, 1e6, false) / 100.0;
}

}  // namespace

void ReadCompare(const YamlContext& ctx, const YAML::Node& node, const Scenario& s, CompareConfig& compare) {
  const MapReader map(ctx, node, "compare", {"signals", "metrics", "serial", "profile"});
  if (map.Has("signals")) {
    const YAML::Node signals = map.Get("signals");
    const std::vector<std::string> columns = RecordedColumns(s);
    const std::vector<std::string_view> allowed(columns.begin(), columns.end());
    const MapReader signal_map(ctx, signals, "compare.signals", allowed);
    for (const std::string& column : signal_map.keys()) {
      const YAML::Node value = signal_map.Get(column);
      const std::string field = "compare.signals." + column;
      if (value.IsScalar() && value.Scalar() == "ignore") {
        compare.signals[column] = std::nullopt;
        continue;
      }
      const std::string_view unit = ColumnUnit(column);
      const ColumnDimension d = DimensionOf(unit);
      if (d.dimension == Dimension::kDimensionless) {
        // A plain number (the column's own count or value), or `ignore`.
        if (!value.IsScalar()) ctx.Expected(value, "a number >= 0 or `ignore` for `" + field + "`");
        double tolerance = 0.0;
        try {
          tolerance = ParseNumber(value.Scalar());
        } catch (const std::exception&) {
          ctx.Expected(value, "a number >= 0 or `ignore` for `" + field + "`");
        }
        if (!(tolerance >= 0.0)) ctx.Expected(value, "a number >= 0 or `ignore` for `" + field + "`");
        compare.signals[column] = tolerance;
      } else {
        compare.signals[column] = ReadQuantity(ctx, value, field, d.dimension, 0.0, kInf, false) / d.si_per_unit;
      }
    }
  }
  if (map.Has("metrics")) compare.metric_relative = ReadFraction(ctx, map.Get("metrics"), "compare.metrics");
  if (map.Has("serial")) {
    compare.serial_checked = ReadChoice(ctx, map.Get("serial"), "compare.serial", {"exact", "ignore"}) == "exact";
  }
  if (map.Has("profile")) {
    const MapReader profile(ctx, map.Get("profile"), "compare.profile", {"relative", "absolute"});
    if (profile.Has("relative")) {
      compare.profile_relative = ReadFraction(ctx, profile.Get("relative"), "compare.profile.relative");
    }
    if (profile.Has("absolute")) {
      compare.profile_absolute_s =
          ReadQuantity(ctx, profile.Get("absolute"), "compare.profile.absolute", Dimension::kTime, 0.0, kInf, false);
    }
  }
}

}  // namespace cosim::detail
