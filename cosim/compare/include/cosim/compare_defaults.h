#pragma once
// What a CSV column's name says about its unit, and how far two runs may
// part in it when the scenario's `compare:` section does not say.
#include <optional>
#include <string_view>

#include "cosim/compare_config.h"

namespace cosim {

// The unit a column is recorded in, from its name's ending (`_deg`,
// `_deg_per_s`, `_m`, `_m_per_s`, `_n`, `_v`, `_a`, `_us`, `_s`; a metric's
// `_n_s`, `_percent`); firmware
// variables (`fw_*`) and the rest are plain numbers ("").
std::string_view ColumnUnit(std::string_view column);

// The default tolerance of a column, in its unit; nullopt: reported, not
// checked. Instant values that follow the PWM (force_n, bridge_v, duty_now,
// ...) are not checked: a build that moves the PWM's phase by a cycle
// changes them by a whole supply voltage while the plant does the same.
std::optional<double> DefaultTolerance(std::string_view column);

// The scenario's value for the column if it names one, else the default.
std::optional<double> ColumnTolerance(const CompareConfig& config, std::string_view column);

inline constexpr double kDefaultMetricRelative = 0.01;     // 1 %
inline constexpr double kDefaultProfileRelative = 0.10;    // 10 %
inline constexpr double kDefaultProfileAbsolute_s = 1e-6;  // 1 us

}  // namespace cosim
