#include "plot_invoker.h"

#include <cstdio>

#include "python_tool.h"

namespace cosim::app {

std::filesystem::path FindPlotScript() { return FindToolScript("COSIM_PLOT_SCRIPT", "plot_run.py"); }

PlotResult MakePlot(const PlotRequest& request) {
  PlotResult result;
  const auto script = FindPlotScript();
  if (script.empty()) {
    result.message = "no plot script found (set COSIM_PLOT_SCRIPT to tools/plot/plot_run.py); no figure written";
    return result;
  }
  const std::string python = FindMatplotlibPython();
  if (python.empty()) {
    result.message = "plotting needs python3 with matplotlib (Debian: python3-matplotlib); no figure written";
    return result;
  }
  std::vector<std::string> args{python, script.string(), "--out", request.png.string(), "--title", request.title};
  for (std::size_t i = 0; i < request.csvs.size(); ++i) {
    args.push_back("--label");
    args.push_back(i < request.labels.size() ? request.labels[i] : std::string());
  }
  if (request.mark_s) {
    char mark[32];
    std::snprintf(mark, sizeof mark, "%.9g", *request.mark_s);
    args.insert(args.end(), {"--mark", mark, "--mark-label", request.mark_label});
  }
  for (const auto& csv : request.csvs) args.push_back(csv.string());
  const int code = RunChild(args, false);
  if (code == 0) {
    result.written = true;
  } else {
    result.message =
        "the plot script " + script.string() + " failed (exit " + std::to_string(code) + "); no figure written";
  }
  return result;
}

}  // namespace cosim::app
