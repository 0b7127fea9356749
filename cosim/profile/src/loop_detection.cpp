#include "cosim/loop_detection.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cosim {
namespace {

// A burst of calls (a print loop) has most periods alike and short, and
// long gaps between bursts: its mean lies far above its median.
bool Steady(const LoopCandidate& c) {
  const double median = double(c.median_period_cycles);
  return c.period.count >= kMinPeriods && c.steady_share >= kSteadyShare &&
         std::abs(c.period.mean_cycles - median) <= kMeanOffMedian * median;
}

bool SamePeriod(const LoopCandidate& a, const LoopCandidate& b) {
  const double pa = double(a.median_period_cycles), pb = double(b.median_period_cycles);
  return std::abs(pa - pb) <= kSamePeriod * std::max(pa, pb);
}

std::string Describe(const LoopCandidate& c, std::uint32_t f_cpu_hz) {
  const double period_ms = double(c.median_period_cycles) * 1e3 / double(f_cpu_hz);
  char text[320];
  std::snprintf(text, sizeof text, "%s%s%s: %llu entries, median period %.3f ms (%.2f Hz), %.0f %% of periods steady",
                c.name.c_str(), c.detail.empty() ? "" : ", ", c.detail.c_str(),
                static_cast<unsigned long long>(c.entries), period_ms, period_ms > 0 ? 1e3 / period_ms : 0.0,
                100.0 * c.steady_share);
  std::string out = text;
  if (c.work_cycles > 0) {
    std::snprintf(text, sizeof text, ", %.0f cycles (%.1f us) per call", c.work_cycles,
                  c.work_cycles * 1e6 / double(f_cpu_hz));
    out += text;
  }
  if (!c.excluded.empty()) out += " (not the loop: " + c.excluded + ")";
  return out;
}

// Most work per call first; ties by name so that the choice is deterministic.
bool MoreWork(const LoopCandidate* a, const LoopCandidate* b) {
  if (a->work_cycles != b->work_cycles) return a->work_cycles > b->work_cycles;
  return a->name < b->name;
}

}  // namespace

void Shape(const CycleHistogram& periods, double relative, std::uint64_t absolute_cycles, LoopCandidate& out) {
  out.period = periods.Summary();
  out.median_period_cycles = periods.Quantile(0.5);
  if (out.period.count == 0) {
    out.steady_share = 0.0;
    return;
  }
  // The absolute slack (a millis() tick) never more than half the period.
  const auto slack = static_cast<std::uint64_t>(relative * double(out.median_period_cycles)) +
                     std::min(absolute_cycles, out.median_period_cycles / 2);
  const std::uint64_t lo = out.median_period_cycles > slack ? out.median_period_cycles - slack : 0;
  out.steady_share = double(periods.CountBetween(lo, out.median_period_cycles + slack)) / double(out.period.count);
}

namespace {

// The steady timer ISRs not excluded, the most work first (the excluded are
// noted in d.considered).
std::vector<const LoopCandidate*> SteadyIsrs(const std::vector<LoopCandidate>& timer_isrs, std::uint32_t f_cpu_hz,
                                             LoopDetection& d) {
  std::vector<const LoopCandidate*> isrs;
  for (const LoopCandidate& c : timer_isrs) {
    if (!Steady(c)) continue;
    if (c.excluded.empty())
      isrs.push_back(&c);
    else
      d.considered.push_back(Describe(c, f_cpu_hz));
  }
  std::sort(isrs.begin(), isrs.end(), MoreWork);
  return isrs;
}

// The steady functions run outside ISRs, the most frequent first; at one
// period (within 2 %), the most work per call.
std::vector<const LoopCandidate*> SteadyFunctions(const std::vector<LoopCandidate>& functions,
                                                  std::uint64_t min_function_period) {
  std::vector<const LoopCandidate*> steady;
  for (const LoopCandidate& c : functions) {
    if (Steady(c) && c.median_period_cycles >= min_function_period && c.excluded.empty()) steady.push_back(&c);
  }
  std::sort(steady.begin(), steady.end(), [](const LoopCandidate* a, const LoopCandidate* b) {
    if (!SamePeriod(*a, *b)) return a->median_period_cycles < b->median_period_cycles;
    return MoreWork(a, b);
  });
  return steady;
}

// A timer ISR ran steadily: it, or the function it paces, is the loop.
LoopDetection ChooseFromIsrs(const std::vector<const LoopCandidate*>& isrs,
                             const std::vector<const LoopCandidate*>& steady_functions, std::uint32_t f_cpu_hz,
                             LoopDetection d) {
  const LoopCandidate& isr = *isrs.front();
  const LoopCandidate* paced = nullptr;
  for (const LoopCandidate* f : steady_functions) {
    if (SamePeriod(*f, isr) && f->work_cycles > isr.work_cycles && (!paced || MoreWork(f, paced))) paced = f;
  }
  if (paced) {
    d.chosen = *paced;
    d.reason = "a function run outside ISRs at the period of the timer ISR " + isr.name +
               ", with more work per call: the ISR paces it, the function is the loop";
  } else {
    d.chosen = isr;
    d.reason = isrs.size() == 1 ? "the only timer ISR entered at a steady period"
                                : "of the timer ISRs entered at a steady period, the one with the most work per call";
    if (!steady_functions.empty()) d.reason += " (a timer ISR comes before functions run outside ISRs)";
  }
  for (std::size_t i = 1; i < isrs.size(); ++i) d.considered.push_back(Describe(*isrs[i], f_cpu_hz));
  for (std::size_t i = 0; i < steady_functions.size() && i < 4; ++i) {
    if (steady_functions[i] != paced) d.considered.push_back(Describe(*steady_functions[i], f_cpu_hz));
  }
  return d;
}

// Nothing steady: the TRIG pin as a fallback, else none, with the closest
// misses for the reader to judge.
LoopDetection NothingSteady(const std::vector<LoopCandidate>& functions, const std::optional<LoopCandidate>& trig_pin,
                            std::uint64_t min_function_period, const std::string& no_isr, std::uint32_t f_cpu_hz,
                            LoopDetection d) {
  std::vector<const LoopCandidate*> misses;
  for (const LoopCandidate& c : functions) {
    if (c.period.count >= kMinPeriods && c.median_period_cycles >= min_function_period) misses.push_back(&c);
  }
  std::sort(misses.begin(), misses.end(), [](const LoopCandidate* a, const LoopCandidate* b) {
    if (a->steady_share != b->steady_share) return a->steady_share > b->steady_share;
    return a->name < b->name;
  });
  if (trig_pin && Steady(*trig_pin) && trig_pin->excluded.empty()) {
    d.chosen = *trig_pin;
    d.reason = "FALLBACK: " + no_isr + " and no function ran outside ISRs at a steady period; the sonar TRIG pin " +
               trig_pin->name + " rises at a steady period, which times the pings, not necessarily the control loop";
  } else {
    d.reason = "none found: " + no_isr + ", no function ran outside ISRs at a steady period of 100 us or more" +
               (trig_pin && trig_pin->period.count > 0 ? ", and the sonar TRIG pin's edges are not steady either"
                                                       : ", and the sonar TRIG pin never rose twice") +
               "; name the loop with --profile-loop FUNCTION";
    if (trig_pin && trig_pin->period.count > 0) d.considered.push_back(Describe(*trig_pin, f_cpu_hz));
  }
  for (std::size_t i = 0; i < misses.size() && i < 4; ++i) d.considered.push_back(Describe(*misses[i], f_cpu_hz));
  return d;
}

}  // namespace

LoopDetection DetectControlLoop(const std::vector<LoopCandidate>& timer_isrs,
                                const std::vector<LoopCandidate>& functions,
                                const std::optional<LoopCandidate>& trig_pin, std::uint32_t f_cpu_hz) {
  LoopDetection d;
  const auto min_function_period = static_cast<std::uint64_t>(kMinFunctionPeriod_s * f_cpu_hz);
  const std::vector<const LoopCandidate*> isrs = SteadyIsrs(timer_isrs, f_cpu_hz, d);
  const std::vector<const LoopCandidate*> steady_functions = SteadyFunctions(functions, min_function_period);
  if (!isrs.empty()) return ChooseFromIsrs(isrs, steady_functions, f_cpu_hz, std::move(d));

  std::string no_isr = "no timer ISR ran at a steady period";
  for (const LoopCandidate& c : timer_isrs) {
    if (Steady(c) && !c.excluded.empty()) no_isr += " but " + c.name + " (" + c.excluded + ")";
  }
  if (steady_functions.empty()) {
    return NothingSteady(functions, trig_pin, min_function_period, no_isr, f_cpu_hz, std::move(d));
  }
  d.chosen = *steady_functions.front();
  d.reason = no_isr + "; of the functions run outside ISRs at a steady period of 100 us or more, the most frequent" +
             (steady_functions.size() > 1 && SamePeriod(*steady_functions[0], *steady_functions[1])
                  ? ", and of those at that period the one with the most work per call"
                  : "");
  for (std::size_t i = 1; i < steady_functions.size() && i < 5; ++i) {
    d.considered.push_back(Describe(*steady_functions[i], f_cpu_hz));
  }
  return d;
}

}  // namespace cosim
