#include "mc_histograms.h"

#include <cstdio>

#include "python_tool.h"

namespace cosim::app {

void DrawMonteCarloHistograms(const std::filesystem::path& json, const std::filesystem::path& prefix) {
  const auto script = FindToolScript("COSIM_HISTOGRAM_SCRIPT", "mc_histograms.py");
  const std::string python = script.empty() ? std::string() : FindMatplotlibPython();
  if (script.empty() || python.empty()) {
    std::fprintf(stderr, "cosim: --plot: %s; no histograms drawn\n",
                 script.empty() ? "no mc_histograms.py found (set COSIM_HISTOGRAM_SCRIPT)"
                                : "histograms need python3 with matplotlib (Debian: python3-matplotlib)");
    return;
  }
  std::fflush(stdout);  // the script's list of PNGs follows our lines
  const int code = RunChild({python, script.string(), "--json", json.string(), "--prefix", prefix.string()}, false);
  if (code != 0) std::fprintf(stderr, "cosim: --plot: %s failed (exit %d)\n", script.string().c_str(), code);
}

}  // namespace cosim::app
