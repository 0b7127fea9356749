#include "cosim/end_stop_hit.h"

#include <algorithm>
#include <cstdio>

namespace cosim {

std::string DescribeEndStopHit(const EndStopHit& hit) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "%.4f s (%s stop, %.3g m/s)", hit.t_s, hit.far_stop ? "far" : "near",
                hit.impact_speed_m_per_s);
  return buffer;
}

std::string ListEndStopHits(std::uint64_t count, const std::vector<EndStopHit>& first, std::size_t listed) {
  const std::size_t shown = std::size_t(std::min<std::uint64_t>(count, std::min(listed, first.size())));
  std::string text;
  for (std::size_t i = 0; i < shown; ++i) {
    text += (i == 0 ? "first at " : (i == 1 ? ", then " : ", ")) + DescribeEndStopHit(first[i]);
  }
  if (count > shown && shown > 0) text += " and " + std::to_string(count - shown) + " more";
  return text;
}

std::string DescribeEndStopHits(std::uint64_t count, const std::vector<EndStopHit>& first, std::size_t listed) {
  if (count == 0) return "no end-stop hits";
  const std::string list = ListEndStopHits(count, first, listed);
  return std::to_string(count) + (count == 1 ? " end-stop hit" : " end-stop hits") + (list.empty() ? "" : ", " + list);
}

}  // namespace cosim
