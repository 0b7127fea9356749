#include "cosim/run_notes.h"

#include <cstdio>

namespace cosim {

std::optional<std::string> SonarCycleNote(const RunResult& run) {
  const std::uint64_t unanswered = run.sonar_ignored_triggers + run.sonar_lockout_ignored_triggers;
  if (run.sonar_early_triggers == 0 && unanswered == 0) return std::nullopt;
  const double shortest_ms = run.sonar_shortest_trigger_interval_s.value_or(0.0) * 1e3;
  char text[320];
  std::snprintf(text, sizeof text,
                "sonar pinged %llu times sooner than its %.4g ms echo cycle (shortest interval %.2f ms); %llu pings "
                "got no echo (%llu while ECHO was high, %llu inside the lockout)",
                static_cast<unsigned long long>(run.sonar_early_triggers), run.sonar_min_cycle_s * 1e3, shortest_ms,
                static_cast<unsigned long long>(unanswered),
                static_cast<unsigned long long>(run.sonar_ignored_triggers),
                static_cast<unsigned long long>(run.sonar_lockout_ignored_triggers));
  return std::string(text);
}

std::vector<std::string> RunNotes(const RunResult& run) {
  std::vector<std::string> notes = run.step_notes;
  if (auto sonar = SonarCycleNote(run)) notes.push_back(std::move(*sonar));
  notes.insert(notes.end(), run.wiring_warnings.begin(), run.wiring_warnings.end());
  return notes;
}

}  // namespace cosim
