// The motor driver part: ENA high time measured from pin edges per quantum.
#include "cosim/motor_driver.h"

#include <gtest/gtest.h>

#include <vector>

#include "engine_test_util.h"
#include "fixture_path.h"

namespace cosim {
namespace {

constexpr PinRef kIn1{'A', 0, 22};
constexpr PinRef kIn2{'A', 1, 23};
constexpr Cycles kQuantum{160};

// Average duty over `seconds` after a settling time, quantum by quantum.
double AverageDuty(Avr& avr, MotorDriver& driver, double seconds, BridgeQuantum* last = nullptr) {
  driver.Attach();
  const std::uint64_t first = avr.cycle().count / kQuantum.count;
  const auto quanta = std::uint64_t(seconds * test::kFcpuHz / double(kQuantum.count));
  double sum = 0.0;
  for (std::uint64_t k = first; k < first + quanta; ++k) {
    avr.RunUntil(Cycles{(k + 1) * kQuantum.count});
    const BridgeQuantum q = driver.Quantum(k);
    EXPECT_GE(q.forward, 0.0);
    EXPECT_LE(q.forward + q.reverse + q.brake, 1.0);
    sum += EffectiveDuty(q);
    if (last) *last = q;
  }
  return sum / double(quanta);
}

TEST(MotorDriver, FastPwmDutyIsOcrPlusOneOver256) {
  Avr avr(test::FixtureElf("pwm_readback"));
  MotorDriver driver(avr, {PinRef{'B', 7, 13}, kIn1, kIn2, true}, kQuantum);
  avr.RunUntil(Cycles{test::kFcpuHz / 50});
  BridgeQuantum last;
  // 100 periods of 976.6 Hz: whole periods, so the average is the duty.
  const double duty = AverageDuty(avr, driver, 100.0 / 976.5625, &last);
  EXPECT_NEAR(duty, 65.0 / 256.0, 0.5 / 256.0);
  EXPECT_EQ(last.reverse, 0.0);  // IN1 high, IN2 low: forward or coast only
  EXPECT_EQ(last.brake, 0.0);
  EXPECT_GT(driver.ena_rises(), 95u);
}

TEST(MotorDriver, BitBangedEnableIsMeasuredFromItsEdges) {
  Avr avr(test::FixtureElf("pwm_readback"));
  MotorDriver driver(avr, {PinRef{'H', 3, 6}, kIn1, kIn2, true}, kQuantum);
  avr.RunUntil(Cycles{test::kFcpuHz / 50});
  // 300 us high in a period of 1000 us plus the loop's own few cycles.
  EXPECT_NEAR(AverageDuty(avr, driver, 0.2), 0.300, 0.003);
}

TEST(MotorDriver, CutEnableWireMeansBridgeOff) {
  Avr avr(test::FixtureElf("pwm_readback"));
  MotorDriver driver(avr, {PinRef{'B', 7, 13}, kIn1, kIn2, false}, kQuantum);
  avr.RunUntil(Cycles{test::kFcpuHz / 50});
  EXPECT_EQ(AverageDuty(avr, driver, 0.05), 0.0);
  EXPECT_EQ(driver.ena_rises(), 0u);
}

// The engine plans on "the pins stay as they are" and needs to hear once per
// quantum in which they did not.
TEST(MotorDriver, TellsOncePerQuantumWithAChangeAndAnswersForItAfterwards) {
  Avr avr(test::FixtureElf("pwm_readback"));
  MotorDriver driver(avr, {PinRef{'H', 3, 6}, kIn1, kIn2, true}, kQuantum);
  struct Heard {
    std::vector<Cycles> ends;
  } heard;
  driver.Listen([](void* context, Cycles end) noexcept { static_cast<Heard*>(context)->ends.push_back(end); }, &heard);
  avr.RunUntil(Cycles{test::kFcpuHz / 50});
  driver.Attach();
  const Cycles start = avr.cycle();
  avr.RunUntil(start + Cycles{test::kFcpuHz / 100});  // 10 ms: 10 periods of the bit-banged pin
  // A rise and a fall per period, each in its own quantum (they are 300 us apart).
  ASSERT_GE(heard.ends.size(), 19u);
  ASSERT_LE(heard.ends.size(), 21u);
  for (std::size_t i = 0; i < heard.ends.size(); ++i) {
    EXPECT_EQ(heard.ends[i].count % kQuantum.count, 0u);
    if (i > 0) {
      EXPECT_GT(heard.ends[i], heard.ends[i - 1]);
    }
  }
  // The quantum of the last change, now over: a fraction of it high; the
  // quanta around it whole.
  const std::uint64_t k = heard.ends.back().count / kQuantum.count - 1;
  avr.RunUntil(heard.ends.back() + kQuantum);
  const BridgeQuantum changed = driver.Quantum(k);
  EXPECT_GT(changed.forward, 0.0);
  EXPECT_LT(changed.forward, 1.0);
  EXPECT_EQ(changed.reverse + changed.brake, 0.0);
  const BridgeQuantum after = driver.Quantum(k + 1);
  EXPECT_EQ(after.forward, driver.ena() ? 1.0 : 0.0);
  EXPECT_EQ(after, driver.Held());
}

}  // namespace
}  // namespace cosim
