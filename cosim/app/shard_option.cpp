#include "shard_option.h"

#include <charconv>
#include <cstdio>
#include <stdexcept>

#include "command.h"
#include "cosim/shard_file.h"
#include "stop_signals.h"

namespace cosim::app {
namespace {

std::optional<std::uint32_t> Whole(std::string_view s) {
  std::uint32_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || end != s.data() + s.size()) return std::nullopt;
  return v;
}

}  // namespace

void AddShardOption(CLI::App* run, ShardSpec& shard) {
  run->add_option_function<std::string>(
         "--shard",
         [&shard](const std::string& text) {
           const std::size_t slash = text.find('/');
           shard.index = *Whole(text.substr(0, slash));
           shard.count = *Whole(text.substr(slash + 1));
           shard.given = true;
         },
         "run only shard K of N of a sweep's or Monte Carlo's runs (every N-th run from run K); `cosim merge` "
         "joins the shards' <stem>.shard-K-of-N.json")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            const std::size_t slash = text.find('/');
            if (slash != std::string::npos) {
              const auto k = Whole(std::string_view(text).substr(0, slash));
              const auto n = Whole(std::string_view(text).substr(slash + 1));
              if (k && n && *n >= 1 && *k >= 1 && *k <= *n) return std::string();
            }
            return "expected K/N with 1 <= K <= N, got `" + text + "`";
          },
          "K/N"));
}

std::vector<std::size_t> TakeShard(const ShardSpec& shard, std::vector<PlannedRun>& plans) {
  std::vector<std::size_t> indices;
  if (!shard.sharded()) {
    for (std::size_t i = 0; i < plans.size(); ++i) indices.push_back(i);
    return indices;
  }
  if (plans.size() == 1 && plans.front().label.empty()) {
    throw std::invalid_argument("--shard splits a sweep's or a Monte Carlo's runs, got a scenario with one run");
  }
  std::vector<PlannedRun> kept;
  for (std::size_t i = 0; i < plans.size(); ++i) {
    if (!InShard(i, shard.index, shard.count)) continue;
    indices.push_back(i);
    kept.push_back(std::move(plans[i]));
  }
  plans = std::move(kept);
  return indices;
}

int WriteShard(const ShardSpec& shard, const std::string& scenario_arg, const std::optional<std::uint64_t>& seed,
               const std::optional<double>& duration_s, std::size_t total_runs, const std::vector<std::size_t>& indices,
               const std::filesystem::path& path, const RunSet& set) {
  ShardFile file;
  file.scenario_file = scenario_arg;
  file.seed = seed;
  file.duration_s = duration_s;
  file.shard = shard.index;
  file.shards = shard.count;
  file.total_runs = total_runs;
  file.run_indices = indices;
  file.runs = set.runs;
  try {
    file.scenario_hash = FileHash(scenario_arg);
    WriteShardFile(path, file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cosim: %s\n", MessageOf(e).c_str());
    return kExitInvalidInput;
  }
  std::printf("\nshard           %u of %u: %zu of %zu runs\nshard file      %s\n", shard.index, shard.count,
              indices.size(), total_runs, path.string().c_str());
  if (const int signal_number = StopSignal()) return 128 + signal_number;
  return kExitOk;
}

}  // namespace cosim::app
