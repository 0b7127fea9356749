// The encoder counter check for firmware written with other conventions
// than ours: x1, x2 and x4 decoders, a mirrored sign, a zero at power-on or
// set late by setup(), a 2-byte counter that wraps, a symbol that never
// changes, and a firmware that really loses edges. Each fixture runs in the
// engine with a swinging pendulum; the verdict is no_encoder_loss's
// (JudgeCounter, which the verdict calls).
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <string>

#include "cosim/counter_check.h"
#include "cosim/engine.h"
#include "engine_test_util.h"
#include "fixture_path.h"

namespace cosim {
namespace {

constexpr double kSwingFromHanging_rad = 0.7;  // 40 deg: the fastest edges ~2000/s

// The pendulum let go 40 degrees from hanging at power-on; the motor is
// never driven (the fixtures only count), so it swings both ways.
Scenario Swing(const std::string& fixture, const std::string& symbol, double duration_s = 1.5) {
  Scenario s = test::FirmwareScenario(test::FixtureElf(fixture), duration_s);
  s.initial.theta_rad = std::numbers::pi - kSwingFromHanging_rad;
  s.recording.encoder_counter_symbol = symbol;
  return s;
}

// Still until `move_at_s`, then turned by hand 40 degrees and let go.
Scenario HeldThenSwung(const std::string& fixture, const std::string& symbol, double move_at_s) {
  Scenario s = test::FirmwareScenario(test::FixtureElf(fixture), move_at_s + 1.5);
  s.recording.encoder_counter_symbol = symbol;
  s.steps.push_back(test::At(0.0, HoldStep{std::numbers::pi}));
  s.steps.push_back(test::At(move_at_s, HoldStep{std::numbers::pi - kSwingFromHanging_rad}));
  s.steps.push_back(test::At(move_at_s + 0.6, ReleaseStep{}));
  return s;
}

RunResult RunIt(const Scenario& s, EngineOptions options = {}) {
  options.keep_samples = true;
  Engine engine(s, options);
  return engine.Run();
}

CounterVerdict Judge(const RunResult& r, const Scenario& s) {
  return JudgeCounter(r.encoder_check, r.encoder_edges_sent, s.recording.encoder_counter_symbol, test::kFcpuHz);
}

bool Contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

void ExpectConvention(const EncoderCheck& c, int scale, int sign, std::int64_t zero) {
  EXPECT_EQ(c.scale, scale);
  EXPECT_EQ(c.sign, sign);
  EXPECT_LE(c.offset_min, zero);
  EXPECT_GE(c.offset_max, zero);
  EXPECT_FALSE(c.convention_mismatch);
  EXPECT_EQ(c.mismatches, 0u);
}

// The count moved well beyond what fitting needs, both ways.
void ExpectRealSwing(const RunResult& r) {
  EXPECT_GT(r.encoder_edges_sent, 1000u);
  EXPECT_GT(r.encoder_check.samples_checked, 1000u);
}

TEST(EncoderConventions, X1RisingInterruptIsFittedAsX1AndPasses) {
  const Scenario s = Swing("enc_x1_rising", "pulses");
  const RunResult r = RunIt(s);
  ExpectRealSwing(r);
  const CounterVerdict v = Judge(r, s);
  EXPECT_TRUE(v.passed) << v.message;
  ExpectConvention(r.encoder_check, 1, +1, 0);
  EXPECT_TRUE(Contains(v.message, "x1, sign +1")) << v.message;
  // The firmware's count is a quarter of ours, give or take its quantisation.
  ASSERT_TRUE(r.encoder_count_firmware);
  const double quarter = double(r.encoder_count_sent - (-1200)) / 4.0;
  EXPECT_NEAR(double(*r.encoder_count_firmware), quarter, 1.0);
}

TEST(EncoderConventions, X1DeclaredPassesAndX4DeclaredIsAScaleMismatchNotLostEdges) {
  Scenario s = Swing("enc_x1_rising", "pulses");
  s.recording.encoder_counter = {1, +1, 0, std::nullopt};
  const RunResult declared = RunIt(s);
  const CounterVerdict ok = Judge(declared, s);
  EXPECT_TRUE(ok.passed) << ok.message;
  EXPECT_TRUE(Contains(ok.message, "(declared)")) << ok.message;

  s.recording.encoder_counter = {4, +1, 0, std::nullopt};
  const RunResult wrong = RunIt(s);
  const CounterVerdict bad = Judge(wrong, s);
  EXPECT_FALSE(bad.passed);
  EXPECT_TRUE(Contains(bad.message, "scale/sign mismatch")) << bad.message;
  EXPECT_FALSE(Contains(bad.message, "lost edges:")) << bad.message;
  EXPECT_EQ(wrong.encoder_check.mismatches, 0u);
}

TEST(EncoderConventions, X2ChangeOnAIsFittedAsX2) {
  const Scenario s = Swing("enc_x2_change", "half_cycles");
  const RunResult r = RunIt(s);
  ExpectRealSwing(r);
  const CounterVerdict v = Judge(r, s);
  EXPECT_TRUE(v.passed) << v.message;
  ExpectConvention(r.encoder_check, 2, +1, 0);
}

// A C++ file static found by its plain name; its zero (1000) is set by
// setup() 100 ms after power-on, and nothing is checked before that.
TEST(EncoderConventions, X4InACxxStaticWithItsOwnZeroSetBySetup) {
  Scenario s = HeldThenSwung("enc_x4_static", "ticks", 0.3);
  const RunResult r = RunIt(s);
  ExpectRealSwing(r);
  const CounterVerdict v = Judge(r, s);
  EXPECT_TRUE(v.passed) << v.message;
  ExpectConvention(r.encoder_check, 4, +1, 1000);
  EXPECT_EQ(r.encoder_check.offset_min, r.encoder_check.offset_max) << "x4: an exact zero";
  ASSERT_TRUE(r.encoder_check.first_written);
  EXPECT_GT(r.encoder_check.first_written->count, test::kFcpuHz / 10) << "written by setup() after its 100 ms wait";
  ASSERT_TRUE(r.encoder_count_firmware);
  EXPECT_EQ(*r.encoder_count_firmware, 1000 + (r.encoder_count_sent - (-1200)));

  s.recording.encoder_counter = {4, +1, 1000, std::nullopt};
  const RunResult declared = RunIt(s);
  EXPECT_TRUE(Judge(declared, s).passed) << Judge(declared, s).message;
}

// Swinging from power-on: edges go out while the Arduino core boots and
// setup() waits, before the firmware has a counter. Not lost edges.
TEST(EncoderConventions, EdgesBeforeTheFirmwareFirstWritesItsCounterAreNotChecked) {
  const Scenario s = Swing("enc_x4_static", "ticks");
  const RunResult r = RunIt(s);
  ASSERT_TRUE(r.encoder_check.first_written);
  std::uint64_t edges_before = 0;
  for (const Sample& sample : r.samples) {
    if (sample.cycle <= *r.encoder_check.first_written) edges_before = std::uint64_t(sample[kColEncoderEdgesSent]);
  }
  EXPECT_GT(edges_before, 10u) << "the test needs edges before setup() wrote the counter";
  const CounterVerdict v = Judge(r, s);
  EXPECT_TRUE(v.passed) << v.message;
  EXPECT_EQ(r.encoder_check.scale, 4);
  EXPECT_EQ(r.encoder_check.mismatches, 0u);
}

TEST(EncoderConventions, MirroredSignIsFittedAndADeclaredPlusIsASignMismatch) {
  Scenario s = Swing("enc_x4_mirrored", "angle_counts");
  const RunResult fitted = RunIt(s);
  ExpectRealSwing(fitted);
  const CounterVerdict v = Judge(fitted, s);
  EXPECT_TRUE(v.passed) << v.message;
  ExpectConvention(fitted.encoder_check, 4, -1, 0);
  ASSERT_TRUE(fitted.encoder_count_firmware);
  EXPECT_EQ(*fitted.encoder_count_firmware, -(fitted.encoder_count_sent - (-1200)));

  s.recording.encoder_counter.sign = +1;
  const RunResult wrong = RunIt(s);
  const CounterVerdict bad = Judge(wrong, s);
  EXPECT_FALSE(bad.passed);
  EXPECT_TRUE(Contains(bad.message, "scale/sign mismatch")) << bad.message;
  EXPECT_EQ(wrong.encoder_check.mismatches, 0u) << "a wrong sign is not lost edges";
}

// The counter starts at 0, not at our -1200: declared so it passes; our own
// zero declared for it is a mismatch of the convention, not lost edges.
TEST(EncoderConventions, ZeroAtPowerOn) {
  Scenario s = Swing("enc_x4_mirrored", "angle_counts");
  s.recording.encoder_counter = {4, -1, 0, std::nullopt};
  const RunResult declared = RunIt(s);
  const CounterVerdict ok = Judge(declared, s);
  EXPECT_TRUE(ok.passed) << ok.message;
  EXPECT_TRUE(Contains(ok.message, "x4, sign -1, zero 0 (declared)")) << ok.message;

  s.recording.encoder_counter.offset = -1200;
  const RunResult ours = RunIt(s);
  const CounterVerdict bad = Judge(ours, s);
  EXPECT_FALSE(bad.passed);
  EXPECT_TRUE(Contains(bad.message, "scale/sign mismatch")) << bad.message;
  EXPECT_EQ(ours.encoder_check.mismatches, 0u);
}

TEST(EncoderConventions, TwoByteCounterIsRefusedUnlessDeclared) {
  Scenario s = Swing("enc_u16_midscale", "position");
  const RunResult undeclared = RunIt(s);
  EXPECT_FALSE(undeclared.encoder_check.available);
  const CounterVerdict refused = Judge(undeclared, s);
  EXPECT_FALSE(refused.passed);
  EXPECT_TRUE(Contains(refused.message, "2-byte")) << refused.message;
  EXPECT_TRUE(Contains(refused.message, "bytes: 2")) << refused.message;
}

// Mid-scale 32768 read as int16 is -32768: every swing through the rest
// position wraps it, and the check follows.
TEST(EncoderConventions, DeclaredTwoByteCounterIsFollowedThroughItsWrapAround) {
  Scenario s = HeldThenSwung("enc_u16_midscale", "position", 0.05);  // swings both ways through hanging
  s.recording.encoder_counter.bytes = 2;
  s.recording.encoder_counter.offset = 32768;
  const RunResult r = RunIt(s);
  ExpectRealSwing(r);
  const CounterVerdict v = Judge(r, s);
  EXPECT_TRUE(v.passed) << v.message;
  ExpectConvention(r.encoder_check, 4, +1, 32768);
  const std::size_t column = std::size_t(
      std::find(r.firmware_columns.begin(), r.firmware_columns.end(), "fw_position") - r.firmware_columns.begin());
  ASSERT_LT(column, r.firmware_columns.size());
  bool low = false, high = false;
  for (const Sample& sample : r.samples) {
    low = low || sample.firmware[column] < -32000;
    high = high || sample.firmware[column] > 32000;
  }
  EXPECT_TRUE(low && high) << "the raw 16-bit value must have wrapped";

  Scenario fitted = HeldThenSwung("enc_u16_midscale", "position", 0.05);
  fitted.recording.encoder_counter.bytes = 2;
  const RunResult f = RunIt(fitted);
  EXPECT_TRUE(Judge(f, fitted).passed) << Judge(f, fitted).message;
  EXPECT_EQ(f.encoder_check.scale, 4);
}

TEST(EncoderConventions, ASymbolThatNeverChangesIsSaidSo) {
  const Scenario s = Swing("enc_x1_rising", "turns");
  const RunResult r = RunIt(s);
  const CounterVerdict v = Judge(r, s);
  EXPECT_FALSE(v.passed);
  EXPECT_TRUE(Contains(v.message, "never changed")) << v.message;
  EXPECT_TRUE(Contains(v.message, "`turns`")) << v.message;
}

// A correct decoder in a firmware that keeps interrupts off 1.5 ms at a time:
// fitted as x4 while a slow hand turns the pendulum (an edge every 5 ms),
// then caught losing edges once it is let go and swings fast. The same run
// with the default settle time is a scale/sign mismatch at the first late
// count: a firmware this slow needs encoder_settle_cycles raised.
TEST(EncoderConventions, AFirmwareThatDropsEdgesIsStillCaughtAsLostEdges) {
  Scenario s = test::FirmwareScenario(test::FixtureElf("enc_x4_lossy"), 3.0);
  s.recording.encoder_counter_symbol = "steps";
  s.sensor_overrides["hand.max_rate_rad_per_s"] = 0.5;
  s.steps.push_back(test::At(0.0, HoldStep{std::numbers::pi}));
  s.steps.push_back(test::At(0.05, HoldStep{std::numbers::pi - kSwingFromHanging_rad}));
  s.steps.push_back(test::At(1.6, ReleaseStep{}));
  // It counts an edge up to 1.5 ms late (after its refresh): only samples
  // 2 ms after the last edge are settled (at the turns of the swing, when
  // the fast part has gone by).
  EngineOptions options;
  options.encoder_settle_cycles = 32'000;
  const RunResult r = RunIt(s, options);
  const CounterVerdict v = Judge(r, s);
  EXPECT_FALSE(v.passed);
  EXPECT_FALSE(r.encoder_check.convention_mismatch) << v.message;
  EXPECT_EQ(r.encoder_check.scale, 4);
  EXPECT_EQ(r.encoder_check.sign, +1);
  EXPECT_GT(r.encoder_check.mismatches, 0u);
  EXPECT_TRUE(Contains(v.message, "lost edges:")) << v.message;
  ASSERT_TRUE(r.encoder_check.first_mismatch);
  EXPECT_GT(r.encoder_check.first_mismatch->count, std::uint64_t(1.6 * test::kFcpuHz)) << "after the release";
}

}  // namespace
}  // namespace cosim
