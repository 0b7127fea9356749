#include "verdict_printer.h"

#include <cmath>
#include <cstdio>

namespace cosim::app {

void PrintMetrics(const std::vector<MetricValue>& metrics) {
  for (const MetricValue& m : metrics) {
    if (std::isinf(m.value)) {
      std::printf("metric          %-22s never\n", m.name.c_str());
    } else {
      std::printf("metric          %-22s %.4g\n", m.name.c_str(), m.value);
    }
  }
}

void PrintExpectations(const std::vector<ExpectationResult>& results) {
  for (const ExpectationResult& r : results) {
    std::printf("%s            %s: %s\n", r.passed ? "PASS" : "FAIL", r.name.c_str(), r.message.c_str());
  }
}

void PrintUncheckedEndStops(const RunReport& report) {
  if (report.end_stops.count == 0 || report.end_stops_checked) return;
  std::printf("NOTE            %s; no expectation checks them (max_end_stop_hits)\n",
              DescribeEndStopHits(report.end_stops.count, report.end_stops.first).c_str());
}

}  // namespace cosim::app
