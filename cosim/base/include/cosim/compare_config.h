#pragma once
// A scenario's `compare:` section: how far a run may part from a baseline
// run before `cosim compare` / `cosim run --baseline` exit 1. Plain data;
// what is left out takes the defaults of cosim/compare/compare_defaults.h.
#include <map>
#include <optional>
#include <string>

namespace cosim {

struct CompareConfig {
  // Per CSV column (`theta_deg`, `fw_ticks`), the largest allowed |A - B| in
  // the column's own unit (degrees for theta_deg); nullopt: `ignore`
  // (reported, never exceeded).
  std::map<std::string, std::optional<double>> signals;
  // Largest allowed |A - B| / max(|A|, |B|) of a summary metric (a fraction).
  std::optional<double> metric_relative;
  // `serial: exact` (a line whose text differs is exceeded) or `ignore`.
  std::optional<bool> serial_checked;
  // An ISR-profile figure is exceeded when it moves by more than both of these.
  std::optional<double> profile_relative;  // fraction
  std::optional<double> profile_absolute_s;
};

}  // namespace cosim
