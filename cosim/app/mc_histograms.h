#pragma once
// `--plot` for a Monte Carlo (`cosim run`, `cosim merge`): a histogram PNG per
// summary metric, <prefix>.hist-<metric>.png, drawn from the JSON summary by
// tools/plot/mc_histograms.py. Without python3-matplotlib nothing is drawn
// and the reason is printed; the run's verdict is the same either way.
#include <filesystem>

namespace cosim::app {

// Prints what it wrote, or why not (stderr).
void DrawMonteCarloHistograms(const std::filesystem::path& json, const std::filesystem::path& prefix);

}  // namespace cosim::app
