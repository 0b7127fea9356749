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

// --plot: <out>/<stem>.png of every run that recorded a CSV, labelled; a
// one-line message on stderr when there is nothing to draw or drawing failed.
void DrawRunsFigure(const std::filesystem::path& out_dir, const std::string& stem, const std::string& title,
                    const std::vector<std::filesystem::path>& csvs, const std::vector<std::string>& labels);

// Prints the `verdict` line of the set and returns its exit code.
int PrintVerdict(const RunSet& set);

}  // namespace cosim::app
