#pragma once
// A run's verdict: each expectation of the scenario checked against what the
// run recorded, the summary metrics, and the exit code of `cosim run`.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cosim/recording_sink.h"
#include "cosim/run_result.h"
#include "cosim/scenario.h"

namespace cosim {

struct ExpectationResult {
  std::string name;
  bool passed = false;
  std::string message;             // one line: what was measured against what was expected
  std::optional<double> measured;  // in `unit` (metrics and bounds), if any
  std::string unit;
  int source_line = 0;
};

// One metric of the summary, in the unit its name ends with.
struct MetricValue {
  std::string name;    // "overshoot_percent", "peak_angle_deg", ...
  double value = 0.0;  // +inf: never (not settled / not fallen)
};

class WindowMeters;

// The verdict built while the run records: fed every sample and every byte the
// firmware sent, in order, it keeps per expectation only what the check needs
// (a bound's worst value, a window's meters, a serial line being read), so
// its memory does not grow with the run. Attached to a run as its live sink
// (EngineOptions::sink, MilOptions::sink, RunResult::live_sink), the run need
// not keep its samples; EvaluateExpectations and SummaryMetrics below then
// read it, else they feed one the run's kept recording.
class VerdictBuilder final : public RecordingSink {
 public:
  explicit VerdictBuilder(const Scenario& scenario);  // keeps a reference: scenario outlives it
  ~VerdictBuilder() override;
  VerdictBuilder(const VerdictBuilder&) = delete;
  VerdictBuilder& operator=(const VerdictBuilder&) = delete;

  void OnSample(const Sample& sample) override;
  void OnSerialFromFirmware(const SerialByte& byte) override;
  void OnEndStopHit(const EndStopHit& hit) override;
  void OnSaturationSpan(const SaturationSpan& span) override;
  // After the run (the run's outcome, encoder check and watchdog count come from `run`).
  std::vector<ExpectationResult> Expectations(const RunResult& run);
  std::vector<MetricValue> Summary() const;

 private:
  struct Check;
  void OnSerialLine();
  ExpectationResult AtEnd(const Check& c, const RunResult& run) const;

  const Scenario& scenario_;
  std::vector<Check> checks_;  // one per expectation, in order
  std::uint64_t samples_ = 0;
  bool last_held_ = false;
  double end_s_ = 0.0;  // the last sample's time
  double summary_from_s_ = 0.0;
  std::unique_ptr<WindowMeters> summary_;  // from the last release
  std::string line_;
  Cycles line_cycle_{0};
  bool line_open_ = false;
};

// Evaluates every expectation of `scenario` on `run` (its samples, serial
// output and checks). A window extending past the end of a run that stopped
// early is evaluated on the samples there are, and says so.
std::vector<ExpectationResult> EvaluateExpectations(const Scenario& scenario, const RunResult& run);

// All metrics of metrics.h over the run after the pendulum was last released
// (the whole run if it never was held), step metrics against the model
// controller's setpoint (firmware: the position at the window start).
std::vector<MetricValue> SummaryMetrics(const Scenario& scenario, const RunResult& run);

// kExitOk (0) all hold, 1 an expectation failed, 3 the run broke: the
// firmware crashed, hung or was reset by its watchdog, the run hit its
// wall-clock limit (or the emulator could not model something), and no
// `outcome:` expectation names that outcome; 128 + the signal for a run a
// signal stopped (see cosim/app/command.h).
int ExitCodeFor(const Scenario& scenario, const RunResult& run, const std::vector<ExpectationResult>& results);

// True for the outcomes that mean the firmware or the run broke (exit 3
// unless expected; an interrupted run's command exits 128 + the signal).
bool IsFirmwareFault(Outcome outcome);

// True when an `outcome:` expectation of the scenario names `outcome`: the
// scenario is about that ending (a watchdog that must bite, a firmware that
// must be caught hanging), so its expectations decide, not the fault.
bool OutcomeExpected(const Scenario& scenario, Outcome outcome);

}  // namespace cosim
