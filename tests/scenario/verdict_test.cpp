// The summary metrics' actuator limit: the model controller's force limit,
// or for the firmware its motor driven flat out (effective duty 1 over a
// sample period), whatever force that gives at the cart's speed.
#include "cosim/verdict.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

namespace cosim {
namespace {

// 1 ms samples; the period means of duty and force per sample (each over the
// millisecond before it).
RunResult Recording(const std::vector<double>& duty, const std::vector<double>& force_n) {
  RunResult r;
  for (std::size_t i = 0; i < duty.size(); ++i) {
    Sample s;
    s.cycle = Cycles{16'000 * i};
    s[kColTime_s] = 1e-3 * double(i);
    s[kColDuty] = duty[i];
    s[kColForce_n] = s[kColForceMean_n] = s[kColForceMin_n] = s[kColForceMax_n] = force_n[i];
    s[kColForceAbsMean_n] = std::abs(force_n[i]);
    r.samples.push_back(s);
  }
  return r;
}

double Metric(const std::vector<MetricValue>& metrics, const std::string& name) {
  for (const MetricValue& m : metrics) {
    if (m.name == name) return m.value;
  }
  ADD_FAILURE() << "no metric " << name;
  return 0.0;
}

// saturation_time is the flat-out spans' overlap with the window: from the
// last release for the summary, the expectation's own window otherwise.
TEST(SummaryMetrics, SaturationTimeIsTheSpansInsideTheWindow) {
  Scenario firmware;
  firmware.controller = Scenario::Controller::kFirmware;
  Expectation e;
  e.kind = Expectation::Kind::kMetric;
  e.metric = "saturation_time";
  e.condition.op = CompareOp::kBelow;
  e.condition.value = 1.0;
  e.from_s = 0.0025;
  e.to_s = 0.0045;
  firmware.expectations.push_back(e);
  RunResult r = Recording({0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, {1.0, 1.0, 1.0, 1.0, 1.0, 1.0});
  r.samples[1][kColHeld] = 1.0;  // released at 2 ms
  r.saturation_spans = {{0.0, 0.0015}, {0.0018, 0.0030}, {0.0040, 0.0100}};
  EXPECT_NEAR(Metric(SummaryMetrics(firmware, r), "saturation_time_s"), 0.0010 + 0.0060, 1e-15);
  const std::vector<ExpectationResult> results = EvaluateExpectations(firmware, r);
  ASSERT_EQ(results.size(), 1u);
  ASSERT_TRUE(results[0].measured.has_value());
  EXPECT_NEAR(*results[0].measured, 0.0005 + 0.0005, 1e-15);
}

// The verdict built while a run records (no samples kept) is the one of the
// kept recording: every expectation kind and every summary metric, to the bit.
TEST(VerdictBuilder, LiveEqualsTheKeptRecording) {
  Scenario sc;
  sc.controller = Scenario::Controller::kModel;
  sc.model.force_limit_n = 1.0;
  RunResult kept;
  for (int i = 0; i <= 4000; ++i) {
    Sample s;
    const double t = 1e-3 * i;
    s.cycle = Cycles{16'000 * std::uint64_t(i)};
    s[kColTime_s] = t;
    s[kColCartPosition_m] = 0.1 * (1.0 - std::exp(-3.0 * t) * std::cos(9.0 * t));
    s[kColTheta_deg] = 8.0 * std::exp(-t) * std::sin(11.0 * t) + (t > 3.5 ? 100.0 * (t - 3.5) : 0.0);
    s[kColForce_n] = std::cos(5.0 * t);
    s[kColHeld] = t < 0.25 ? 1.0 : 0.0;
    kept.samples.push_back(s);
  }
  for (char ch : std::string("boot\r\nT,1\nready\npartial")) {
    kept.serial_from_firmware.push_back({Cycles{kept.serial_from_firmware.size() * 1000 + 500}, std::uint8_t(ch)});
  }
  const auto expect = [&](Expectation::Kind kind, std::string metric, double from_s, std::optional<double> to_s) {
    Expectation e;
    e.kind = kind;
    e.name = metric;
    e.metric = std::move(metric);
    e.from_s = from_s;
    e.to_s = to_s;
    e.condition = {"cart_position_m", CompareOp::kAbsBelow, 0.2, std::nullopt};
    e.pattern = "^ready$";
    sc.expectations.push_back(e);
  };
  for (const char* m : {"overshoot", "undershoot", "rise_time", "settling_time", "steady_state_error", "peak_angle",
                        "peak_force", "max_cart_travel", "time_to_fall", "control_effort", "saturation_time"}) {
    expect(Expectation::Kind::kMetric, m, 0.5, 5.0);
  }
  expect(Expectation::Kind::kBound, "", 0.0, std::nullopt);
  expect(Expectation::Kind::kBound, "", 4.5, std::nullopt);
  expect(Expectation::Kind::kSerialSeen, "", 0.0, std::nullopt);
  expect(Expectation::Kind::kSerialNotSeen, "", 0.0, std::nullopt);

  auto live = std::make_shared<VerdictBuilder>(sc);
  for (const Sample& s : kept.samples) live->OnSample(s);
  for (const SerialByte& b : kept.serial_from_firmware) live->OnSerialFromFirmware(b);
  RunResult streamed;
  streamed.live_sink = live;

  const auto a = EvaluateExpectations(sc, kept), b = EvaluateExpectations(sc, streamed);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].message, b[i].message) << a[i].name;
    EXPECT_EQ(a[i].passed, b[i].passed) << a[i].name;
    EXPECT_EQ(a[i].measured.has_value(), b[i].measured.has_value()) << a[i].name;
    if (a[i].measured && b[i].measured && !std::isnan(*a[i].measured)) {
      EXPECT_EQ(*a[i].measured, *b[i].measured);
    }
  }
  const auto ma = SummaryMetrics(sc, kept), mb = SummaryMetrics(sc, streamed);
  ASSERT_EQ(ma.size(), 13u);
  ASSERT_EQ(ma.size(), mb.size());
  for (std::size_t i = 0; i < ma.size(); ++i) EXPECT_EQ(ma[i].value, mb[i].value) << ma[i].name;
  EXPECT_EQ(ma[0].value, 0.25) << "the summary starts at the release";
}

}  // namespace
}  // namespace cosim

namespace cosim {
namespace {

// A counter off the plant's count in a run with an encoder_stuck fault: the
// message says the fault put edges on the pins (the decoder may be right).
TEST(EncoderLossVerdict, NamesAnEncoderStuckFaultThatChangedThePins) {
  Scenario s;
  s.controller = Scenario::Controller::kFirmware;
  s.recording.encoder_counter_symbol = "enc_count";
  Expectation e;
  e.kind = Expectation::Kind::kNoEncoderLoss;
  e.name = "no_encoder_loss";
  s.expectations = {e};
  RunResult run;
  run.encoder_edges_sent = 400;
  EncoderCheck& c = run.encoder_check;
  c.available = true;
  c.first_written = Cycles{16'000};
  c.changes_after_written = 90;
  c.count_range_after_written_x4 = 200;
  c.samples_checked = 100;
  c.mismatches = 3;
  c.first_mismatch = Cycles{1'600'000};
  c.scale = 4;
  c.sign = 1;
  const std::vector<ExpectationResult> plain = EvaluateExpectations(s, run);
  ASSERT_EQ(plain.size(), 1u);
  EXPECT_FALSE(plain[0].passed);
  EXPECT_EQ(plain[0].message.find("encoder_stuck"), std::string::npos) << plain[0].message;

  FaultStep stuck;
  stuck.kind = FaultKind::kEncoderChannelStuck;
  TimedStep step;
  step.source_line = 17;
  step.action = stuck;
  s.steps = {step};
  const std::vector<ExpectationResult> faulted = EvaluateExpectations(s, run);
  ASSERT_EQ(faulted.size(), 1u);
  EXPECT_FALSE(faulted[0].passed);
  EXPECT_EQ(faulted[0].message, plain[0].message +
                                    "; the encoder_stuck fault at line 17 puts edges on the pins that the plant's "
                                    "count does not have (a decoder of the pins may be right)");
}

}  // namespace
}  // namespace cosim
