#pragma once
// The cart hitting an end stop of its rail, as a run reports it: for the
// verdict (`max_end_stop_hits`), the printed summary and the JSON report.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace cosim {

struct EndStopHit {
  double t_s = 0.0;                   // since the run's start
  bool far_stop = false;              // the stop at track_max (false: track_min, the sonar's end)
  double impact_speed_m_per_s = 0.0;  // >= 0
};

// The count of a run's hits and the first few of them: enough for a message
// ("first at 3.214 s"); memory does not grow with the run. A run that keeps
// its recording in memory (keep_samples) keeps every hit, so a verdict
// replayed from it counts as the live one did.
struct EndStopLog {
  static constexpr std::size_t kKept = 8;
  std::uint64_t count = 0;
  std::vector<EndStopHit> first;  // in time order: at most kKept, or all with keep_all

  void Add(const EndStopHit& hit, bool keep_all) {
    ++count;
    if (keep_all || first.size() < kKept) first.push_back(hit);
  }
};

// "3.2140 s (far stop, 0.41 m/s)"
std::string DescribeEndStopHit(const EndStopHit& hit);
// "first at 3.2140 s (far stop, 0.41 m/s), then 3.5120 s (...), 3.8000 s (...) and 119 more": the first
// `listed` of `first`, of `count` hits in all ("" for none).
std::string ListEndStopHits(std::uint64_t count, const std::vector<EndStopHit>& first, std::size_t listed = 3);
// "122 end-stop hits, first at ..." (ListEndStopHits); "no end-stop hits".
std::string DescribeEndStopHits(std::uint64_t count, const std::vector<EndStopHit>& first, std::size_t listed = 3);

}  // namespace cosim
