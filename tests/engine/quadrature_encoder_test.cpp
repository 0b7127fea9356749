// The encoder part against a sketch that decodes x4 in INT4/INT5 handlers while
// its main loop keeps writing the same port (the pull-up hazard of simavr).
#include "cosim/quadrature_encoder.h"

#include <gtest/gtest.h>

#include "cosim/input_pins.h"
#include "engine_test_util.h"
#include "fixture_path.h"
#include "plant/encoder.h"

namespace cosim {
namespace {

constexpr PinRef kPinA{'E', 4, 2};
constexpr PinRef kPinB{'E', 5, 3};
constexpr std::uint16_t kPine = 0x2C;  // data address of PINE on the ATmega2560

struct Rig {
  Avr avr{test::FixtureElf("encoder_counter")};
  InputPins pins{avr};
  QuadratureEncoder encoder;
  explicit Rig(QuadratureEncoderConfig config) : encoder(avr, pins, config) { encoder.Attach(); }
  bool PineBit(int bit) const { return (avr.raw()->data[kPine] >> bit) & 1; }
};

TEST(QuadratureEncoder, PhaseSequenceHasBLeadingAWhenCountingUp) {
  // 0 -> 1 -> 2 -> 3: (A,B) = 00 -> 01 -> 11 -> 10, one channel changing per count.
  EXPECT_EQ(QuadraturePhase(0), 0);
  EXPECT_EQ(QuadraturePhase(1), 2);
  EXPECT_EQ(QuadraturePhase(2), 3);
  EXPECT_EQ(QuadraturePhase(3), 1);
  EXPECT_EQ(QuadraturePhase(-1), 1);
  EXPECT_EQ(QuadraturePhase(-1200), 0);
  for (int c = -10; c < 10; ++c) {
    const int changed = QuadraturePhase(c) ^ QuadraturePhase(c + 1);
    EXPECT_TRUE(changed == 1 || changed == 2) << c;
  }
}

// The plant's own lines (its dark slot and B phase error act on them) are
// the pins' lines: one convention (README.md, "Conventions").
TEST(QuadratureEncoder, PinsShowThePlantEncodersLines) {
  for (int c = -10; c < 10; ++c) {
    bool a = false, b = false;
    plant::Encoder::QuadratureLevels(c, a, b);
    EXPECT_EQ(QuadraturePhase(c), (a ? 1 : 0) | (b ? 2 : 0)) << c;
  }
}

TEST(QuadratureEncoder, EdgeReachesThePinRegisterAtItsCycle) {
  Rig rig({kPinA, kPinB, 0});
  rig.avr.RunUntil(Cycles{test::kFcpuHz / 20});  // setup() done
  ASSERT_FALSE(rig.PineBit(5));
  const Cycles edge = rig.avr.cycle() + Cycles{1237};
  ASSERT_TRUE(rig.encoder.QueueCount(edge, 1));  // count 0 -> 1: B rises
  // RunUntil stops at the first instruction boundary at or past its target,
  // so stop short by more than the longest instruction (5 cycles).
  rig.avr.RunUntil(edge - Cycles{6});
  ASSERT_LT(rig.avr.cycle(), edge);
  EXPECT_FALSE(rig.PineBit(5)) << "before its cycle the pin must still be low (now " << rig.avr.cycle().count << ")";
  rig.avr.RunUntil(edge + Cycles{5});  // at most one instruction late
  EXPECT_TRUE(rig.PineBit(5));
  EXPECT_FALSE(rig.PineBit(4));
  EXPECT_EQ(rig.encoder.edges_sent(), 1u);
}

// Sends `forward` counts up then `back` down at a steady edge rate and returns
// the sketch's counter.
double SendAndCount(Rig& rig, int forward, int back, double edges_per_s) {
  rig.avr.RunUntil(Cycles{test::kFcpuHz / 20});
  const auto spacing = std::uint64_t(test::kFcpuHz / edges_per_s);
  Cycles when = rig.avr.cycle() + Cycles{1000};
  std::int64_t count = rig.encoder.count_sent();
  // Queue in batches, as the engine does each quantum.
  auto run_edges = [&](int n, int direction) {
    for (int i = 0; i < n; ++i) {
      count += direction;
      EXPECT_TRUE(rig.encoder.QueueCount(when, count));
      when += Cycles{spacing};
      if (i % 64 == 63) rig.avr.RunUntil(when - Cycles{spacing});
    }
  };
  run_edges(forward, +1);
  run_edges(back, -1);
  rig.avr.RunUntil(when + Cycles{10000});
  EXPECT_EQ(test::ReadVariable(rig.avr, "encoder_errors"), 0.0);
  return test::ReadVariable(rig.avr, "encoder_count");
}

TEST(QuadratureEncoder, SketchCountsEveryEdgeWhileWritingTheSamePort) {
  Rig rig({kPinA, kPinB, 0});
  EXPECT_EQ(SendAndCount(rig, 3000, 1100, 5000.0), 1900.0);
  EXPECT_EQ(rig.encoder.count_sent(), 1900);
  EXPECT_EQ(rig.encoder.edges_sent(), 4100u);
}

TEST(QuadratureEncoder, SwappedWiresCountBackwards) {
  Rig rig({kPinB, kPinA, 0});  // channel A on pin 3, B on pin 2
  EXPECT_EQ(SendAndCount(rig, 500, 0, 5000.0), -500.0);
  EXPECT_EQ(rig.encoder.count_sent(), 500);
}

TEST(QuadratureEncoder, StuckChannelLosesTheCount) {
  Rig rig({kPinA, kPinB, 0});
  rig.avr.RunUntil(Cycles{test::kFcpuHz / 20});
  rig.encoder.Stick('A', false);
  const double counted = SendAndCount(rig, 400, 0, 5000.0 /* edges/s */);
  // With A stuck low only B toggles: the decoder sees 0->2->0->2..., +1 then -1.
  EXPECT_LE(std::abs(counted), 1.0);
  EXPECT_EQ(rig.encoder.count_sent(), 400);
}

TEST(QuadratureEncoder, DroppedChangesAreNeverSentAndTheRestAre) {
  Rig rig({kPinA, kPinB, 0});
  rig.avr.RunUntil(Cycles{test::kFcpuHz / 20});
  const Cycles start = rig.avr.cycle();
  for (int i = 1; i <= 6; ++i) ASSERT_TRUE(rig.encoder.QueueCount(start + Cycles{1000u * i}, i));
  // A plan cut at start + 3500: the changes at 4000, 5000, 6000 go.
  rig.encoder.DropAfter(start + Cycles{3500});
  EXPECT_EQ(rig.encoder.queued_count(), 3);
  rig.avr.RunUntil(start + Cycles{10000});
  EXPECT_EQ(rig.encoder.count_sent(), 3);
  EXPECT_EQ(rig.encoder.edges_sent(), 3u);
  // Dropping everything disarms the timer; queueing again re-arms it.
  ASSERT_TRUE(rig.encoder.QueueCount(rig.avr.cycle() + Cycles{500}, 4));
  rig.encoder.DropAfter(rig.avr.cycle());
  rig.avr.RunUntil(rig.avr.cycle() + Cycles{2000});
  EXPECT_EQ(rig.encoder.count_sent(), 3);
  ASSERT_TRUE(rig.encoder.QueueCount(rig.avr.cycle() + Cycles{500}, 2));
  rig.avr.RunUntil(rig.avr.cycle() + Cycles{2000});
  EXPECT_EQ(rig.encoder.count_sent(), 2);
}

}  // namespace
}  // namespace cosim
