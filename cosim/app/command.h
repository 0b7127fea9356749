#pragma once
#include <CLI/CLI.hpp>

#include <exception>
#include <string>

namespace cosim::app {

// Exit codes of every subcommand (documented in the README).
enum ExitCode : int {
  kExitOk = 0,
  kExitExpectationFailed = 1,
  kExitInvalidInput = 2,
  kExitFirmwareFault = 3,
};

// The exit code for an exception that ended a command or a run:
// kExitInvalidInput for a problem with the input (InputError, which covers
// files, paths and failed writes; std::invalid_argument; a std::filesystem
// error on a path; running out of memory), kExitFirmwareFault for anything
// unforeseen (the run broke). What the firmware does is a run's outcome, not
// an exception.
int ExitCodeOf(const std::exception& e) noexcept;
// Its one-line message for stderr.
std::string MessageOf(const std::exception& e);

// A CLI11 check that a path is UTF-8: the reports (JSON, JUnit) name it.
CLI::Validator Utf8Path();

// What the subcommand that ran reports back to main().
struct CommandResult {
  int exit_code = kExitOk;
};

// `cosim exec FIRMWARE --seconds S`: runs a firmware image with nothing
// attached and prints what it sends on UART0.
void AddExecCommand(CLI::App& app, CommandResult& result);

// `cosim run SCENARIO [--out DIR] [--seed N] [--duration S] [--vcd] [--realtime]`:
// runs a scenario in the lockstep engine, records it and prints a summary.
void AddRunCommand(CLI::App& app, CommandResult& result);

// `cosim describe RIG|SCENARIO [--json] [--as-rig-file NAME]`: a rig's
// parameters, their sources, derived figures and linear model at upright.
void AddDescribeCommand(CLI::App& app, CommandResult& result);

// `cosim view OUTDIR [--port [HOST:]PORT]`: the live view's page over a finished run.
void AddViewCommand(CLI::App& app, CommandResult& result);

// `cosim check FILE...`: validates scenarios without running them.
void AddCheckCommand(CLI::App& app, CommandResult& result);

// `cosim merge DIR... --out OUT`: the shards of `cosim run --shard K/N` joined
// into the unsharded run's reports (merge_command.cpp).
void AddMergeCommand(CLI::App& app, CommandResult& result);

// `cosim init DIR`: writes starter files (starter_files.h) into a firmware repository.
void AddInitCommand(CLI::App& app, CommandResult& result);

// `cosim compare RUN_A RUN_B [--scenario S.yaml]`: one run's outputs against a baseline's.
void AddCompareCommand(CLI::App& app, CommandResult& result);

}  // namespace cosim::app
