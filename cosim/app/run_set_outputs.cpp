#include "run_set_outputs.h"

#include <cstdio>
#include <exception>

#include "command.h"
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

void DrawRunsFigure(const std::filesystem::path& out_dir, const std::string& stem, const std::string& title,
                    const std::vector<std::filesystem::path>& csvs, const std::vector<std::string>& labels) {
  PlotRequest request;
  request.png = out_dir / (stem + ".png");
  request.title = title;
  for (std::size_t i = 0; i < csvs.size(); ++i) {
    if (csvs[i].empty()) continue;
    request.csvs.push_back(csvs[i]);
    request.labels.push_back(labels[i]);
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
