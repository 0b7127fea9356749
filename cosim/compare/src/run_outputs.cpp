#include "cosim/run_outputs.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <fstream>
#include <system_error>

#include "cosim/input_error.h"

namespace cosim {
namespace {

[[noreturn]] void Fail(const std::filesystem::path& file, const YAML::Node& at, const std::string& detail) {
  const int line = at.IsDefined() ? at.Mark().line + 1 : 0;
  throw InputError(file.string() + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + detail);
}

// yaml-cpp reads JSON (a subset of YAML 1.2's flow style), with line numbers for messages.
YAML::Node LoadJson(const std::filesystem::path& file, std::string_view what) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": expected a readable " + std::string(what) + ", got none at this path");
  try {
    return YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw InputError(file.string() + ":" + std::to_string(e.mark.line + 1) + ": expected a " + std::string(what) +
                     " (JSON), got " + e.msg);
  }
}

YAML::Node Member(const std::filesystem::path& file, const YAML::Node& map, const char* key, const char* what) {
  if (!map.IsMap()) Fail(file, map, std::string("expected an object with `") + key + "`, got something else");
  YAML::Node value = map[key];
  if (!value.IsDefined()) Fail(file, map, std::string("expected `") + key + "` (" + what + "), got none");
  return value;
}

template <typename T>
T As(const std::filesystem::path& file, const YAML::Node& node, const char* key, const char* what) {
  const YAML::Node value = Member(file, node, key, what);
  try {
    return value.as<T>();
  } catch (const YAML::Exception&) {
    Fail(file, value,
         std::string("expected ") + what + " for `" + key + "`, got `" +
             (value.IsScalar() ? value.Scalar() : std::string("a list or object")) + "`");
  }
}

std::optional<double> NumberOrNull(const std::filesystem::path& file, const YAML::Node& value, const std::string& key) {
  if (value.IsNull()) return std::nullopt;
  try {
    return value.as<double>();
  } catch (const YAML::Exception&) {
    Fail(file, value,
         "expected a number or null for `" + key + "`, got `" + (value.IsScalar() ? value.Scalar() : "?") + "`");
  }
}

ProfileTiming Timing(const std::filesystem::path& file, const YAML::Node& stats, const char* key) {
  const YAML::Node s = Member(file, stats, key, "cycle statistics");
  return ProfileTiming{As<double>(file, s, "max_us", "a number"), As<double>(file, s, "p99_us", "a number"),
                       As<double>(file, s, "mean_us", "a number")};
}

}  // namespace

RunOutputs LocateRunOutputs(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw InputError(dir.string() + ": expected a run's output directory, got " +
                     (std::filesystem::exists(dir, ec) ? "a file" : "nothing at this path"));
  }
  std::vector<std::filesystem::path> summaries;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file(ec) || !name.ends_with(".json")) continue;
    if (name.ends_with(".profile.json") || name.ends_with(".compare.json")) continue;
    summaries.push_back(entry.path());
  }
  if (summaries.empty()) {
    throw InputError(dir.string() + ": expected a run's output directory with its <name>.json summary, got none");
  }
  std::sort(summaries.begin(), summaries.end());
  if (summaries.size() > 1) {
    throw InputError(dir.string() + ": expected one run summary, got " + std::to_string(summaries.size()) + " (" +
                     summaries[0].filename().string() + ", " + summaries[1].filename().string() + ")");
  }
  RunOutputs out;
  out.dir = dir;
  out.summary = summaries.front();
  const std::string file_name = out.summary.filename().string();
  out.stem = file_name.substr(0, file_name.size() - 5);
  const RunSummary summary = ReadRunSummary(out.summary);
  if (!summary.csv_file_name.empty() && std::filesystem::is_regular_file(dir / summary.csv_file_name, ec)) {
    out.csv = dir / summary.csv_file_name;
  } else if (!summary.csv_file_name.empty()) {
    throw InputError(out.summary.string() + ": expected its CSV " + summary.csv_file_name + " beside it, got none");
  }
  for (auto [path, ending] : {std::pair{&out.serial_log, ".serial.log"}, std::pair{&out.profile, ".profile.json"}}) {
    const auto candidate = dir / (out.stem + ending);
    if (std::filesystem::is_regular_file(candidate, ec)) *path = candidate;
  }
  return out;
}

RunSummary ReadRunSummary(const std::filesystem::path& file) {
  const YAML::Node root = LoadJson(file, "run summary");
  RunSummary s;
  s.scenario = As<std::string>(file, root, "scenario", "the scenario's name");
  const YAML::Node runs = Member(file, root, "runs", "the runs");
  if (!runs.IsSequence() || runs.size() != 1) {
    Fail(file, runs,
         "expected the summary of one run, got " +
             (runs.IsSequence() ? std::to_string(runs.size()) + " runs (a sweep)" : std::string("no list")));
  }
  const YAML::Node run = runs[0];
  s.outcome = As<std::string>(file, run, "outcome", "an outcome");
  s.outcome_detail = As<std::string>(file, run, "outcome_detail", "text");
  s.exit_code = As<int>(file, run, "exit_code", "a whole number");
  const std::string csv = As<std::string>(file, run, "csv", "a path");
  if (!csv.empty()) s.csv_file_name = std::filesystem::path(csv).filename().string();
  const YAML::Node metrics = Member(file, run, "metrics", "the metrics");
  if (!metrics.IsMap()) Fail(file, metrics, "expected an object of metrics, got something else");
  for (const auto& m : metrics) {
    const std::string name = m.first.as<std::string>();
    s.metrics.emplace_back(name, NumberOrNull(file, m.second, name));
  }
  const YAML::Node expectations = Member(file, run, "expectations", "the expectation results");
  if (!expectations.IsSequence())
    Fail(file, expectations, "expected a list of expectation results, got something else");
  for (const auto& e : expectations) {
    SummaryExpectation x;
    x.name = As<std::string>(file, e, "name", "text");
    x.line = As<int>(file, e, "line", "a line number");
    x.passed = As<bool>(file, e, "passed", "true or false");
    x.measured = NumberOrNull(file, Member(file, e, "measured", "a number or null"), "measured");
    s.expectations.push_back(std::move(x));
  }
  if (const YAML::Node fw = run["firmware"]; fw.IsDefined() && fw.IsMap()) {
    FirmwareSize size;
    size.flash_bytes = As<std::uint64_t>(file, fw, "flash_bytes", "a byte count");
    const YAML::Node ram = Member(file, fw, "ram_bytes", "a byte count or null");
    if (!ram.IsNull()) size.ram_bytes = As<std::uint64_t>(file, fw, "ram_bytes", "a byte count");
    s.firmware_size = size;
  }
  return s;
}

std::vector<SerialLogLine> ReadSerialLog(const std::filesystem::path& log) {
  std::ifstream in(log, std::ios::binary);
  if (!in) throw InputError(log.string() + ": expected a readable serial log, got none at this path");
  std::vector<SerialLogLine> lines;
  std::string text;
  int number = 0;
  while (std::getline(in, text)) {
    ++number;
    if (text.empty() || text[0] == '#') continue;
    // "<cycle> <time_s> <dir> <text>" (serial_log.h); the text may hold anything, spaces too.
    SerialLogLine line;
    line.file_line = number;
    const char* begin = text.data();
    const char* end = begin + text.size();
    auto [after_cycle, cycle_error] = std::from_chars(begin, end, line.cycle);
    const bool cycle_ok = cycle_error == std::errc() && after_cycle < end && *after_cycle == ' ';
    const char* time_begin = cycle_ok ? after_cycle + 1 : end;
    auto [after_time, time_error] = std::from_chars(time_begin, end, line.time_s);
    const bool time_ok = cycle_ok && time_error == std::errc() && after_time + 4 <= end && after_time[0] == ' ';
    const std::string_view direction = time_ok ? std::string_view(after_time + 1, 3) : std::string_view();
    if (!time_ok || (direction != "fw>" && direction != ">fw")) {
      throw InputError(log.string() + ":" + std::to_string(number) +
                       ": expected `<cycle> <time_s> fw>|>fw <text>`, got `" + text.substr(0, 60) + "`");
    }
    line.direction = std::string(direction);
    const char* rest = after_time + 4;
    line.text = rest < end ? std::string(rest + 1, end) : std::string();  // the space after dir, if any text
    lines.push_back(std::move(line));
  }
  return lines;
}

RunProfile ReadRunProfile(const std::filesystem::path& file) {
  const YAML::Node root = LoadJson(file, "ISR profile");
  RunProfile p;
  const YAML::Node vectors = Member(file, root, "vectors", "the interrupt vectors");
  if (!vectors.IsSequence()) Fail(file, vectors, "expected a list of vectors, got something else");
  for (const auto& v : vectors) {
    ProfileVector x;
    x.name = As<std::string>(file, v, "name", "a vector name");
    x.count = As<std::uint64_t>(file, v, "count", "a count");
    x.latency = Timing(file, v, "latency");
    x.duration = Timing(file, v, "duration");
    p.vectors.push_back(std::move(x));
  }
  const YAML::Node loop = Member(file, root, "loop", "the control loop or null");
  if (!loop.IsNull() && As<bool>(file, loop, "found", "true or false")) {
    ProfileLoop l;
    const YAML::Node source = loop["source"];
    l.source = source.IsDefined() ? source.as<std::string>() : As<std::string>(file, loop, "pin", "a pin");
    l.period = Timing(file, loop, "period");
    l.jitter_us = As<double>(file, loop, "jitter_us", "a number");
    p.loop = l;
  }
  return p;
}

}  // namespace cosim
