#pragma once
// `cosim run --plot`: the figure is drawn by tools/plot/plot_run.py
// (python3-matplotlib), started as a child process. Without python3 or
// matplotlib the run still succeeds; the reason is reported, no PNG appears.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cosim::app {

struct PlotRequest {
  std::vector<std::filesystem::path> csvs;  // one per run, overlaid
  std::vector<std::string> labels;          // legend entries (may be empty strings)
  std::filesystem::path png;
  std::string title;
  std::optional<double> mark_s;  // a vertical line on every panel (cosim compare: the divergence)
  std::string mark_label;
};

struct PlotResult {
  bool written = false;
  std::string message;  // why not, one line
};

// Where the plot script is: $COSIM_PLOT_SCRIPT, else next to an installed
// cosim (<prefix>/share/pendulum-cosim/plot_run.py), else the source tree's.
std::filesystem::path FindPlotScript();

PlotResult MakePlot(const PlotRequest& request);

}  // namespace cosim::app
