#pragma once
// One shard of a sweep's or Monte Carlo's runs (`cosim run --shard K/N`)
// writes its runs' reports to <out>/<stem>.shard-K-of-N.json; `cosim merge`
// reads every shard back and writes the reports the unsharded run writes.
// Numbers are kept exactly (shortest round-trip text), so the merged JSON
// and JUnit are byte-identical to a single machine's.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cosim/run_report.h"

namespace cosim {

// Run i (0-based, in plan order) belongs to shard K of N when i mod N == K - 1:
// each shard gets every N-th run, so slow and fast values spread evenly.
bool InShard(std::size_t run_index, std::uint32_t shard, std::uint32_t shards);

struct ShardFile {
  std::filesystem::path scenario_file;  // as given to `cosim run`
  std::uint64_t scenario_hash = 0;      // FNV-1a of its bytes: merge refuses another version
  std::optional<std::uint64_t> seed;    // --seed / --duration given to the shard
  std::optional<double> duration_s;
  std::uint32_t shard = 1, shards = 1;
  std::size_t total_runs = 0;            // of the whole sweep or Monte Carlo
  std::vector<std::size_t> run_indices;  // which of them (0-based), as `runs`
  std::vector<RunReport> runs;
};

// FNV-1a 64 of a file's bytes.
std::uint64_t FileHash(const std::filesystem::path& file);

std::string ShardJson(const ShardFile& shard);
void WriteShardFile(const std::filesystem::path& path, const ShardFile& shard);
// Throws InputError naming the file for anything it cannot read.
ShardFile ReadShardFile(const std::filesystem::path& path);

// "<stem>.shard-3-of-4.json"
std::string ShardFileName(const std::string& stem, std::uint32_t shard, std::uint32_t shards);

}  // namespace cosim
