#pragma once
// Numbers in the comparison's one-line summaries.
#include <cstdio>
#include <string>
#include <string_view>

namespace cosim::detail {

// "1.234 deg", "0.002 m", "3" (no unit).
inline std::string WithUnit(double value, std::string_view unit) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return unit.empty() ? std::string(buffer) : std::string(buffer) + " " + std::string(unit);
}

inline std::string Seconds(double t_s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f s", t_s);
  return buffer;
}

}  // namespace cosim::detail
