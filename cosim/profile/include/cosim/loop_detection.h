#pragma once
// Which of the firmware's periodic activities is its control loop, and why:
// the rule `cosim run --profile` applies when no --profile-loop is given.
//
// Steady: at least 10 periods, 90 % of them within the tolerance of the
// median, and the mean within 10 % of the median (not a burst).
// 1. A timer ISR entered at a steady period (tolerance 5 % of the median),
//    the Arduino core's millis() tick
//    (TIMER0_OVF in an ELF with timer0_millis) excepted: the one with the
//    most work per call. If a main-line function runs at that same period
//    (within 2 %) with more work per call, the ISR only paces it (sets a
//    flag) and the function is the loop.
// 2. Else a function entered outside ISRs at a steady period of at least
//    100 us (tolerance 5 % of the median plus 1.1 ms, at most half the
//    median: a millis() deadline moves by one 1.024 ms tick): the most frequent; among
//    those at that period, the one with the most work per call (the step
//    itself rather than what it calls).
// 3. Else the sonar TRIG pin's rising edges, if steady as in 2, named as a
//    fallback.
// 4. Else nothing: said so, with the closest candidates.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cosim/cycle_histogram.h"

namespace cosim {

struct LoopCandidate {
  enum class Kind { kTimerIsr, kFunction, kPin };
  Kind kind = Kind::kFunction;
  std::string name;      // "TIMER3_COMPA (__vector_32)", "ControlStep", "PA2"
  std::string detail;    // "called from main+0x1a4"
  std::string excluded;  // why it cannot be the loop; empty: it can
  std::uint64_t entries = 0;
  CycleStats period;
  std::uint64_t median_period_cycles = 0;
  double steady_share = 0.0;  // periods within the tolerance of the median
  double work_cycles = 0.0;   // mean per call (ISR: duration; function: entry -> return); 0: unknown
  int depth = 0;              // functions: open calls below it at entry
};

// The median and the share of a histogram's samples within
// +-(relative * median + absolute_cycles) of it.
void Shape(const CycleHistogram& periods, double relative, std::uint64_t absolute_cycles, LoopCandidate& out);

struct LoopDetection {
  std::optional<LoopCandidate> chosen;
  std::string reason;                   // one line: why this one, or why none
  std::vector<std::string> considered;  // the others that were periodic, or the closest misses
};

LoopDetection DetectControlLoop(const std::vector<LoopCandidate>& timer_isrs,
                                const std::vector<LoopCandidate>& functions,
                                const std::optional<LoopCandidate>& trig_pin, std::uint32_t f_cpu_hz);

// Tolerances of the rule above, for building candidates with Shape().
inline constexpr double kIsrPeriodTolerance = 0.05;
inline constexpr double kFunctionPeriodTolerance = 0.05;
inline constexpr double kMillisTickSlack_s = 1.1e-3;
inline constexpr double kSteadyShare = 0.90;
inline constexpr std::uint64_t kMinPeriods = 10;
inline constexpr double kMinFunctionPeriod_s = 100e-6;
inline constexpr double kSamePeriod = 0.02;
inline constexpr double kMeanOffMedian = 0.10;

}  // namespace cosim
