#include "cosim/run_report.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "cosim/atomic_file.h"
#include "cosim/build_version.h"
#include "cosim/elf_image.h"
#include "cosim/firmware_image.h"
#include "cosim/intel_hex.h"
#include "cosim/report_text.h"
#include "cosim/run_notes.h"

namespace cosim {
namespace {

std::string SuiteName(const RunReport& r) {
  return r.label.empty() ? r.scenario_name : r.scenario_name + "[" + r.label + "]";
}

void WriteFile(const std::filesystem::path& path, const std::string& text) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  AtomicFile file(path);
  file.Write(text.data(), text.size());
  file.Commit();
}

std::string ExpectationJson(const ExpectationResult& e) {
  return "{\"name\": " + JsonString(e.name) + ", \"passed\": " + (e.passed ? "true" : "false") +
         ", \"measured\": " + (e.measured ? JsonNumber(*e.measured) : "null") + ", \"unit\": " + JsonString(e.unit) +
         ", \"message\": " + JsonString(e.message) + ", \"line\": " + std::to_string(e.source_line) + "}";
}

std::string EndStopHitsJson(const EndStopLog& log) {
  std::string j = "{\"count\": " + std::to_string(log.count) + ", \"first\": [";
  for (std::size_t k = 0; k < log.first.size(); ++k) {
    const EndStopHit& hit = log.first[k];
    j += std::string(k == 0 ? "" : ", ") + "{\"t_s\": " + JsonNumber(hit.t_s) +
         ", \"stop\": " + (hit.far_stop ? "\"far\"" : "\"near\"") +
         ", \"impact_speed_m_per_s\": " + JsonNumber(hit.impact_speed_m_per_s) + "}";
  }
  return j + "]}";
}

std::string TestcasesXml(const std::string& suite, const std::filesystem::path& file,
                         const std::vector<ExpectationResult>& results) {
  std::string x;
  for (const ExpectationResult& e : results) {
    x += "    <testcase classname=\"" + suite + "\" name=\"" + XmlEscape(e.name) + "\"";
    if (e.passed) {
      x += "/>\n";
      continue;
    }
    x += ">\n      <failure message=\"" + XmlEscape(e.name + ": " + e.message) + "\">" +
         XmlEscape(file.string() + ":" + std::to_string(e.source_line) + ": " + e.name + ": " + e.message) +
         "</failure>\n    </testcase>\n";
  }
  return x;
}

// The sizes of the file the run loaded; a file that cannot be read now
// (replaced since) leaves them out rather than failing the report.
void ReadFirmwareSize(const std::filesystem::path& firmware, RunReport& r) {
  constexpr std::uint32_t kFlashBytes = 256 * 1024, kEepromBytes = 4096, kFuseBytes = 3;
  try {
    if (CheckFirmwareFile(firmware, "atmega2560") == FirmwareFormat::kIntelHex) {
      std::uint64_t flash = 0;
      for (const HexSegment& segment : ReadIntelHex(firmware, kFlashBytes, "atmega2560", kEepromBytes).segments) {
        flash += segment.bytes.size();
      }
      r.flash_bytes = flash;
    } else {
      const ElfImage image = ReadElfImage(firmware, {kFlashBytes, kEepromBytes, kFuseBytes});
      r.flash_bytes = image.flash_bytes_used;
      r.ram_bytes = image.ram_bytes;
    }
  } catch (const std::exception&) {
    r.flash_bytes.reset();
    r.ram_bytes.reset();
  }
}

// A run that broke (exit 3) or was stopped by a signal is reported as an
// <error>; an outcome the scenario expects is not.
bool Broke(const RunReport& r) { return r.exit_code == 3 || r.outcome == Outcome::kInterrupted; }

int Failures(const std::vector<ExpectationResult>& results) {
  int n = 0;
  for (const auto& e : results) n += e.passed ? 0 : 1;
  return n;
}

}  // namespace

RunReport MakeRunReport(const Scenario& scenario, const RunResult& run, std::string label) {
  RunReport r;
  r.scenario_name = scenario.name;
  r.scenario_file = scenario.source_file;
  r.label = std::move(label);
  r.controller = scenario.controller == Scenario::Controller::kModel ? "model" : "firmware";
  r.outcome = run.outcome;
  r.outcome_detail = run.detail;
  r.simulated_s = run.simulated_s;
  r.wall_s = run.wall_s;
  r.results = EvaluateExpectations(scenario, run);
  r.metrics = SummaryMetrics(scenario, run);
  r.notes = RunNotes(run);
  r.needs_elf = run.needs_elf;
  r.end_stops.count = run.end_stops.count;
  for (const EndStopHit& hit : run.end_stops.first) {
    if (r.end_stops.first.size() == EndStopLog::kKept) break;
    r.end_stops.first.push_back(hit);
  }
  for (const Expectation& e : scenario.expectations) r.end_stops_checked |= e.kind == Expectation::Kind::kEndStopHits;
  r.csv_path = run.csv_path;
  r.exit_code = ExitCodeFor(scenario, run, r.results);
  if (scenario.controller == Scenario::Controller::kFirmware) ReadFirmwareSize(scenario.firmware, r);
  return r;
}

namespace {
std::vector<ExpectationResult> MonteCarloResults(const RunSet& set) {
  std::vector<ExpectationResult> results;
  if (set.monte_carlo) {
    for (const MonteCarloCheck& c : set.monte_carlo->checks) results.push_back(c.result);
  }
  return results;
}

std::string MonteCarloJson(const MonteCarloReport& mc) {
  std::string j = ",\n  \"monte_carlo\": {\n    \"runs\": " + std::to_string(mc.runs_total) +
                  ",\n    \"only_run\": " + (mc.only_run == 0 ? std::string("null") : std::to_string(mc.only_run)) +
                  ",\n    \"scenario_seed\": " + std::to_string(mc.scenario_seed) + ",\n    \"run_draws\": [";
  for (std::size_t i = 0; i < mc.runs.size(); ++i) {
    const MonteCarloRunInfo& r = mc.runs[i];
    j += std::string(i == 0 ? "\n" : ",\n") + "      {\"run\": " + std::to_string(r.run_number) +
         ", \"label\": " + JsonString(r.label) + ", \"seed\": " + std::to_string(r.seed) + ", \"values\": {";
    for (std::size_t k = 0; k < r.values.size(); ++k) {
      const auto& [name, value] = r.values[k];
      j += (k == 0 ? "" : ", ") + JsonString(name) + ": " + (std::isfinite(value) ? ShortestDouble(value) : "null");
    }
    j += "}}";
  }
  j += mc.runs.empty() ? "],\n    \"checks\": [" : "\n    ],\n    \"checks\": [";
  for (std::size_t i = 0; i < mc.checks.size(); ++i) {
    const MonteCarloCheck& c = mc.checks[i];
    std::string check = ExpectationJson(c.result);
    check.pop_back();  // its closing brace: the worst runs go inside
    j += std::string(i == 0 ? "\n" : ",\n") + "      " + check + ", \"worst_runs\": [";
    for (std::size_t k = 0; k < c.worst.size(); ++k) {
      const WorstRun& w = c.worst[k];
      std::uint64_t seed = 0;
      for (const MonteCarloRunInfo& r : mc.runs) {
        if (r.run_number == w.run_number) seed = r.seed;
      }
      j += std::string(k == 0 ? "" : ", ") + "{\"run\": " + std::to_string(w.run_number) +
           ", \"seed\": " + std::to_string(seed) + ", \"outcome\": " + JsonString(w.outcome) +
           ", \"value\": " + JsonNumber(w.value) +
           ", \"command\": " + JsonString(mc.command + " --mc-run " + std::to_string(w.run_number)) + "}";
    }
    j += "]}";
  }
  j += mc.checks.empty() ? "]\n  }" : "\n    ]\n  }";
  return j;
}
}  // namespace

int CombinedExitCode(const RunSet& set) {
  int code = Failures(set.trends) > 0 || Failures(MonteCarloResults(set)) > 0 ? 1 : 0;
  for (const RunReport& r : set.runs) {
    if (r.exit_code > 128) return r.exit_code;  // interrupted: the command stops for it
  }
  for (const RunReport& r : set.runs) {
    if (r.exit_code == 3) return 3;
    if (r.exit_code != 0) code = r.exit_code;
  }
  return code;
}

namespace {
// The build that wrote the report (build_version.h), in both formats.
std::string VersionPropertiesXml() {
  const BuildVersion& v = CosimBuildVersion();
  std::string x;
  for (const auto& [name, value] :
       {std::pair{"cosim_version", v.project}, std::pair{"cosim_git_commit", v.git_commit},
        std::pair{"simavr_version", v.simavr}, std::pair{"simavr_patch_series", v.simavr_patches}}) {
    x += "      <property name=\"" + std::string(name) + "\" value=\"" + XmlEscape(std::string(value)) + "\"/>\n";
  }
  return x;
}

std::string VersionJson() {
  const BuildVersion& v = CosimBuildVersion();
  return "{\"version\": " + JsonString(std::string(v.project)) +
         ", \"git_commit\": " + JsonString(std::string(v.git_commit)) +
         ", \"simavr\": " + JsonString(std::string(v.simavr)) +
         ", \"simavr_patch_series\": " + JsonString(std::string(v.simavr_patches)) + "}";
}
}  // namespace

std::string JUnitXml(const RunSet& set) {
  const std::vector<ExpectationResult> mc_results = MonteCarloResults(set);
  int tests = int(set.trends.size() + mc_results.size()), failures = Failures(set.trends) + Failures(mc_results),
      errors = 0;
  for (const RunReport& r : set.runs) {
    tests += int(r.results.size());
    failures += Failures(r.results);
    if (Broke(r)) {
      ++tests;
      ++errors;
    }
  }
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<testsuites name=\"cosim\" tests=\"" + std::to_string(tests) + "\" failures=\"" + std::to_string(failures) +
       "\" errors=\"" + std::to_string(errors) + "\">\n";
  for (const RunReport& r : set.runs) {
    const bool fault = Broke(r);
    const std::string suite = XmlEscape(SuiteName(r));
    x += "  <testsuite name=\"" + suite + "\" tests=\"" + std::to_string(r.results.size() + (fault ? 1 : 0)) +
         "\" failures=\"" + std::to_string(Failures(r.results)) + "\" errors=\"" + std::to_string(fault ? 1 : 0) +
         "\" file=\"" + XmlEscape(r.scenario_file.string()) + "\">\n";
    x += "    <properties>\n" + VersionPropertiesXml();
    if (!r.sweep_value.empty()) {  // only then, so a numeric sweep's report is as it was
      x += "      <property name=\"sweep_value\" value=\"" + XmlEscape(r.sweep_value) + "\"/>\n";
    }
    x += "      <property name=\"end_stop_hits\" value=\"" + std::to_string(r.end_stops.count) + "\"/>\n";
    if (!r.end_stops.first.empty()) {
      char first[32];
      std::snprintf(first, sizeof first, "%.6f", r.end_stops.first.front().t_s);
      x += "      <property name=\"first_end_stop_hit_s\" value=\"" + std::string(first) + "\"/>\n";
    }
    x += "    </properties>\n";
    if (fault) {
      x += "    <testcase classname=\"" + suite + "\" name=\"run\">\n";
      x += "      <error type=\"" + std::string(OutcomeName(r.outcome)) + "\" message=\"" +
           XmlEscape(r.outcome_detail) + "\"/>\n";
      x += "    </testcase>\n";
    }
    x += TestcasesXml(suite, r.scenario_file, r.results);
    x += "  </testsuite>\n";
  }
  if (!set.trends.empty()) {
    const std::string suite = XmlEscape(set.scenario_name + "[sweep]");
    x += "  <testsuite name=\"" + suite + "\" tests=\"" + std::to_string(set.trends.size()) + "\" failures=\"" +
         std::to_string(Failures(set.trends)) + "\" errors=\"0\" file=\"" + XmlEscape(set.scenario_file.string()) +
         "\">\n";
    x += TestcasesXml(suite, set.scenario_file, set.trends);
    x += "  </testsuite>\n";
  }
  if (!mc_results.empty()) {
    const std::string suite = XmlEscape(set.scenario_name + "[monte_carlo]");
    x += "  <testsuite name=\"" + suite + "\" tests=\"" + std::to_string(mc_results.size()) + "\" failures=\"" +
         std::to_string(Failures(mc_results)) + "\" errors=\"0\" file=\"" + XmlEscape(set.scenario_file.string()) +
         "\">\n";
    x += TestcasesXml(suite, set.scenario_file, mc_results);
    x += "  </testsuite>\n";
  }
  x += "</testsuites>\n";
  return x;
}

std::string JsonSummary(const RunSet& set) {
  std::string j = "{\n  \"cosim_version\": " + VersionJson() + ",\n  \"scenario\": " + JsonString(set.scenario_name) +
                  ",\n  \"file\": " + JsonString(set.scenario_file.string()) +
                  ",\n  \"exit_code\": " + std::to_string(CombinedExitCode(set)) + ",\n  \"runs\": [";
  for (std::size_t i = 0; i < set.runs.size(); ++i) {
    const RunReport& r = set.runs[i];
    j += i == 0 ? "\n" : ",\n";
    j += "    {\n";
    j += "      \"label\": " + JsonString(r.label) + ",\n";
    if (!r.sweep_value.empty()) j += "      \"sweep_value\": " + JsonString(r.sweep_value) + ",\n";  // as in the JUnit
    j += "      \"controller\": " + JsonString(r.controller) + ",\n";
    j += "      \"outcome\": " + JsonString(std::string(OutcomeName(r.outcome))) + ",\n";
    j += "      \"outcome_detail\": " + JsonString(r.outcome_detail) + ",\n";
    j += "      \"exit_code\": " + std::to_string(r.exit_code) + ",\n";
    j += "      \"simulated_s\": " + JsonNumber(r.simulated_s) + ",\n";
    j += "      \"csv\": " + JsonString(r.csv_path.string()) + ",\n";
    j += "      \"end_stop_hits\": " + EndStopHitsJson(r.end_stops) + ",\n";
    if (r.flash_bytes) {
      j += "      \"firmware\": {\"flash_bytes\": " + std::to_string(*r.flash_bytes) +
           ", \"ram_bytes\": " + (r.ram_bytes ? std::to_string(*r.ram_bytes) : std::string("null")) + "},\n";
    }
    j += "      \"metrics\": {";
    for (std::size_t k = 0; k < r.metrics.size(); ++k) {
      j += (k == 0 ? "\n" : ",\n");
      j += "        " + JsonString(r.metrics[k].name) + ": " + JsonNumber(r.metrics[k].value);
    }
    j += "\n      },\n      \"expectations\": [";
    for (std::size_t k = 0; k < r.results.size(); ++k)
      j += (k == 0 ? "\n" : ",\n") + std::string(8, ' ') + ExpectationJson(r.results[k]);
    j += "\n      ],\n      \"notes\": [";
    for (std::size_t k = 0; k < r.notes.size(); ++k) j += (k == 0 ? "" : ", ") + JsonString(r.notes[k]);
    j += "]";
    // Only for a HEX firmware, so an ELF run's summary is as it was.
    if (!r.needs_elf.empty()) {
      j += ",\n      \"needs_elf\": [";
      for (std::size_t k = 0; k < r.needs_elf.size(); ++k) j += (k == 0 ? "" : ", ") + JsonString(r.needs_elf[k]);
      j += "]";
    }
    j += "\n    }";
  }
  j += "\n  ],\n  \"sweep_trends\": [";
  for (std::size_t k = 0; k < set.trends.size(); ++k)
    j += (k == 0 ? "\n" : ",\n") + std::string(4, ' ') + ExpectationJson(set.trends[k]);
  j += set.trends.empty() ? "]" : "\n  ]";
  // Only with a Monte Carlo, so every other summary is as it was.
  if (set.monte_carlo) j += MonteCarloJson(*set.monte_carlo);
  j += "\n}\n";
  return j;
}

void WriteJUnit(const std::filesystem::path& path, const RunSet& set) { WriteFile(path, JUnitXml(set)); }

void WriteJsonSummary(const std::filesystem::path& path, const RunSet& set) { WriteFile(path, JsonSummary(set)); }

}  // namespace cosim
