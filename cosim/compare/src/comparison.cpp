#include "cosim/comparison.h"

#include <algorithm>

namespace cosim {

bool RunComparison::exceeded() const {
  return std::any_of(quantities.begin(), quantities.end(), [](const ComparedQuantity& q) { return q.exceeded; });
}

RunComparison CompareRuns(const std::filesystem::path& a_dir, const std::filesystem::path& b_dir,
                          const CompareConfig& config) {
  RunComparison c;
  c.a = LocateRunOutputs(a_dir);
  c.b = LocateRunOutputs(b_dir);
  const auto add = [&c](std::vector<ComparedQuantity> more) {
    for (auto& q : more) c.quantities.push_back(std::move(q));
  };
  if (!c.a.csv.empty() && !c.b.csv.empty()) {
    add(CompareRecordings(c.a.csv, c.b.csv, config));
  } else {
    c.notes.push_back(std::string("no CSV recorded in ") + (c.a.csv.empty() ? "A" : "B") +
                      " (recording.csv: false): signals not compared");
  }
  if (!c.a.serial_log.empty() && !c.b.serial_log.empty()) {
    c.quantities.push_back(CompareSerialLogs(ReadSerialLog(c.a.serial_log), ReadSerialLog(c.b.serial_log), config));
  } else if (!c.a.serial_log.empty() || !c.b.serial_log.empty()) {
    c.notes.push_back(std::string("no serial log in ") + (c.a.serial_log.empty() ? "A" : "B") +
                      ": serial not compared");
  }
  const RunSummary a_summary = ReadRunSummary(c.a.summary), b_summary = ReadRunSummary(c.b.summary);
  add(CompareSummaries(a_summary, b_summary, config));
  if (a_summary.firmware_size.has_value() != b_summary.firmware_size.has_value()) {
    c.notes.push_back(std::string("no firmware size in ") + (a_summary.firmware_size ? "B" : "A") +
                      "'s summary (a model run, or written by an older cosim): flash/RAM not compared");
  }
  if (!c.a.profile.empty() && !c.b.profile.empty()) {
    add(CompareProfiles(ReadRunProfile(c.a.profile), ReadRunProfile(c.b.profile), config));
  } else if (!c.a.profile.empty() || !c.b.profile.empty()) {
    c.notes.push_back(std::string("no ISR profile in ") + (c.a.profile.empty() ? "A" : "B") +
                      " (run it with --profile): ISR timing not compared");
  }
  for (const ComparedQuantity& q : c.quantities) {
    if (!q.exceeded || !q.parted_at_s) continue;
    if (!c.divergence_s || *q.parted_at_s < *c.divergence_s) {
      c.divergence_s = q.parted_at_s;
      c.divergence_in = q.name;
    }
    const bool recording = q.kind == "signal" || q.kind == "samples";
    if (recording && (!c.signal_divergence_s || *q.parted_at_s < *c.signal_divergence_s)) {
      c.signal_divergence_s = q.parted_at_s;
      c.signal_divergence_in = q.name;
    }
  }
  return c;
}

}  // namespace cosim
