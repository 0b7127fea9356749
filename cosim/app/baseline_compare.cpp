#include "baseline_compare.h"

#include <cstdio>
#include <exception>

#include "command.h"
#include "cosim/comparison_report.h"
#include "plot_invoker.h"

namespace cosim::app {

int CompareAndReport(const CompareRequest& request) {
  RunComparison comparison;
  try {
    comparison = CompareRuns(request.baseline_dir, request.run_dir, request.config);
    const std::filesystem::path base = request.run_dir / (comparison.b.stem + ".compare");
    const std::filesystem::path json =
        request.json.empty() ? std::filesystem::path(base.string() + ".json") : request.json;
    const std::filesystem::path junit =
        request.junit.empty() ? std::filesystem::path(base.string() + ".junit.xml") : request.junit;
    std::fputs(ComparisonText(comparison).c_str(), stdout);
    WriteComparisonReports(comparison, json, junit);
    std::printf("junit           %s\njson            %s\n", junit.string().c_str(), json.string().c_str());
    if (request.plot) {
      PlotRequest plot;
      plot.png = base.string() + ".png";
      plot.title = comparison.b.stem + " (B) against " + comparison.a.stem + " (A)";
      plot.csvs = {comparison.a.csv, comparison.b.csv};
      plot.labels = {"A " + comparison.a.dir.string(), "B " + comparison.b.dir.string()};
      // Where the physics parted, else whatever parted first (the serial log).
      const bool signals = comparison.signal_divergence_s.has_value();
      if (signals || comparison.divergence_s) {
        plot.mark_s = signals ? comparison.signal_divergence_s : comparison.divergence_s;
        char at[32];
        std::snprintf(at, sizeof at, "%.3f", *plot.mark_s);
        plot.mark_label = "parts at " + std::string(at) + " s (" +
                          (signals ? comparison.signal_divergence_in : comparison.divergence_in) + ")";
      }
      const PlotResult plotted = comparison.a.csv.empty() || comparison.b.csv.empty()
                                     ? PlotResult{false, "a run has no CSV recording; no figure written"}
                                     : MakePlot(plot);
      if (plotted.written) {
        std::printf("figure          %s\n", plot.png.string().c_str());
      } else {
        std::fprintf(stderr, "cosim: --plot: %s\n", plotted.message.c_str());
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cosim: %s\n", MessageOf(e).c_str());
    return ExitCodeOf(e);
  }
  const bool exceeded = comparison.exceeded();
  std::printf("comparison      %s (exit %d)\n", exceeded ? "beyond tolerance" : "within every tolerance",
              exceeded ? kExitExpectationFailed : kExitOk);
  return exceeded ? kExitExpectationFailed : kExitOk;
}

}  // namespace cosim::app
