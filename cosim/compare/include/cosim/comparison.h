#pragma once
// One run against another (A: the baseline, B: the run under test), quantity
// by quantity: each recorded signal (max and RMS of B - A, and when they
// first part beyond the tolerance), the serial log (first differing line,
// with its cycle stamps), outcome, metrics, expectation verdicts, the ISR
// profile (latency and duration max/p99 per vector, the loop's period and
// jitter) and the firmware's flash/RAM size. Tolerances: compare_config.h,
// defaults compare_defaults.h.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cosim/compare_config.h"
#include "cosim/run_outputs.h"

namespace cosim {

struct ComparedQuantity {
  ComparedQuantity() = default;
  ComparedQuantity(std::string kind_, std::string name_) : kind(std::move(kind_)), name(std::move(name_)) {}
  std::string kind;                   // signal, samples, columns, serial, outcome, metric, expectation, profile, size
  std::string name;                   // theta_deg, peak_angle, "TIMER1_COMPA duration max", flash
  std::string summary;                // one line: how they differ, or "identical"
  bool differs = false;               // any difference at all
  bool checked = true;                // false: reported only, never exceeded
  bool exceeded = false;              // beyond its tolerance
  std::optional<double> parted_at_s;  // when it first went beyond the tolerance (signals, serial)
  // For the JSON, in order: "a", "b", "max_abs", ... (nullopt: null).
  std::vector<std::pair<std::string, std::optional<double>>> numbers;
};

struct RunComparison {
  RunOutputs a;
  RunOutputs b;
  std::vector<ComparedQuantity> quantities;
  std::vector<std::string> notes;  // what could not be compared, and why
  // The first time any checked signal (or the serial text) parted beyond its tolerance.
  std::optional<double> divergence_s;
  std::string divergence_in;  // the quantity that parted first
  // The same over the recording alone (signals, samples, columns): when the
  // runs' physics parted, whatever the serial log said before.
  std::optional<double> signal_divergence_s;
  std::string signal_divergence_in;
  bool exceeded() const;
};

// Reads both directories; throws InputError for a missing one, an unreadable
// or malformed file, or recordings that cannot be lined up (other columns'
// sample times).
RunComparison CompareRuns(const std::filesystem::path& a_dir, const std::filesystem::path& b_dir,
                          const CompareConfig& config);

// The parts, each for its own tests.
std::vector<ComparedQuantity> CompareRecordings(const std::filesystem::path& a_csv, const std::filesystem::path& b_csv,
                                                const CompareConfig& config);
ComparedQuantity CompareSerialLogs(const std::vector<SerialLogLine>& a, const std::vector<SerialLogLine>& b,
                                   const CompareConfig& config);
std::vector<ComparedQuantity> CompareSummaries(const RunSummary& a, const RunSummary& b, const CompareConfig& config);
std::vector<ComparedQuantity> CompareProfiles(const RunProfile& a, const RunProfile& b, const CompareConfig& config);

}  // namespace cosim
