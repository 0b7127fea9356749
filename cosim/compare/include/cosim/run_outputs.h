#pragma once
// A finished run's output directory, as `cosim run` leaves it: the JSON
// summary <stem>.json and beside it <stem>.csv, <stem>.serial.log and, with
// --profile, <stem>.profile.json. Read here for comparing; every problem is
// an InputError "<file>: expected ..., got ..." (exit 2).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cosim {

struct RunOutputs {
  std::filesystem::path dir;
  std::string stem;
  std::filesystem::path summary;     // <stem>.json
  std::filesystem::path csv;         // empty: not recorded
  std::filesystem::path serial_log;  // empty: none (a model run)
  std::filesystem::path profile;     // empty: run without --profile
};

// The one run summary in `dir` (a *.json that is no .profile.json or
// .compare.json). Throws InputError for a missing directory, none or several.
RunOutputs LocateRunOutputs(const std::filesystem::path& dir);

struct SummaryExpectation {
  std::string name;
  int line = 0;
  bool passed = false;
  std::optional<double> measured;
};

struct FirmwareSize {
  std::uint64_t flash_bytes = 0;
  std::optional<std::uint64_t> ram_bytes;  // a HEX has no sections to say
};

// What the JSON summary says about its (single) run.
struct RunSummary {
  std::string scenario;
  std::string outcome;
  std::string outcome_detail;
  int exit_code = 0;
  std::vector<std::pair<std::string, std::optional<double>>> metrics;  // null: never
  std::vector<SummaryExpectation> expectations;
  std::string csv_file_name;  // "" if no CSV was recorded
  std::optional<FirmwareSize> firmware_size;
};
// Throws InputError for a file that is not such a summary, or a sweep's
// (several runs: compare their run directories one by one instead).
RunSummary ReadRunSummary(const std::filesystem::path& summary);

struct SerialLogLine {
  std::uint64_t cycle = 0;
  double time_s = 0.0;
  std::string direction;  // "fw>" or ">fw"
  std::string text;
  int file_line = 0;
};
std::vector<SerialLogLine> ReadSerialLog(const std::filesystem::path& log);

struct ProfileTiming {
  double max_us = 0.0;
  double p99_us = 0.0;
  double mean_us = 0.0;
};
struct ProfileVector {
  std::string name;
  std::uint64_t count = 0;
  ProfileTiming latency;
  ProfileTiming duration;
};
struct ProfileLoop {
  std::string source;
  ProfileTiming period;
  double jitter_us = 0.0;
};
struct RunProfile {
  std::vector<ProfileVector> vectors;
  std::optional<ProfileLoop> loop;
};
RunProfile ReadRunProfile(const std::filesystem::path& profile_json);

}  // namespace cosim
