// `cosim merge DIR... --out OUT`: joins the shard files of `cosim run
// --shard K/N` (shard_file.h) into the JUnit, JSON and figure the unsharded
// run writes, byte for byte: the runs' reports in plan order, the sweep's or
// Monte Carlo's checks across them computed again from the scenario, and the
// runs' CSVs copied into OUT (their paths in the reports are OUT's).
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "across_runs.h"
#include "command.h"
#include "cosim/input_error.h"
#include "cosim/run_report.h"
#include "cosim/scenario_loader.h"
#include "cosim/shard_file.h"
#include "load_defaults.h"
#include "run_set_outputs.h"
#include "sweep_runner.h"
#include "verdict_printer.h"

namespace cosim::app {
namespace {

struct MergeOptions {
  std::vector<std::string> inputs;  // shard files or directories holding them
  std::string out_dir;
  std::string junit_path;
  std::string json_path;
  bool plot = false;
};

bool IsShardFileName(const std::string& name) {
  return name.find(".shard-") != std::string::npos && name.find("-of-") != std::string::npos && name.ends_with(".json");
}

std::vector<std::filesystem::path> ShardFiles(const std::vector<std::string>& inputs) {
  std::vector<std::filesystem::path> files;
  for (const std::string& input : inputs) {
    if (!std::filesystem::is_directory(input)) {
      files.emplace_back(input);
      continue;
    }
    std::vector<std::filesystem::path> found;
    for (const auto& entry : std::filesystem::directory_iterator(input)) {
      if (entry.is_regular_file() && IsShardFileName(entry.path().filename().string())) found.push_back(entry.path());
    }
    if (found.empty()) throw InputError(input + ": expected shard files (<stem>.shard-K-of-N.json), got none");
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
  }
  return files;
}

// The first shard's say on what was run; every other shard must agree.
void CheckSameRun(const ShardFile& first, const std::filesystem::path& first_path, const ShardFile& s,
                  const std::filesystem::path& path) {
  const auto differs = [&](const std::string& what) {
    throw InputError(path.string() + ": expected a shard of the same run as " + first_path.string() + ", got another " +
                     what);
  };
  if (s.scenario_file != first.scenario_file) differs("scenario (" + s.scenario_file.string() + ")");
  if (s.scenario_hash != first.scenario_hash) differs("version of the scenario file");
  if (s.seed != first.seed) differs("--seed");
  if (s.duration_s != first.duration_s) differs("--duration");
  if (s.shards != first.shards) differs("shard count (" + std::to_string(s.shards) + ")");
  if (s.total_runs != first.total_runs) differs("number of runs");
}

// Every shard file once, each of the same run; throws InputError otherwise.
std::vector<ShardFile> ReadShards(const std::vector<std::filesystem::path>& paths) {
  std::vector<ShardFile> shards;
  std::map<std::uint32_t, std::filesystem::path> seen;
  for (const auto& path : paths) {
    shards.push_back(ReadShardFile(path));
    const ShardFile& s = shards.back();
    CheckSameRun(shards.front(), paths.front(), s, path);
    if (s.shard < 1 || s.shard > s.shards) throw InputError(path.string() + ": expected shard K of N with 1 <= K <= N");
    if (const auto it = seen.find(s.shard); it != seen.end()) {
      throw InputError(path.string() + ": expected each shard once, got shard " + std::to_string(s.shard) +
                       " again (also " + it->second.string() + ")");
    }
    seen[s.shard] = path;
  }
  for (std::uint32_t k = 1; k <= shards.front().shards; ++k) {
    if (!seen.contains(k)) {
      throw InputError("cosim merge: expected all " + std::to_string(shards.front().shards) +
                       " shards, got none for shard " + std::to_string(k) + " of " +
                       std::to_string(shards.front().shards));
    }
  }
  return shards;
}

// The scenario the shards ran, with their seed and duration; its runs
// planned again must be the shards' runs.
Scenario ScenarioOf(const ShardFile& first, std::vector<PlannedRun>& plans) {
  if (FileHash(first.scenario_file) != first.scenario_hash) {
    throw InputError(first.scenario_file.string() + ": expected the scenario file the shards ran, got a changed file");
  }
  Scenario scenario = LoadScenario(first.scenario_file, DefaultLoadOptions());
  if (first.seed) scenario.seed = *first.seed;
  if (first.duration_s) scenario.duration_s = *first.duration_s;
  plans = PlanRuns(scenario, first.scenario_file.stem().string());
  if (plans.size() != first.total_runs) {
    throw InputError(first.scenario_file.string() + ": expected " + std::to_string(first.total_runs) +
                     " runs as the shards planned, got " + std::to_string(plans.size()));
  }
  return scenario;
}

// The shards' run reports in plan order, each run's CSV copied into OUT
// (it lies beside its shard file) and named there.
std::vector<RunReport> MergedRuns(const std::vector<ShardFile>& shards, const std::vector<std::filesystem::path>& paths,
                                  const std::vector<PlannedRun>& plans, const std::filesystem::path& out_dir) {
  std::vector<std::optional<RunReport>> reports(plans.size());
  for (std::size_t s = 0; s < shards.size(); ++s) {
    for (std::size_t k = 0; k < shards[s].runs.size(); ++k) {
      const std::size_t index = shards[s].run_indices[k];
      RunReport report = shards[s].runs[k];
      if (index >= plans.size() || !InShard(index, shards[s].shard, shards[s].shards) || reports[index] ||
          report.label != plans[index].label) {
        throw InputError(paths[s].string() + ": expected run " + std::to_string(index) + " to be " +
                         plans[index < plans.size() ? index : 0].label + " of this shard, got " + report.label);
      }
      if (!report.csv_path.empty()) {
        const std::filesystem::path name = report.csv_path.filename();
        const std::filesystem::path from = paths[s].parent_path() / name;
        const std::filesystem::path to = out_dir / name;
        std::filesystem::create_directories(out_dir);
        std::error_code same;
        if (!std::filesystem::equivalent(from, to, same)) {
          std::filesystem::copy_file(from, to, std::filesystem::copy_options::overwrite_existing);
        }
        report.csv_path = to;
      }
      report.sweep_value = plans[index].sweep_value;  // the plan's, as `cosim run` reports it
      reports[index] = std::move(report);
    }
  }
  std::vector<RunReport> runs;
  for (std::size_t i = 0; i < reports.size(); ++i) {
    if (!reports[i]) throw InputError("cosim merge: no shard has run " + plans[i].label);
    runs.push_back(std::move(*reports[i]));
  }
  return runs;
}

// The runs that failed an expectation or broke, with their PASS/FAIL lines.
void PrintFailedRuns(const RunSet& set) {
  for (const RunReport& r : set.runs) {
    bool passed = true;
    for (const ExpectationResult& e : r.results) passed &= e.passed;
    if (!passed || r.exit_code != 0) {
      std::printf("run             %s: %s, exit %d\n", r.label.c_str(), std::string(OutcomeName(r.outcome)).c_str(),
                  r.exit_code);
      PrintExpectations(r.results);
    }
  }
}

int Merge(const MergeOptions& options) {
  std::vector<ShardFile> shards;
  Scenario scenario;
  std::vector<PlannedRun> plans;
  RunSet set;
  const std::filesystem::path out_dir(options.out_dir);
  try {
    const std::vector<std::filesystem::path> paths = ShardFiles(options.inputs);
    shards = ReadShards(paths);
    scenario = ScenarioOf(shards.front(), plans);
    set.runs = MergedRuns(shards, paths, plans, out_dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cosim: %s\n", MessageOf(e).c_str());
    return kExitInvalidInput;
  }
  set.scenario_name = scenario.name;
  set.scenario_file = scenario.source_file;
  const ShardFile& first = shards.front();
  const std::string stem = first.scenario_file.stem().string();
  std::printf("merged          %zu shards, %zu runs of %s\n", shards.size(), set.runs.size(),
              first.scenario_file.string().c_str());
  PrintFailedRuns(set);
  AddAcrossRunChecks(scenario, plans, first.scenario_file.string(), 0, set);
  PrintAcrossRunChecks(set);

  const ReportPaths reports = ReportPathsFor(out_dir, stem, options.junit_path, options.json_path);
  if (!WriteReports(reports, set)) return kExitInvalidInput;
  std::printf("\njunit           %s\njson            %s\n", reports.junit.string().c_str(),
              reports.json.string().c_str());
  if (options.plot || scenario.recording.plot) {
    DrawSetFigure(set, scenario.monte_carlo.has_value(), reports, out_dir, stem);
  }
  return PrintVerdict(set);
}

}  // namespace

void AddMergeCommand(CLI::App& app, CommandResult& result) {
  auto options = std::make_shared<MergeOptions>();
  CLI::App* merge = app.add_subcommand(
      "merge", "join the shard files of `cosim run --shard K/N` into the reports the unsharded run writes");
  merge->add_option("shards", options->inputs, "shard files, or directories holding them")
      ->required()
      ->check(CLI::ExistingPath);
  merge->add_option("--out", options->out_dir, "directory for the merged reports and the runs' CSVs")
      ->required()
      ->check(Utf8Path());
  merge->add_option("--junit", options->junit_path, "JUnit XML report (default <out>/<name>.junit.xml)");
  merge->add_option("--json", options->json_path, "JSON summary (default <out>/<name>.json)");
  merge->add_flag("--plot", options->plot, "draw <out>/<name>.png from the runs' CSVs, as `cosim run --plot`");
  merge->callback([options, &result] { result.exit_code = Merge(*options); });
}

}  // namespace cosim::app
