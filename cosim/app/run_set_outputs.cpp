#include "run_set_outputs.h"

#include <cstdio>
#include <exception>

#include "command.h"
#include "mc_histograms.h"
#include "plot_invoker.h"

namespace cosim::app {

ReportPaths ReportPathsFor(const std::filesystem::path& out_dir, const std::string& stem, const std::string& junit,
                           const std::string& json) {
  return {junit.empty() ? out_dir / (stem + ".junit.xml") : std::filesystem::path(junit),
          json.empty() ? out_dir / (stem + ".json") : std::filesystem::path(json)};
}

bool WriteReports(const ReportPaths& paths, const RunSet& set) {
  try {
    WriteJUnit(paths.junit, set);
    WriteJsonSummary(paths.json, set);
    return true;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cosim: %s\n", MessageOf(e).c_str());
    return false;
  }
}

void DrawSetFigure(const RunSet& set, bool histograms, const ReportPaths& reports, const std::filesystem::path& out_dir,
                   const std::string& stem) {
  if (histograms) {
    DrawMonteCarloHistograms(reports.json, out_dir / stem);
    return;
  }
  PlotRequest request;
  request.png = out_dir / (stem + ".png");
  request.title = set.scenario_name;
  for (const RunReport& run : set.runs) {
    if (run.csv_path.empty()) continue;
    request.csvs.push_back(run.csv_path);
    request.labels.push_back(run.label);
  }
  const PlotResult plotted = request.csvs.empty()
                                 ? PlotResult{false, "no CSV recorded (recording.csv: false); no figure written"}
                                 : MakePlot(request);
  if (plotted.written) {
    std::printf("figure          %s\n", request.png.string().c_str());
  } else {
    std::fprintf(stderr, "cosim: --plot: %s\n", plotted.message.c_str());
  }
}

int PrintVerdict(const RunSet& set) {
  const int code = CombinedExitCode(set);
  std::printf("verdict         %s (exit %d)\n",
              code == kExitOk                  ? "all expectations hold"
              : code == kExitExpectationFailed ? "an expectation failed"
                                               : "the run broke",
              code);
  return code;
}

}  // namespace cosim::app
