#include "cosim/cycle_histogram.h"

#include <algorithm>
#include <cmath>

namespace cosim {

void CycleHistogram::Add(std::uint64_t cycles) noexcept {
  try {
    if (cycles < dense_limit_) {
      if (cycles >= dense_.size()) dense_.resize(std::max<std::size_t>(cycles + 1, dense_.size() * 2), 0);
      ++dense_[cycles];
    } else {
      ++sparse_[cycles];
    }
  } catch (...) {
    ++dropped_;
    return;
  }
  if (count_ == 0 || cycles < min_) min_ = cycles;
  if (count_ == 0 || cycles > max_) max_ = cycles;
  ++count_;
  sum_ += cycles;
  sum_squares_ += static_cast<Uint128>(cycles) * cycles;
}

std::uint64_t CycleHistogram::Quantile(double fraction) const {
  if (count_ == 0) return 0;
  // Rank of the wanted sample, 1-based: ceil(fraction * count), at least 1.
  auto rank = static_cast<std::uint64_t>(std::ceil(fraction * static_cast<double>(count_)));
  if (rank < 1) rank = 1;
  std::uint64_t seen = 0;
  for (std::size_t v = 0; v < dense_.size(); ++v) {
    seen += dense_[v];
    if (seen >= rank) return v;
  }
  for (const auto& [v, n] : sparse_) {
    seen += n;
    if (seen >= rank) return v;
  }
  return max_;
}

std::uint64_t CycleHistogram::CountBetween(std::uint64_t lo, std::uint64_t hi) const {
  std::uint64_t n = 0;
  for (std::uint64_t v = lo; v <= hi && v < dense_.size(); ++v) n += dense_[v];
  for (auto it = sparse_.lower_bound(lo); it != sparse_.end() && it->first <= hi; ++it) n += it->second;
  return n;
}

CycleStats CycleHistogram::Summary() const {
  CycleStats s;
  s.count = count_;
  if (count_ == 0) return s;
  s.min_cycles = min_;
  s.max_cycles = max_;
  const double n = static_cast<double>(count_);
  s.mean_cycles = static_cast<double>(sum_) / n;
  // n^2 * variance = n * sum(x^2) - sum(x)^2, exact in integers (a
  // floating-point E[x^2] - E[x]^2 cancels away the jitter of a long period).
  const Uint128 n2_variance = static_cast<Uint128>(count_) * sum_squares_ - sum_ * sum_;
  s.stddev_cycles = std::sqrt(static_cast<double>(n2_variance)) / n;
  s.p99_cycles = Quantile(0.99);
  return s;
}

}  // namespace cosim
