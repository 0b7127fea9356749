// The ISR profiles (`--profile`): per vector the latency and duration max and
// p99, the control loop's period and jitter. Cycle counts are whole numbers,
// so a figure is exceeded only when it moves by both the relative and the
// absolute tolerance (a 1-cycle change of a 20-cycle ISR is 5 %).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "cosim/compare_defaults.h"
#include "cosim/comparison.h"
#include "text_format.h"

namespace cosim {
namespace {

struct Tolerance {
  double relative;
  double absolute_us;
};

// Six digits: a loop period of 5022.4 us against 5021.9 us must not read as the same number.
std::string Us(double v) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.6g us", v);
  return buffer;
}

ComparedQuantity Figure(const std::string& name, double a_us, double b_us, const Tolerance& t) {
  ComparedQuantity q{"profile", name};
  q.numbers = {{"a_us", a_us}, {"b_us", b_us}};
  q.differs = a_us != b_us;
  const double delta = std::abs(b_us - a_us);
  q.exceeded = delta > t.absolute_us && delta > t.relative * std::max(std::abs(a_us), std::abs(b_us));
  q.summary = q.differs ? Us(a_us) + " -> " + Us(b_us) + (q.exceeded ? " (beyond " : " (within ") +
                              detail::WithUnit(100.0 * t.relative, "%") + " and " +
                              detail::WithUnit(t.absolute_us, "us") + ")"
                        : "identical (" + Us(a_us) + ")";
  return q;
}

void Timings(const std::string& prefix, const ProfileTiming& a, const ProfileTiming& b, const Tolerance& t,
             std::vector<ComparedQuantity>& out) {
  out.push_back(Figure(prefix + " max", a.max_us, b.max_us, t));
  out.push_back(Figure(prefix + " p99", a.p99_us, b.p99_us, t));
}

}  // namespace

std::vector<ComparedQuantity> CompareProfiles(const RunProfile& a, const RunProfile& b, const CompareConfig& config) {
  const Tolerance t{config.profile_relative.value_or(kDefaultProfileRelative),
                    1e6 * config.profile_absolute_s.value_or(kDefaultProfileAbsolute_s)};
  std::vector<ComparedQuantity> out;
  std::map<std::string, const ProfileVector*> b_vectors;
  for (const ProfileVector& v : b.vectors) b_vectors.emplace(v.name, &v);
  for (const ProfileVector& v : a.vectors) {
    const auto it = b_vectors.find(v.name);
    if (it == b_vectors.end()) {
      ComparedQuantity q{"profile", v.name};
      q.differs = q.exceeded = true;
      q.summary = "only in A (" + std::to_string(v.count) + " calls)";
      out.push_back(std::move(q));
      continue;
    }
    Timings(v.name + " latency", v.latency, it->second->latency, t, out);
    Timings(v.name + " duration", v.duration, it->second->duration, t, out);
    b_vectors.erase(it);
  }
  for (const auto& [name, v] : b_vectors) {
    ComparedQuantity q{"profile", name};
    q.differs = q.exceeded = true;
    q.summary = "only in B (" + std::to_string(v->count) + " calls)";
    out.push_back(std::move(q));
  }
  if (a.loop && b.loop) {
    out.push_back(Figure("loop period mean", a.loop->period.mean_us, b.loop->period.mean_us, t));
    out.push_back(Figure("loop jitter", a.loop->jitter_us, b.loop->jitter_us, t));
  } else if (a.loop.has_value() != b.loop.has_value()) {
    ComparedQuantity q{"profile", "loop"};
    q.differs = q.exceeded = true;
    q.summary =
        a.loop ? "found in A (" + a.loop->source + "), not in B" : "found in B (" + b.loop->source + "), not in A";
    out.push_back(std::move(q));
  }
  return out;
}

}  // namespace cosim
