#pragma once
// The Python scripts cosim runs as child processes (tools/plot/: the --plot
// figure, the --animate movie): where a script is, which interpreter has
// matplotlib, and starting one. Their failure never fails a run.
#include <filesystem>
#include <string>
#include <vector>

namespace cosim::app {

// A script of tools/plot/: $<env_var> if set, else next to an installed cosim
// (<prefix>/share/pendulum-cosim/<name>), else the source tree's; empty if
// none exists.
std::filesystem::path FindToolScript(const char* env_var, const std::string& name);

// The first interpreter that imports matplotlib: $COSIM_PYTHON alone if set,
// else python3 from PATH and, when that one has none (a pyenv or venv
// interpreter), /usr/bin/python3, where Debian's python3-matplotlib is. Empty
// if none does.
std::string FindMatplotlibPython();

// Runs argv (argv[0] looked up in PATH), its stdout and stderr to /dev/null if `quiet`,
// and waits: its exit code, or -1 if it could not be started or did not exit
// normally.
int RunChild(std::vector<std::string> args, bool quiet);

}  // namespace cosim::app
