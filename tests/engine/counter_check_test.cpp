// CounterCheck without an MCU: decoders of every kind (x4; x2 on either
// channel; x1 on each of the four edge kinds, the way a RISING/FALLING
// interrupt reading the other channel counts, drift and all) in both signs,
// driven edge by edge by a random walk of the plant's count and read every
// 1, 3 or 17 edges, are never called wrong and are fitted as what they are;
// one lost count is lost edges; a wrong declaration is a scale/sign mismatch.
#include "cosim/counter_check.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>

#include "cosim/quadrature_encoder.h"

namespace cosim {
namespace {

constexpr std::int64_t kPowerOn = -1200;

// What a correct decoder holds, edge by edge.
struct IdealDecoder {
  int scale;          // 4: every edge; 2: both edges of `channel`; 1: `rising` edges of `channel` only
  int sign;           // +1 counts up with the plant
  int channel;        // 0: A, 1: B
  bool rising;        // x1 only
  std::int64_t zero;  // its value at power-on
  std::int64_t value = 0;

  void Step(std::int64_t from, std::int64_t to) {
    const int direction = to > from ? +1 : -1;
    const bool before = (QuadraturePhase(from) >> channel) & 1u;
    const bool after = (QuadraturePhase(to) >> channel) & 1u;
    bool counts = scale == 4 || (scale == 2 && before != after) || (scale == 1 && !before == rising && after == rising);
    if (counts) value += sign * direction;
  }
};

// Runs of random length, down to single edges: it sweeps, dithers on
// edges and turns at every phase, which makes a one-edge-kind x1 decoder
// (a RISING interrupt) drift from the position, as it does on a real shaft.
struct Walk {
  std::mt19937_64 rng{12345};
  std::int64_t count = kPowerOn;
  int direction = +1;
  std::int64_t Next() {
    if (std::uniform_int_distribution<int>(0, 9)(rng) == 0) direction = -direction;
    count += direction;
    return count;
  }
};

// `lose_at`: the decoder misses that step (it never counts it).
void Drive(IdealDecoder decoder, const EncoderCounterConvention& declared, EncoderCheck& out, int steps,
           int lose_at = -1, int sample_every = 1) {
  decoder.value = decoder.zero;
  CounterCheck check(declared, kPowerOn, decoder.zero == 0 ? 1 : 0, 0, out);
  Walk walk;
  std::uint64_t t = 0;
  check.Observe(Cycles{t++}, decoder.value, walk.count, true);  // written at power-on (value != "reset")
  for (int i = 0; i < steps; ++i) {
    const std::int64_t from = walk.count;
    const std::int64_t to = walk.Next();
    if (i != lose_at) decoder.Step(from, to);
    check.Moved(to);
    if (i % sample_every == 0) check.Observe(Cycles{t++}, decoder.value, walk.count, true);
  }
}

std::vector<IdealDecoder> AllDecoders() {
  std::vector<IdealDecoder> all;
  for (int sign : {+1, -1}) {
    all.push_back({4, sign, 0, false, 0});
    for (int channel : {0, 1}) {
      all.push_back({2, sign, channel, false, 37});
      for (bool rising : {true, false}) all.push_back({1, sign, channel, rising, -5});
    }
  }
  return all;
}

TEST(CounterCheck, EveryCorrectDecoderIsFittedAndNeverCalledWrong) {
  for (const IdealDecoder& d : AllDecoders()) {
    for (int every : {1, 3, 17}) {
      EncoderCheck out;
      Drive(d, {}, out, 20'000, -1, every);
      SCOPED_TRACE("x" + std::to_string(d.scale) + " sign " + std::to_string(d.sign) + " channel " +
                   std::to_string(d.channel) + (d.rising ? " rising" : " falling") + " every " + std::to_string(every));
      EXPECT_FALSE(out.convention_mismatch);
      EXPECT_EQ(out.mismatches, 0u);
      EXPECT_EQ(out.scale, d.scale);
      EXPECT_EQ(out.sign, d.sign);
      EXPECT_LE(out.offset_min, d.zero);
      EXPECT_GE(out.offset_max, d.zero);
      EXPECT_TRUE(JudgeCounter(out, 20'000, "c", 16e6).passed);
    }
  }
}

TEST(CounterCheck, DeclaredConventionsOfCorrectDecodersPass) {
  for (const IdealDecoder& d : AllDecoders()) {
    EncoderCheck out;
    Drive(d, {d.scale, d.sign, d.zero, std::nullopt}, out, 20'000);
    EXPECT_EQ(out.mismatches, 0u) << "x" << d.scale << " sign " << d.sign;
    EXPECT_FALSE(out.convention_mismatch);
    EXPECT_TRUE(out.scale_declared && out.sign_declared && out.offset_declared);
  }
}

TEST(CounterCheck, OneLostCountIsLostEdgesForEveryDecoder) {
  for (const IdealDecoder& d : AllDecoders()) {
    // The walk must count something at the lost step: lose every step from
    // one on, for an x1, until a counting one is found.
    for (int lose_at = 5'000; lose_at < 5'050; ++lose_at) {
      IdealDecoder probe = d;
      probe.value = 0;
      Walk walk;
      for (int i = 0; i < lose_at; ++i) walk.Next();
      const std::int64_t from = walk.count;
      const std::int64_t to = walk.Next();
      probe.Step(from, to);
      if (probe.value == 0) continue;  // this step is not one the decoder counts
      EncoderCheck out;
      Drive(d, {}, out, 20'000, lose_at);
      EXPECT_FALSE(out.convention_mismatch) << "x" << d.scale;
      EXPECT_GT(out.mismatches, 0u) << "x" << d.scale << " sign " << d.sign << " lost at " << lose_at;
      const CounterVerdict v = JudgeCounter(out, 20'000, "c", 16e6);
      EXPECT_FALSE(v.passed);
      EXPECT_EQ(v.message.rfind("lost edges:", 0), 0u) << v.message;
      break;
    }
  }
}

TEST(CounterCheck, WrongDeclarationsAreScaleSignMismatches) {
  const IdealDecoder x1{1, +1, 0, true, 0};
  for (const EncoderCounterConvention& wrong : {EncoderCounterConvention{4, std::nullopt, std::nullopt, std::nullopt},
                                                EncoderCounterConvention{2, +1, std::nullopt, std::nullopt},
                                                EncoderCounterConvention{std::nullopt, -1, std::nullopt, std::nullopt},
                                                EncoderCounterConvention{1, +1, 900, std::nullopt}}) {
    EncoderCheck out;
    Drive(x1, wrong, out, 20'000);
    EXPECT_TRUE(out.convention_mismatch);
    EXPECT_EQ(out.mismatches, 0u);
    const CounterVerdict v = JudgeCounter(out, 20'000, "c", 16e6);
    EXPECT_FALSE(v.passed);
    EXPECT_EQ(v.message.rfind("scale/sign mismatch", 0), 0u) << v.message;
  }
}

TEST(CounterCheck, NothingIsCheckedBeforeTheCounterIsFirstWritten) {
  EncoderCheck out;
  CounterCheck check({}, kPowerOn, 0, 0, out);
  // SRAM still 0 (the C runtime has not run) while the count is -1200 and moving.
  for (int i = 0; i < 50; ++i)
    EXPECT_EQ(check.Observe(Cycles{std::uint64_t(i)}, 0, kPowerOn - i, true), CounterCheck::Reading::kNotChecked);
  EXPECT_FALSE(out.first_written);
  EXPECT_EQ(out.samples_checked, 0u);
  const CounterVerdict v = JudgeCounter(out, 50, "encoder_count", 16e6);
  EXPECT_FALSE(v.passed);
  EXPECT_NE(v.message.find("never changed"), std::string::npos) << v.message;
  // Written: checked from there.
  EXPECT_EQ(check.Observe(Cycles{60}, -1250, kPowerOn - 50, true), CounterCheck::Reading::kConsistent);
  EXPECT_TRUE(out.first_written);
}

TEST(CounterCheck, TwoByteCounterFollowedThroughItsWrap) {
  EncoderCheck out;
  EncoderCounterConvention declared;
  declared.offset = 32760;
  declared.bytes = 2;
  CounterCheck check(declared, kPowerOn, 0, 16, out);
  for (int i = 0; i <= 40; ++i) {
    const std::int64_t value = 32760 + i;
    const auto raw = std::int64_t(std::int16_t(std::uint16_t(value)));  // read as int16
    EXPECT_NE(check.Observe(Cycles{std::uint64_t(i)}, raw, kPowerOn + i, true), CounterCheck::Reading::kLostEdges) << i;
  }
  EXPECT_EQ(out.mismatches, 0u);
  EXPECT_FALSE(out.convention_mismatch);
  EXPECT_EQ(out.scale, 4);
  EXPECT_EQ(out.offset_min, 32760);
}

}  // namespace
}  // namespace cosim
