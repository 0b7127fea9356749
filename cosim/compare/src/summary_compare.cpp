// Outcome, metrics, expectation verdicts and firmware size from the JSON summaries.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "cosim/compare_defaults.h"
#include "cosim/comparison.h"
#include "text_format.h"

namespace cosim {
namespace {

std::string Value(const std::optional<double>& v) { return v ? detail::WithUnit(*v, "") : std::string("never"); }

// The unit a metric's JSON name ends in ("peak_angle_deg" -> "deg").
std::string_view MetricUnit(std::string_view name) { return ColumnUnit(name); }

ComparedQuantity MetricChange(const std::string& name, std::optional<double> a, std::optional<double> b,
                              double relative) {
  ComparedQuantity q{"metric", name};
  q.numbers = {{"a", a}, {"b", b}, {"tolerance_relative", relative}};
  const std::string_view unit = MetricUnit(name);
  const auto text = [unit](const std::optional<double>& v) {
    return v ? detail::WithUnit(*v, unit) : std::string("never");
  };
  if (a.has_value() != b.has_value()) {
    q.differs = q.exceeded = true;
    q.summary = text(a) + " -> " + text(b);
    return q;
  }
  if (!a || *a == *b || (std::isnan(*a) && std::isnan(*b))) {
    q.summary = "identical (" + text(a) + ")";
    return q;
  }
  q.differs = true;
  const double scale = std::max(std::abs(*a), std::abs(*b));
  const double change = std::abs(*b - *a) / scale;
  q.exceeded = !(change <= relative);
  char percent[48];
  std::snprintf(percent, sizeof percent, "%+.3g %%", 100.0 * (*b - *a) / (*a != 0.0 ? std::abs(*a) : scale));
  q.summary = text(a) + " -> " + text(b) + " (" + percent + (q.exceeded ? ", beyond " : ", within ") +
              detail::WithUnit(100.0 * relative, "%") + ")";
  return q;
}

ComparedQuantity OutcomeChange(const RunSummary& a, const RunSummary& b) {
  ComparedQuantity q{"outcome", "outcome"};
  q.numbers = {{"exit_code_a", double(a.exit_code)}, {"exit_code_b", double(b.exit_code)}};
  q.differs = q.exceeded = a.outcome != b.outcome || a.exit_code != b.exit_code;
  q.summary = q.differs ? a.outcome + " (exit " + std::to_string(a.exit_code) + ") -> " + b.outcome + " (exit " +
                              std::to_string(b.exit_code) + "): " + b.outcome_detail
                        : "identical (" + a.outcome + ", exit " + std::to_string(a.exit_code) + ")";
  return q;
}

// Metrics by name, each within `relative` of A's value.
void AddMetricChanges(const RunSummary& a, const RunSummary& b, double relative, std::vector<ComparedQuantity>& out) {
  std::map<std::string, std::optional<double>> b_metrics(b.metrics.begin(), b.metrics.end());
  for (const auto& [name, value] : a.metrics) {
    const auto it = b_metrics.find(name);
    if (it == b_metrics.end()) {
      ComparedQuantity q{"metric", name};
      q.differs = q.exceeded = true;
      q.summary = "only in A (" + Value(value) + ")";
      out.push_back(std::move(q));
      continue;
    }
    out.push_back(MetricChange(name, value, it->second, relative));
    b_metrics.erase(it);
  }
  for (const auto& [name, value] : b.metrics) {
    if (b_metrics.count(name) == 0) continue;
    ComparedQuantity q{"metric", name};
    q.differs = q.exceeded = true;
    q.summary = "only in B (" + Value(value) + ")";
    out.push_back(std::move(q));
  }
}

void AddExpectationChanges(const RunSummary& a, const RunSummary& b, std::vector<ComparedQuantity>& out) {
  // Expectations by name: a verdict that turns is a change the baseline did not have.
  std::map<std::string, const SummaryExpectation*> b_expectations;
  for (const auto& e : b.expectations) b_expectations.emplace(e.name, &e);
  for (const auto& e : a.expectations) {
    const auto it = b_expectations.find(e.name);
    ComparedQuantity q{"expectation", e.name};
    if (it == b_expectations.end()) {
      q.summary = std::string("only in A (") + (e.passed ? "passed" : "failed") + ")";
      q.checked = false;  // the scenarios differ; the outcome and metrics say what the runs did
      q.differs = true;
    } else {
      const SummaryExpectation& other = *it->second;
      q.numbers = {{"measured_a", e.measured}, {"measured_b", other.measured}};
      q.differs = e.passed != other.passed || e.measured != other.measured;
      q.exceeded = e.passed != other.passed;
      const std::string verdict = e.passed ? "passed" : "failed";
      q.summary = !q.differs ? "identical (" + verdict + ", measured " + Value(e.measured) + ")"
                             : verdict + " -> " + (other.passed ? "passed" : "failed") + " (measured " +
                                   Value(e.measured) + " -> " + Value(other.measured) + ")";
      b_expectations.erase(it);
    }
    out.push_back(std::move(q));
  }
  for (const auto& [name, e] : b_expectations) {
    ComparedQuantity q{"expectation", name};
    q.checked = false;
    q.differs = true;
    q.summary = std::string("only in B (") + (e->passed ? "passed" : "failed") + ")";
    out.push_back(std::move(q));
  }
}

void AddSizeChanges(const RunSummary& a, const RunSummary& b, std::vector<ComparedQuantity>& out) {
  // Flash and RAM of the two builds: reported, never a failure (a size is no behaviour).
  if (a.firmware_size && b.firmware_size) {
    const auto bytes = [](const std::optional<std::uint64_t>& v) {
      return v ? std::to_string(*v) + " bytes" : std::string("unknown (HEX)");
    };
    for (const auto& [name, av, bv] :
         {std::tuple{"flash", std::optional(a.firmware_size->flash_bytes), std::optional(b.firmware_size->flash_bytes)},
          std::tuple{"ram", a.firmware_size->ram_bytes, b.firmware_size->ram_bytes}}) {
      ComparedQuantity q{"size", name};
      q.checked = false;
      q.numbers = {{"a", av ? std::optional(double(*av)) : std::nullopt},
                   {"b", bv ? std::optional(double(*bv)) : std::nullopt}};
      q.differs = av != bv;
      q.summary = q.differs ? bytes(av) + " -> " + bytes(bv) +
                                  (av && bv ? " (" + std::string(*bv >= *av ? "+" : "-") +
                                                  std::to_string(*bv >= *av ? *bv - *av : *av - *bv) + ")"
                                            : std::string())
                            : "identical (" + bytes(av) + ")";
      out.push_back(std::move(q));
    }
  }
}

}  // namespace

std::vector<ComparedQuantity> CompareSummaries(const RunSummary& a, const RunSummary& b, const CompareConfig& config) {
  std::vector<ComparedQuantity> out;
  out.push_back(OutcomeChange(a, b));
  AddMetricChanges(a, b, config.metric_relative.value_or(kDefaultMetricRelative), out);
  AddExpectationChanges(a, b, out);
  AddSizeChanges(a, b, out);
  return out;
}

}  // namespace cosim
