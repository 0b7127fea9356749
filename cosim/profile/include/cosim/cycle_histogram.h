#pragma once
// An exact distribution of cycle counts (latencies, durations, periods):
// percentiles to the cycle, without keeping every sample. Values below
// kDenseLimit (16 ms at 16 MHz) are counted in a flat array grown on demand;
// rarer, longer values go to an ordered map.
#include <cstdint>
#include <map>
#include <vector>

namespace cosim {

struct CycleStats {
  std::uint64_t count = 0;
  std::uint64_t min_cycles = 0;
  std::uint64_t max_cycles = 0;
  double mean_cycles = 0.0;
  std::uint64_t p99_cycles = 0;  // smallest value with >= 99% of samples at or below it
  double stddev_cycles = 0.0;
};

class CycleHistogram {
 public:
  static constexpr std::uint64_t kDenseLimit = 1u << 18;

  // `dense_limit`: values below it are counted in the flat array (up to 4
  // bytes each), the rest in the map; a smaller limit suits the many small
  // histograms of a call tracker.
  CycleHistogram() noexcept = default;
  explicit CycleHistogram(std::uint64_t dense_limit) noexcept : dense_limit_(dense_limit) {}

  // noexcept: called from simavr hooks; a sample that cannot be stored
  // (out of memory) is counted in dropped() instead.
  void Add(std::uint64_t cycles) noexcept;
  std::uint64_t dropped() const noexcept { return dropped_; }
  std::uint64_t count() const noexcept { return count_; }
  // The smallest value v with at least `fraction` of the samples <= v.
  std::uint64_t Quantile(double fraction) const;
  // How many samples lie in [lo, hi].
  std::uint64_t CountBetween(std::uint64_t lo, std::uint64_t hi) const;
  CycleStats Summary() const;

 private:
  std::uint64_t dense_limit_ = kDenseLimit;
  std::vector<std::uint32_t> dense_;
  std::map<std::uint64_t, std::uint64_t> sparse_;
  std::uint64_t count_ = 0;
  std::uint64_t dropped_ = 0;
  std::uint64_t min_ = 0;
  std::uint64_t max_ = 0;
  // Sums in integers: a double sum of 10^6 samples would lose the last cycle.
  // GCC's and clang's 128-bit integer (__extension__: no -Wpedantic warning).
  __extension__ typedef unsigned __int128 Uint128;
  Uint128 sum_ = 0;
  Uint128 sum_squares_ = 0;
};

}  // namespace cosim
