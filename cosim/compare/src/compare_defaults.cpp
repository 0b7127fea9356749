#include "cosim/compare_defaults.h"

#include <array>
#include <utility>

namespace cosim {
namespace {

bool EndsWith(std::string_view s, std::string_view end) {
  return s.size() > end.size() && s.substr(s.size() - end.size()) == end;
}

// Longest endings first: `_deg_per_s` before `_s`.
constexpr std::array<std::pair<std::string_view, std::string_view>, 11> kEndingUnits{{
    {"_deg_per_s", "deg/s"},
    {"_n_s", "N s"},    // a metric: control_effort_n_s
    {"_percent", "%"},  // a metric: overshoot_percent
    {"_m_per_s", "m/s"},
    {"_deg", "deg"},
    {"_us", "us"},
    {"_m", "m"},
    {"_n", "N"},
    {"_v", "V"},
    {"_a", "A"},
    {"_s", "s"},
}};

// Sample.h's columns. The checked ones are what the plant does (angle,
// position, their rates) and the period means of the drive, each at about
// what a bench instrument would resolve.
struct ColumnDefault {
  std::string_view column;
  std::optional<double> tolerance;
};
constexpr std::array<ColumnDefault, 21> kDefaults{{
    {"cart_position_m", 0.002},
    {"cart_velocity_m_per_s", 0.02},
    {"theta_deg", 0.5},
    {"theta_rate_deg_per_s", 5.0},
    {"force_n", std::nullopt},
    {"force_mean_n", 0.5},
    {"force_abs_mean_n", 0.5},
    {"force_min_n", std::nullopt},
    {"force_max_n", std::nullopt},
    {"bridge_v", std::nullopt},
    {"bridge_mean_v", 1.0},
    {"motor_current_a", std::nullopt},
    {"motor_current_mean_a", 0.2},
    {"duty", 0.05},
    {"duty_now", std::nullopt},
    {"encoder_count_sent", 4.0},           // 0.6 deg at 600 ppr x4
    {"encoder_edges_sent", std::nullopt},  // a running total: any jitter adds up
    {"echo_width_us", 60.0},               // 1 cm of sonar distance
    {"disturbance_cart_n", 0.01},
    {"disturbance_pendulum_n", 0.01},
    {"held", 0.0},  // the hand lets go at the same sample
}};

}  // namespace

std::string_view ColumnUnit(std::string_view column) {
  if (column.starts_with("fw_")) return "";
  for (const auto& [ending, unit] : kEndingUnits) {
    if (EndsWith(column, ending)) return unit;
  }
  return "";
}

std::optional<double> DefaultTolerance(std::string_view column) {
  for (const ColumnDefault& d : kDefaults) {
    if (d.column == column) return d.tolerance;
  }
  // A firmware variable (or a column this table does not know yet): exact.
  return 0.0;
}

std::optional<double> ColumnTolerance(const CompareConfig& config, std::string_view column) {
  if (const auto it = config.signals.find(std::string(column)); it != config.signals.end()) return it->second;
  return DefaultTolerance(column);
}

}  // namespace cosim
