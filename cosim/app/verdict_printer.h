#pragma once
// The part of `cosim run`'s printed summary that comes from the verdict: the
// metrics of a run, one PASS/FAIL line per expectation, and the end-stop hits
// no expectation checked.
#include <vector>

#include "cosim/run_report.h"

namespace cosim::app {

void PrintMetrics(const std::vector<MetricValue>& metrics);
void PrintExpectations(const std::vector<ExpectationResult>& results);
// After the PASS/FAIL lines: a run whose cart hit an end stop that no
// `max_end_stop_hits` expectation checks says so (a `max_cart_travel` can
// pass while the cart bangs into a stop), with the first hits' times.
void PrintUncheckedEndStops(const RunReport& report);

}  // namespace cosim::app
