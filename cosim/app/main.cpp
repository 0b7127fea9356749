// The `cosim` command line.
#include <CLI/CLI.hpp>

#include <cstdio>

#include "command.h"
#include "cosim/build_version.h"

int main(int argc, char** argv) {
  CLI::App app{"pendulum-cosim: run unmodified ATmega2560 firmware against a simulated inverted pendulum"};
  app.set_version_flag("--version", cosim::VersionLine(), "print the cosim, git and simavr versions and exit");
  app.require_subcommand(1);
  cosim::app::CommandResult result;
  cosim::app::AddExecCommand(app, result);
  cosim::app::AddRunCommand(app, result);
  cosim::app::AddViewCommand(app, result);
  cosim::app::AddDescribeCommand(app, result);
  cosim::app::AddCheckCommand(app, result);
  cosim::app::AddInitCommand(app, result);
  cosim::app::AddCompareCommand(app, result);
  cosim::app::AddMergeCommand(app, result);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : cosim::app::kExitInvalidInput;
  } catch (const std::exception& e) {
    // What a subcommand did not catch itself; still one line and the taxonomy's code.
    std::fprintf(stderr, "cosim: %s\n", cosim::app::MessageOf(e).c_str());
    return cosim::app::ExitCodeOf(e);
  }
  return result.exit_code;
}
