#pragma once
// `cosim run --shard K/N`: this process runs only shard K of N of a sweep's
// or Monte Carlo's runs (shard_file.h: every N-th run from run K) and writes
// their reports to <out>/<stem>.shard-K-of-N.json for `cosim merge`.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cosim/run_report.h"
#include "sweep_runner.h"

namespace cosim::app {

struct ShardSpec {
  std::uint32_t index = 1;  // K, 1-based
  std::uint32_t count = 1;  // N
  bool sharded() const { return count > 1 || given; }
  bool given = false;
};

void AddShardOption(CLI::App* run, ShardSpec& shard);

// Keeps the plans of the shard, returns their indices in the full plan list.
// Throws std::invalid_argument for a scenario with one run (nothing to split).
std::vector<std::size_t> TakeShard(const ShardSpec& shard, std::vector<PlannedRun>& plans);

// Writes the shard file; the exit code: 0 once written (the verdict is the
// merge's), 2 if it cannot be written, 128 + the signal if one stopped a run.
int WriteShard(const ShardSpec& shard, const std::string& scenario_arg, const std::optional<std::uint64_t>& seed,
               const std::optional<double>& duration_s, std::size_t total_runs, const std::vector<std::size_t>& indices,
               const std::filesystem::path& path, const RunSet& set);

}  // namespace cosim::app
