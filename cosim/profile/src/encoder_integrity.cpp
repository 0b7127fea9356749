#include "cosim/encoder_integrity.h"

namespace cosim {
namespace {

EncoderCounterConvention Exact(std::int64_t initial_expected_count) {
  EncoderCounterConvention c;
  c.scale = 4;
  c.sign = +1;
  c.offset = initial_expected_count;
  return c;
}

int WrapBits(const FirmwareVariable& counter) {
  const std::uint32_t bytes = FirmwareVariableBytes(counter);
  return bytes < 4 ? int(8 * bytes) : 0;
}

}  // namespace

EncoderIntegrity::EncoderIntegrity(const Avr& avr, FirmwareVariable counter, const IsrProfiler& profiler,
                                   std::vector<int> counting_vectors, std::int64_t initial_expected_count)
    : EncoderIntegrity(avr, counter, profiler, std::move(counting_vectors), Exact(initial_expected_count),
                       initial_expected_count, avr.ReadInteger(counter).value_or(0), WrapBits(counter)) {}

EncoderIntegrity::EncoderIntegrity(const Avr& avr, FirmwareVariable counter, const IsrProfiler& profiler,
                                   std::vector<int> counting_vectors, const EncoderCounterConvention& declared,
                                   std::int64_t power_on_count_x4, std::int64_t value_at_reset, int wrap_bits)
    : avr_(avr),
      counter_(std::move(counter)),
      profiler_(profiler),
      vectors_(std::move(counting_vectors)),
      check_(declared, power_on_count_x4, value_at_reset, wrap_bits, check_state_),
      count_(power_on_count_x4) {
  report_.expected_count = report_.expected_count_max = power_on_count_x4;
  report_.firmware_count = avr_.ReadInteger(counter_).value_or(0);
  report_.convention = DescribeConvention(check_state_);
}

bool EncoderIntegrity::Settled() const noexcept {
  for (int v : vectors_) {
    if (profiler_.busy(v)) return false;
  }
  return true;
}

void EncoderIntegrity::Check(Cycles now) noexcept {
  report_.firmware_count = avr_.ReadInteger(counter_).value_or(0);
  report_.last_check_settled = Settled();
  const CounterCheck::Reading reading = check_.Observe(now, report_.firmware_count, count_, report_.last_check_settled);
  report_.counter_written = check_state_.first_written.has_value();
  if (reading == CounterCheck::Reading::kNotChecked) return;
  ++report_.settled_checks;
  if (const auto expected = check_.Expected()) {
    report_.expected_count = expected->first;
    report_.expected_count_max = expected->second;
    const std::int64_t value = check_.last_value();
    report_.count_error = value < expected->first    ? value - expected->first
                          : value > expected->second ? value - expected->second
                                                     : 0;
  }
  if (reading == CounterCheck::Reading::kConventionMismatch) {
    if (!report_.convention_mismatch) {
      report_.convention_mismatch = true;
      report_.convention = "scale/sign mismatch: no x1/x2/x4, +/- convention fits the counter";
    }
    return;
  }
  report_.convention = DescribeConvention(check_state_);
  if (reading == CounterCheck::Reading::kConsistent) {
    unverified_ = false;
    return;
  }
  if (!report_.miscounted && unverified_) {
    report_.miscounted = true;
    report_.first_lost_edge = first_unverified_;
    report_.first_lost_edge_index = first_unverified_index_;
    report_.interval_at_loss_cycles = first_unverified_interval_;
    report_.edge_rate_at_loss_hz =
        first_unverified_interval_ ? double(avr_.raw()->frequency) / double(first_unverified_interval_) : 0.0;
    report_.detected_at = now;
  }
}

void EncoderIntegrity::BeforeEdge(Cycles now, std::int64_t count_after) noexcept {
  Check(now);
  if (!unverified_) {
    unverified_ = true;
    first_unverified_ = now;
    first_unverified_index_ = report_.edges_sent;
    first_unverified_interval_ = have_last_edge_ ? (now - last_edge_).count : 0;
  }
  last_edge_ = now;
  have_last_edge_ = true;
  ++report_.edges_sent;
  count_ = count_after;
}

}  // namespace cosim
