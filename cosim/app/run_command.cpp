// `cosim run SCENARIO`: runs a scenario - its firmware against the plant in
// lockstep, or the model controller (`controller: model`) - once or once per
// sweep value, records it, checks its expectations, writes the JUnit and JSON
// reports (and with --plot a PNG) and prints a summary. Exit codes: command.h.
#include <unistd.h>

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "across_runs.h"
#include "animation_invoker.h"
#include "baseline_compare.h"
#include "command.h"
#include "cosim/counter_check.h"
#include "cosim/engine.h"
#include "cosim/mil_runner.h"
#include "cosim/run_notes.h"
#include "cosim/run_report.h"
#include "cosim/scenario_loader.h"
#include "cosim/shard_file.h"
#include "cosim/sweep.h"
#include "cosim/units.h"
#include "debug_session.h"
#include "live_session.h"
#include "load_defaults.h"
#include "run_set_outputs.h"
#include "shard_option.h"
#include "stale_outputs.h"
#include "stop_signals.h"
#include "sweep_runner.h"
#include "verdict_printer.h"

namespace cosim::app {
namespace {

struct RunOptions {
  std::string scenario;
  std::string out_dir;  // default: cosim-out/<scenario stem>
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
  std::string core;  // --core: overrides the scenario's `core`
  bool vcd = false;
  bool realtime = false;
  bool stop_on_fall = false;
  bool quiet = false;
  std::string junit_path;  // default: <out>/<stem>.junit.xml
  std::string json_path;   // default: <out>/<stem>.json
  bool plot = false;       // <out>/<stem>.png
  bool animate = false;    // <out>/<stem>.mp4 (or .gif)
  AnimationSettings animation;
  unsigned jobs = 0;              // parallel runs of a sweep; 0: one per core
  DebugOptions debug;             // --profile, --serial-tcp, --gdb (debug_session.h)
  std::string firmware;           // replaces the scenario's `firmware:`
  std::string baseline_dir;       // compare the run against this run's outputs (baseline_compare.h)
  std::string baseline_firmware;  // run this build first into <out>/baseline, then compare
  bool compared = false;          // one of --baseline-firmware's two runs
  bool live = false;              // --live [[HOST:]PORT] (live_session.h)
  bool live_paused = false;       // --live-paused: wait for a page's resume
  std::string live_endpoint;
  std::string push_replay;   // an earlier live run's <stem>.pushes.log
  std::uint32_t mc_run = 0;  // --mc-run N: only that Monte Carlo run
  ShardSpec shard;           // --shard K/N (shard_option.h)
};

constexpr const char* kDefaultLivePort = "8765";

std::filesystem::path OutDir(const RunOptions& options) {
  const std::string stem = std::filesystem::path(options.scenario).stem().string();
  return options.out_dir.empty() ? std::filesystem::path("cosim-out") / stem : std::filesystem::path(options.out_dir);
}

void PrintProgress(const Progress& p, bool tty) {
  const double factor = p.wall_s > 0.0 ? p.simulated_s / p.wall_s : 0.0;
  std::fprintf(stderr, "%s%8.3f / %.3f s simulated, %6.1f s wall (%.2fx real time), theta %7.2f deg, x %.3f m%s",
               tty ? "\r" : "", p.simulated_s, p.duration_s, p.wall_s, factor, p.theta_deg, p.cart_position_m,
               tty ? "" : "\n");
  std::fflush(stderr);
}

void PrintSummary(const Scenario& s, const RunResult& r) {
  std::printf("scenario        %s (%s)\n", s.name.c_str(), s.source_file.string().c_str());
  std::printf("outcome         %s: %s\n", std::string(OutcomeName(r.outcome)).c_str(), r.detail.c_str());
  if (r.site) {
    // With no symbol there (a HEX) the symbol is the PC again: said once.
    char pc[16];
    std::snprintf(pc, sizeof pc, "0x%05x", r.site->pc_byte_address);
    const bool named = r.site->symbol != pc;
    std::printf("  where         cycle %" PRIu64 " (t = %.6f s), PC %s%s%s\n", r.site->cycle.count,
                ToSeconds(r.site->cycle, kMegaCpuHz), pc, named ? " " : "", named ? r.site->symbol.c_str() : "");
  }
  std::printf("simulated       %.6f s (%" PRIu64 " cycles)\n", r.simulated_s, r.simulated.count);
  std::printf("wall            %.3f s (%.2fx real time)\n", r.wall_s, r.realtime_factor);
  if (s.controller == Scenario::Controller::kFirmware) {
    std::printf("core            %s%s%s\n", ExecutionCoreName(r.core), r.core_note.empty() ? "" : ": ",
                r.core_note.c_str());
  }
  std::printf("max |angle|     %.2f deg (free pendulum, after the last release)\n", r.max_abs_theta_deg);
  if (r.fell_at_s) std::printf("fell            at t = %.3f s\n", *r.fell_at_s);
  std::printf("final           cart %.4f m, angle %.2f deg, %" PRIu64 " end-stop hits\n", r.final_cart_position_m,
              r.final_theta_deg, r.end_stops.count);
  if (r.end_stops.count > 0) {
    std::printf("end stops       %s%s\n", DescribeEndStopHits(r.end_stops.count, r.end_stops.first).c_str(),
                s.controller == Scenario::Controller::kModel ? " (crossings: the model's cart has no stops)" : "");
  }
  if (s.controller == Scenario::Controller::kModel) {
    std::printf("sensors         exact (model controller: no firmware, encoder or sonar)\n");
    for (const auto& note : RunNotes(r)) std::printf("note            %s\n", note.c_str());
    if (!r.csv_path.empty()) std::printf("file            %s\n", r.csv_path.string().c_str());
    return;
  }
  // The count sent is the rig's (x4 from its power-on count); the firmware's
  // counter is in its own convention, which the check maps the count into.
  std::printf("encoder         %" PRIu64 " edges sent, count sent %" PRId64 " (x4, the rig's frame)",
              r.encoder_edges_sent, r.encoder_count_sent);
  if (r.encoder_count_firmware && r.encoder_check.convention_mismatch) {
    std::printf(", firmware counter %" PRId64
                ": no x1/x2/x4 +/- convention fits it (scale/sign mismatch, not lost edges)",
                *r.encoder_count_firmware);
  } else if (r.encoder_count_firmware) {
    std::printf(", firmware counter %" PRId64 " in its own convention (%s); %" PRIu64 " of %" PRIu64
                " settled samples off it (lost edges)",
                *r.encoder_count_firmware, DescribeConvention(r.encoder_check).c_str(), r.encoder_check.mismatches,
                r.encoder_check.samples_checked);
  } else if (!r.encoder_check.unavailable_reason.empty()) {
    std::printf(" (%s)", r.encoder_check.unavailable_reason.c_str());
  } else {
    std::printf(" (no firmware counter symbol '%s')", s.recording.encoder_counter_symbol.c_str());
  }
  std::printf("\n");
  if (!r.needs_elf.empty()) {
    std::printf("needs the ELF   (the firmware is a HEX)");
    for (std::size_t i = 0; i < r.needs_elf.size(); ++i)
      std::printf("%s%s", i == 0 ? " " : "; ", r.needs_elf[i].c_str());
    std::printf("\n");
  }
  std::printf("sonar           %" PRIu64 " echoes, %" PRIu64 " triggers ignored while busy, %" PRIu64
              " sooner than its %.4g ms echo cycle\n",
              r.sonar_measurements, r.sonar_ignored_triggers, r.sonar_early_triggers, r.sonar_min_cycle_s * 1e3);
  if (r.watchdog_resets > 0) std::printf("watchdog        %" PRIu64 " resets\n", r.watchdog_resets);
  for (const auto& note : RunNotes(r)) std::printf("note            %s\n", note.c_str());
  for (const auto& m : r.emulator_messages) std::printf("simavr          %s\n", m.c_str());
  for (const auto* path : {&r.csv_path, &r.vcd_path, &r.serial_log_path}) {
    if (!path->empty()) std::printf("file            %s\n", path->string().c_str());
  }
}

// The scenario with the command line's overrides, or nullopt after the one
// line that says why not.
std::optional<Scenario> LoadForRun(const RunOptions& options) {
  try {
    LoadOptions load = DefaultLoadOptions();
    load.firmware_override = options.firmware;
    Scenario scenario = LoadScenario(options.scenario, load);
    if (options.seed && scenario.sweep && scenario.sweep->kind == SweepKind::kSeed) {
      // The sweep gives every run its seed: one from the command line would be lost.
      throw InputError("--seed: expected none for " + options.scenario + ", whose sweep varies the seed, got " +
                       std::to_string(*options.seed));
    }
    if (options.seed) scenario.seed = *options.seed;
    if (options.duration_s) scenario.duration_s = *options.duration_s;
    if (!options.core.empty()) scenario.core = *ParseExecutionCore(options.core);
    return scenario;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cosim: %s\n", e.what());
    return std::nullopt;
  }
}

// Why the options cannot run this scenario (before its runs are planned), or "".
std::string RefusedForScenario(const RunOptions& options, const Scenario& scenario) {
  if (scenario.controller == Scenario::Controller::kModel && !(options.firmware + options.baseline_firmware).empty()) {
    return "--firmware and --baseline-firmware need a firmware scenario; " + options.scenario +
           " runs the model controller";
  }
  if ((scenario.sweep || scenario.monte_carlo) && (options.compared || !options.baseline_dir.empty())) {
    return "--baseline and --baseline-firmware compare one run, not a sweep or Monte Carlo (" + options.scenario + ")";
  }
  return {};
}

// Why the options cannot make these `runs` runs of the scenario, or "".
std::string RefusedForRuns(const RunOptions& options, const Scenario& scenario, std::size_t runs) {
  const bool single = runs == 1;
  const bool model = scenario.controller == Scenario::Controller::kModel;
  if (!single && options.debug.any()) {
    return "--profile, --serial-tcp and --gdb debug one run, not a sweep of " + std::to_string(runs);
  }
  if (model && options.debug.any()) {
    return "--profile, --serial-tcp and --gdb debug firmware; " + options.scenario + " runs the model controller";
  }
  if ((options.live || !options.push_replay.empty()) && (!single || model)) {
    return "--live and --push-replay run one firmware scenario, not " +
           (single ? std::string("the model controller") : std::to_string(runs) + " runs of a sweep or Monte Carlo");
  }
  if (options.live_paused && !options.live) return "--live-paused needs --live";
  if (options.live && (!options.debug.serial_tcp.empty() || !options.debug.serial_replay.empty())) {
    return "--live's console and --serial-tcp/--serial-replay both feed UART0: use one";
  }
  return {};
}

// What every run of this command shares: its options and the engine's.
struct RunContext {
  const RunOptions& options;
  EngineOptions engine_options;
  std::filesystem::path out_dir;
};

RunResult RunModelPlan(const RunContext& context, const PlannedRun& plan, VerdictBuilder& verdict) {
  MilOptions mil;
  if (plan.scenario.recording.csv) mil.out_dir = context.out_dir;
  mil.file_stem = plan.file_stem;
  mil.stop_on_fall = context.options.stop_on_fall;
  mil.keep_samples = false;
  mil.stop_requested = &StopSignal;
  mil.sink = &verdict;
  return RunModelInTheLoop(plan.scenario, mil);
}

RunResult RunFirmwarePlan(const RunContext& context, const PlannedRun& plan, VerdictBuilder& verdict) {
  const RunOptions& options = context.options;
  EngineOptions run_options = context.engine_options;
  run_options.file_stem = plan.file_stem;
  // A debug session rewrites the serial log from every byte (its TCP or
  // replayed input merged in): the port must keep them. No run keeps
  // its samples: the verdict reads them as they are made.
  run_options.keep_samples = false;
  run_options.keep_serial = options.debug.any() || options.live;
  run_options.sink = &verdict;
  Scenario scenario_to_run = plan.scenario;
  std::unique_ptr<LiveView> live;
  if (options.live) {
    // The view paces the run itself (its speed control), and a person
    // watching or pausing is not a run that hangs.
    live = std::make_unique<LiveView>(plan.scenario,
                                      options.live_endpoint.empty() ? kDefaultLivePort : options.live_endpoint,
                                      options.realtime ? 1.0 : 0.0, options.live_paused, &verdict, &StopSignal);
    run_options.sink = live.get();
    run_options.realtime = false;
    scenario_to_run.wall_clock_limit_s = std::numeric_limits<double>::infinity();
  }
  Engine engine(scenario_to_run, run_options);
  if (live) live->Attach(engine);
  std::unique_ptr<PushReplay> push_replay;
  if (!options.push_replay.empty()) {
    push_replay = std::make_unique<PushReplay>(options.push_replay);
    engine.AddHook(push_replay.get());
  }
  DebugSession debug(engine, options.debug, run_options);
  RunResult result = engine.Run();
  debug.Report(result);
  const std::filesystem::path out_base =
      run_options.out_dir.empty() ? std::filesystem::path() : run_options.out_dir / run_options.file_stem;
  if (live) live->Report(engine, result, out_base);
  if (push_replay) {
    std::printf("push replay     %zu pushes given again from %s\n", push_replay->size(), options.push_replay.c_str());
  }
  return result;
}

// One run's progress on stderr: on a terminal one line updated in place, in
// a log a line every 10 s.
struct ProgressLine {
  bool tty = ::isatty(STDERR_FILENO) != 0;
  bool printed = false;
  double last_logged_s = -1e9;
  void operator()(const Progress& p) {
    if (!tty && p.wall_s - last_logged_s < 10.0) return;
    last_logged_s = p.wall_s;
    PrintProgress(p, tty);
    printed = true;
  }
};

EngineOptions EngineOptionsFor(const RunOptions& options, const std::filesystem::path& out_dir, const std::string& stem,
                               ProgressLine* progress) {
  EngineOptions engine_options;
  engine_options.stop_requested = &StopSignal;
  engine_options.out_dir = out_dir;
  engine_options.file_stem = stem;
  engine_options.vcd = options.vcd;
  engine_options.realtime = options.realtime;
  engine_options.stop_on_fall = options.stop_on_fall;
  if (!options.quiet && progress) {
    engine_options.on_progress = [progress](const Progress& p) { (*progress)(p); };
  }
  return engine_options;
}

// Prints the runs that could not be made; their exit code (a firmware fault
// first), or kExitOk when every run was made.
int RunErrors(const std::vector<PlannedRun>& plans, const std::vector<RunOutcome>& outcomes) {
  int error_exit = kExitOk;
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    if (outcomes[i].error.empty()) continue;
    std::fprintf(stderr, "cosim: %s%s\n", plans[i].label.empty() ? "" : (plans[i].label + ": ").c_str(),
                 outcomes[i].error.c_str());
    if (error_exit != kExitFirmwareFault) error_exit = outcomes[i].error_exit_code;
  }
  return error_exit;
}

// One planned run; the verdict reads it as it records (no samples kept:
// memory does not grow with the duration).
RunResult RunPlan(const RunContext& context, const PlannedRun& plan) {
  auto verdict = std::make_shared<VerdictBuilder>(plan.scenario);
  RunResult result;
  if (const int signal_number = StopSignal()) {  // a sweep's runs not yet started when it came
    result.outcome = Outcome::kInterrupted;
    result.stop_signal = signal_number;
    result.detail = "not started: stopped by signal " + std::to_string(signal_number);
  } else if (plan.scenario.controller == Scenario::Controller::kModel) {
    result = RunModelPlan(context, plan, *verdict);
  } else {
    result = RunFirmwarePlan(context, plan, *verdict);
  }
  result.live_sink = std::move(verdict);
  return result;
}

// Prints each run's summary and gathers its report.
RunSet ReportRuns(const Scenario& scenario, const std::vector<PlannedRun>& plans,
                  const std::vector<RunOutcome>& outcomes) {
  RunSet set;
  set.scenario_name = scenario.name;
  set.scenario_file = scenario.source_file;
  const bool single = plans.size() == 1;
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    const PlannedRun& plan = plans[i];
    const RunResult& result = outcomes[i].result;
    if (!single) std::printf("%srun             %s\n", i == 0 ? "" : "\n", plan.label.c_str());
    PrintSummary(plan.scenario, result);
    set.runs.push_back(MakeRunReport(plan.scenario, result, plan.label));
    set.runs.back().sweep_value = plan.sweep_value;
    PrintMetrics(set.runs.back().metrics);
    PrintExpectations(set.runs.back().results);
    PrintUncheckedEndStops(set.runs.back());
  }
  return set;
}

// --plot and --animate: a Monte Carlo's figure is a histogram per metric,
// anything else its runs' CSVs overlaid.
void DrawFigures(const RunOptions& options, const Scenario& scenario, const std::vector<PlannedRun>& plans,
                 const std::vector<RunOutcome>& outcomes, const RunSet& set, const ReportPaths& reports,
                 const std::filesystem::path& out_dir, const std::string& stem) {
  // A signal during one figure leaves out the next.
  const auto running = [] { return StopSignal() == 0; };
  if ((options.plot || scenario.recording.plot) && running()) {
    const bool histograms = scenario.monte_carlo.has_value() && options.mc_run == 0;
    DrawSetFigure(set, histograms, reports, out_dir, stem);
  }
  if ((options.animate || scenario.recording.animation) && running()) {
    const AnimationResult animated = MakeAnimation(out_dir, stem, scenario.name, plans, outcomes, options.animation);
    if (!animated.written.empty()) std::printf("animation       %s\n", animated.written.string().c_str());
    if (!animated.message.empty()) std::fprintf(stderr, "cosim: --animate: %s\n", animated.message.c_str());
  }
}

// The exit code of the whole command, printed: the runs' verdict and, with
// --baseline, the comparison's.
int FinalVerdict(const RunOptions& options, const Scenario& scenario, const RunSet& set,
                 const std::filesystem::path& out_dir) {
  if (const int signal_number = StopSignal()) {
    std::printf("verdict         interrupted by signal %d (exit %d)\n", signal_number, 128 + signal_number);
    return 128 + signal_number;
  }
  const int code = PrintVerdict(set);
  if (options.baseline_dir.empty()) return code;
  std::printf("\n");
  CompareRequest compare;
  compare.baseline_dir = options.baseline_dir;
  compare.run_dir = out_dir;
  compare.config = scenario.compare;
  compare.plot = options.plot || scenario.recording.plot;
  const int compared = CompareAndReport(compare);
  return compared == kExitInvalidInput ? compared : std::max(code, compared);
}

int RunScenario(const RunOptions& options) {
  const std::optional<Scenario> loaded = LoadForRun(options);
  if (!loaded) return kExitInvalidInput;
  const Scenario& scenario = *loaded;
  if (const std::string refused = RefusedForScenario(options, scenario); !refused.empty()) {
    std::fprintf(stderr, "cosim: %s\n", refused.c_str());
    return kExitInvalidInput;
  }
  const std::string stem = std::filesystem::path(options.scenario).stem().string();
  const std::filesystem::path out_dir = OutDir(options);
  std::vector<PlannedRun> plans;
  std::size_t total_runs = 0;
  std::vector<std::size_t> shard_indices;
  try {
    plans = PlanRuns(scenario, stem, options.mc_run);
    total_runs = plans.size();
    shard_indices = TakeShard(options.shard, plans);
    if (const std::string refused = RefusedForRuns(options, scenario, plans.size()); !refused.empty()) {
      throw InputError(refused);
    }
    RemoveStaleOutputs(out_dir, stem, scenario.sweep.has_value() || scenario.monte_carlo.has_value());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cosim: %s\n", e.what());
    return kExitInvalidInput;
  }
  CatchStopSignals();

  const bool single = plans.size() == 1;
  ProgressLine progress;
  // Progress is for one run; a sweep's parallel runs report when done.
  const RunContext context{options, EngineOptionsFor(options, out_dir, stem, single ? &progress : nullptr), out_dir};
  const std::vector<RunOutcome> outcomes =
      RunAll(plans, options.jobs, [&context](const PlannedRun& plan) { return RunPlan(context, plan); });
  if (progress.printed && progress.tty) std::fprintf(stderr, "\n");
  if (const int error_exit = RunErrors(plans, outcomes); error_exit != kExitOk) return error_exit;

  RunSet set = ReportRuns(scenario, plans, outcomes);
  if (options.shard.sharded()) {  // the checks across runs and the reports are `cosim merge`'s
    return WriteShard(options.shard, options.scenario, options.seed, options.duration_s, total_runs, shard_indices,
                      out_dir / ShardFileName(stem, options.shard.index, options.shard.count), set);
  }
  AddAcrossRunChecks(scenario, plans, options.scenario, options.mc_run, set);
  PrintAcrossRunChecks(set);
  const ReportPaths reports = ReportPathsFor(out_dir, stem, options.junit_path, options.json_path);
  if (!WriteReports(reports, set)) return kExitInvalidInput;
  std::printf("%sjunit           %s\njson            %s\n", single ? "" : "\n", reports.junit.string().c_str(),
              reports.json.string().c_str());
  DrawFigures(options, scenario, plans, outcomes, set, reports, out_dir, stem);
  return FinalVerdict(options, scenario, set, out_dir);
}

// --baseline-firmware: the same scenario and seed with the baseline build
// into <out>/baseline, then the run itself compared against it.
int RunAgainstBaselineFirmware(const RunOptions& options) {
  RunOptions baseline = options;
  baseline.firmware = options.baseline_firmware;
  baseline.baseline_firmware.clear();
  baseline.baseline_dir.clear();
  baseline.out_dir = (OutDir(options) / "baseline").string();
  baseline.junit_path.clear();
  baseline.json_path.clear();
  baseline.plot = false;
  baseline.animate = false;
  baseline.live = false;  // the view shows the build under test; a --push-replay applies to both
  baseline.compared = true;
  std::printf("baseline        %s in %s\n", baseline.firmware.c_str(), baseline.out_dir.c_str());
  const int baseline_code = RunScenario(baseline);
  if (baseline_code == kExitInvalidInput || baseline_code > 128) return baseline_code;
  std::printf("\n");
  RunOptions run = options;
  run.baseline_firmware.clear();
  run.baseline_dir = baseline.out_dir;
  run.compared = true;
  return RunScenario(run);
}

// A number in (0, most]: a bad one is invalid input, named with its value.
CLI::Validator PositiveAtMost(double most, const std::string& most_text) {
  return CLI::Validator(
      [most, most_text](std::string& value) -> std::string {
        double number = 0.0;
        if (CLI::detail::lexical_cast(value, number) && number > 0.0 && number <= most) return std::string();
        return "expected a number > 0 and at most " + most_text + ", got `" + value + "`";
      },
      "NUMBER>0");
}

// CLI11 alone would wrap -1 and clamp 2^64 to 2^64 - 1.
CLI::Validator SeedValidator() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        return ParseWholeNumber(value) ? std::string()
                                       : "expected " + std::string(kWholeNumberRange) + ", got `" + value + "`";
      },
      "SEED");
}

// The scenario's `duration` has the same cap.
CLI::Validator DurationValidator() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        double seconds = 0.0;
        const bool number = CLI::detail::lexical_cast(value, seconds);
        if (!number || !(seconds > 0.0)) return "expected a number of seconds > 0, got `" + value + "`";
        if (!(seconds <= kMaxDuration_s)) {
          return "expected at most " + std::to_string(int(kMaxDuration_s)) + " s (24 h), got `" + value + "`";
        }
        return std::string();
      },
      "SECONDS>0");
}

// What a run writes beside its CSV, and how it says so.
void AddOutputOptions(CLI::App* run, RunOptions& o) {
  RunOptions* options = &o;
  run->add_flag("--vcd", options->vcd, "also write a VCD of the wired pins (GTKWave)");
  run->add_flag("--realtime", options->realtime, "pace simulated time to the wall clock");
  run->add_flag("--stop-on-fall", options->stop_on_fall, "end the run when the pendulum falls");
  run->add_flag("--quiet", options->quiet, "no progress line");
  run->add_option("--junit", options->junit_path, "JUnit XML report (default <out>/<name>.junit.xml)");
  run->add_option("--json", options->json_path, "JSON summary with the metrics (default <out>/<name>.json)");
  run->add_flag("--plot", options->plot, "draw <out>/<name>.png (python3-matplotlib; a sweep's runs overlaid)");
  run->add_flag("--animate", options->animate,
                "draw <out>/<name>.mp4 (ffmpeg; without it a GIF) of the cart and pendulum with the traces");
  run->add_option("--animate-speed", options->animation.speed, "simulated seconds per second of video (default 1)")
      ->check(PositiveAtMost(1000.0, "1000"));
  run->add_option("--animate-fps", options->animation.fps, "frames per second of video (default 25)")
      ->check(PositiveAtMost(120.0, "120"));
}

// --firmware and the comparisons against a baseline.
void AddCompareOptions(CLI::App* run, RunOptions& o) {
  RunOptions* options = &o;
  run->add_option("--firmware", options->firmware, "run this ELF or HEX instead of the scenario's firmware")
      ->check(Utf8Path());
  auto* baseline = run->add_option("--baseline", options->baseline_dir,
                                   "compare the run against a stored run's output directory (cosim compare; exit 1 "
                                   "beyond a `compare:` tolerance)")
                       ->check(Utf8Path());
  run->add_option("--baseline-firmware", options->baseline_firmware,
                  "first run this build (same scenario and seed) into <out>/baseline, then compare against it")
      ->check(Utf8Path())
      ->excludes(baseline);
}

// --live and its replay; returns --live (whether it was given is known only after parsing).
CLI::Option* AddLiveOptions(CLI::App* run, RunOptions& o) {
  RunOptions* options = &o;
  CLI::Option* live =
      run->add_option("--live", options->live_endpoint,
                      std::string("draw the run in a browser at http://[HOST:]PORT/ (default 127.0.0.1:") +
                          kDefaultLivePort +
                          "): rig, charts, the UART console, push buttons, "
                          "pause and speed (--realtime starts it at 1x)")
          ->expected(0, 1);
  run->add_flag("--live-paused", options->live_paused, "with --live: start paused, until the page's resume");
  run->add_option("--push-replay", options->push_replay,
                  "give the run the pushes of an earlier --live run's <name>.pushes.log at their recorded cycles")
      ->check(CLI::ExistingFile);
  return live;
}

}  // namespace

void AddRunCommand(CLI::App& app, CommandResult& result) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand(
      "run", "run a scenario (firmware in simavr against the plant in lockstep, or the model controller) and check it");
  run->add_option("scenario", options->scenario, "scenario file (YAML)")
      ->required()
      ->check(CLI::ExistingFile)
      ->check(Utf8Path());
  run->add_option("--out", options->out_dir, "directory for the CSV, VCD and serial log (default cosim-out/<name>)")
      ->check(Utf8Path());
  run->add_option("--seed", options->seed, "random seed (overrides the scenario's)")->check(SeedValidator());
  run->add_option("--core", options->core,
                  "what executes the firmware: fast (the default) or reference (simavr's interpreter); the same "
                  "run either way (overrides the scenario's `core`)")
      ->check(CLI::IsMember({"fast", "reference"}));
  run->add_option("--duration", options->duration_s, "simulated seconds (overrides the scenario's)")
      ->check(DurationValidator());
  AddOutputOptions(run, *options);
  run->add_option("--jobs", options->jobs, "parallel runs of a sweep (default: one per core)");
  run->add_option("--mc-run", options->mc_run, "run only this Monte Carlo run (1-based), e.g. a worst run")
      ->check(CLI::Range(1u, 100000u));
  AddShardOption(run, options->shard);
  AddDebugOptions(run, options->debug);
  AddCompareOptions(run, *options);
  CLI::Option* live = AddLiveOptions(run, *options);
  run->callback([options, live, &result] {
    options->live = live->count() > 0;
    result.exit_code =
        options->baseline_firmware.empty() ? RunScenario(*options) : RunAgainstBaselineFirmware(*options);
  });
}

}  // namespace cosim::app
