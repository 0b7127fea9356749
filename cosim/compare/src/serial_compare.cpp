// The serial logs line by line: the first line whose direction or text
// differs (a change in what the firmware said or was told), and apart from
// that the first line said at another cycle (the same words, other timing).
#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>

#include "cosim/comparison.h"
#include "text_format.h"

namespace cosim {
namespace {

std::string Describe(const std::vector<SerialLogLine>& log, std::size_t i) {
  if (i >= log.size()) return "(no line " + std::to_string(i + 1) + ")";
  char stamp[64];
  std::snprintf(stamp, sizeof stamp, "cycle %" PRIu64 " (%.6f s) ", log[i].cycle, log[i].time_s);
  std::string text = log[i].text.size() > 80 ? log[i].text.substr(0, 80) + "..." : log[i].text;
  return stamp + log[i].direction + " `" + text + "`";
}

}  // namespace

ComparedQuantity CompareSerialLogs(const std::vector<SerialLogLine>& a, const std::vector<SerialLogLine>& b,
                                   const CompareConfig& config) {
  ComparedQuantity q{"serial", "serial log"};
  q.checked = config.serial_checked.value_or(true);
  std::optional<std::size_t> first_text, first_timing;
  const std::size_t common = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < common && !first_text; ++i) {
    if (a[i].direction != b[i].direction || a[i].text != b[i].text) {
      first_text = i;
    } else if (!first_timing && a[i].cycle != b[i].cycle) {
      first_timing = i;
    }
  }
  if (!first_text && a.size() != b.size()) first_text = common;
  q.numbers = {{"lines_a", double(a.size())},
               {"lines_b", double(b.size())},
               {"first_differing_line", first_text ? std::optional(double(*first_text + 1)) : std::nullopt},
               {"first_retimed_line", first_timing ? std::optional(double(*first_timing + 1)) : std::nullopt}};
  q.differs = first_text || first_timing;
  if (first_text) {
    q.exceeded = q.checked;
    const std::size_t i = *first_text;
    // When the text parted: the earlier of the two lines' stamps (or the one there is).
    const double a_s = i < a.size() ? a[i].time_s : INFINITY, b_s = i < b.size() ? b[i].time_s : INFINITY;
    if (q.checked) q.parted_at_s = std::min(a_s, b_s);
    q.summary = "line " + std::to_string(i + 1) + " differs: A " + Describe(a, i) + ", B " + Describe(b, i) + " (" +
                std::to_string(a.size()) + " vs " + std::to_string(b.size()) + " lines)";
    if (!q.checked) q.summary += " (not checked: serial: ignore)";
  } else if (first_timing) {
    const std::size_t i = *first_timing;
    q.summary = "same " + std::to_string(a.size()) + " lines; line " + std::to_string(i + 1) + " at another cycle: A " +
                Describe(a, i) + ", B " + Describe(b, i);
  } else {
    q.summary = "identical (" + std::to_string(a.size()) + " lines)";
  }
  return q;
}

}  // namespace cosim
