#pragma once
// What `cosim run` and `cosim merge` write and print after the runs, the same
// way for both (a merge must give the unsharded run's files): the JUnit and
// JSON reports, the figure of the runs overlaid, the closing verdict line.
#include <filesystem>
#include <string>
#include <vector>

#include "cosim/run_report.h"

namespace cosim::app {

struct ReportPaths {
  std::filesystem::path junit;
  std::filesystem::path json;
};

// <out>/<stem>.junit.xml and <out>/<stem>.json unless given (--junit, --json).
ReportPaths ReportPathsFor(const std::filesystem::path& out_dir, const std::string& stem, const std::string& junit,
                           const std::string& json);

// Writes both reports; false after the one-line error on stderr.
bool WriteReports(const ReportPaths& paths, const RunSet& set);

// --plot: a Monte Carlo's histogram per metric (drawn from its JSON report),
// any other set's runs that recorded a CSV overlaid in <out>/<stem>.png; a
// one-line message on stderr when there is nothing to draw or drawing failed.
void DrawSetFigure(const RunSet& set, bool histograms, const ReportPaths& reports, const std::filesystem::path& out_dir,
                   const std::string& stem);

// Prints the `verdict` line of the set and returns its exit code.
int PrintVerdict(const RunSet& set);

}  // namespace cosim::app
