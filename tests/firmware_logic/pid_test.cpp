// PID_v1 semantics, against sequences computed by hand in the comments.
#include "src/pid.h"

#include <gtest/gtest.h>

namespace fw {
namespace {

Pid Automatic(PidGains gains, uint32_t sample_ms, float lo, float hi, PidDirection dir = PidDirection::kDirect,
              float input = 0.0f) {
  Pid pid(gains, dir, sample_ms, lo, hi);
  pid.SetMode(PidMode::kAutomatic, input);
  return pid;
}

TEST(Pid, ProportionalIsGainTimesError) {
  Pid pid = Automatic({2.0f, 0.0f, 0.0f}, 100, -100.0f, 100.0f);
  ASSERT_TRUE(pid.Compute(0, 1.0f, 5.0f));  // first call computes at once
  EXPECT_FLOAT_EQ(pid.output(), 8.0f);      // 2 * (5 - 1)
  ASSERT_TRUE(pid.Compute(100, 3.0f, 5.0f));
  EXPECT_FLOAT_EQ(pid.output(), 4.0f);
  ASSERT_TRUE(pid.Compute(200, 60.0f, 5.0f));
  EXPECT_FLOAT_EQ(pid.output(), -100.0f);  // 2 * -55 = -110, clamped
}

TEST(Pid, IntegralScalesBySampleTimeAndClampsWithoutWindup) {
  // ki = 10 /s at 100 ms: 1 unit per sample per unit of error.
  Pid pid = Automatic({0.0f, 10.0f, 0.0f}, 100, -10.0f, 10.0f);
  const float expected[] = {3.0f, 6.0f, 9.0f, 10.0f, 10.0f};
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(pid.Compute(static_cast<uint32_t>(i * 100), 0.0f, 3.0f));
    EXPECT_FLOAT_EQ(pid.output(), expected[i]) << "sample " << i;
  }
  EXPECT_FLOAT_EQ(pid.integral(), 10.0f);
  // Clamped integral: the first sample of opposite error comes off the limit at once.
  ASSERT_TRUE(pid.Compute(500, 0.0f, -2.0f));
  EXPECT_FLOAT_EQ(pid.output(), 8.0f);
}

TEST(Pid, IntegralSampleScalingFollowsSetSampleTime) {
  Pid pid = Automatic({0.0f, 10.0f, 0.0f}, 100, -100.0f, 100.0f);
  ASSERT_TRUE(pid.SetSampleTime(10));  // now 0.1 per sample per unit error
  ASSERT_TRUE(pid.Compute(0, 0.0f, 1.0f));
  EXPECT_FLOAT_EQ(pid.output(), 0.1f);
  ASSERT_TRUE(pid.Compute(10, 0.0f, 1.0f));
  EXPECT_FLOAT_EQ(pid.output(), 0.2f);
  EXPECT_FALSE(pid.SetSampleTime(0));
  EXPECT_EQ(pid.sample_time_ms(), 10u);
}

TEST(Pid, DerivativeActsOnMeasurementNotSetpoint) {
  // kd = 0.5 s at 100 ms: 5 units per unit of input change per sample.
  Pid pid = Automatic({0.0f, 0.0f, 0.5f}, 100, -100.0f, 100.0f);
  ASSERT_TRUE(pid.Compute(0, 0.0f, 0.0f));
  EXPECT_FLOAT_EQ(pid.output(), 0.0f);
  ASSERT_TRUE(pid.Compute(100, 1.0f, 0.0f));
  EXPECT_FLOAT_EQ(pid.output(), -5.0f);
  ASSERT_TRUE(pid.Compute(200, 3.0f, 0.0f));
  EXPECT_FLOAT_EQ(pid.output(), -10.0f);
  // A setpoint step with a steady input gives no derivative kick.
  ASSERT_TRUE(pid.Compute(300, 3.0f, 50.0f));
  EXPECT_FLOAT_EQ(pid.output(), 0.0f);
}

TEST(Pid, DerivativeScalesInverselyWithSampleTime) {
  Pid pid = Automatic({0.0f, 0.0f, 0.1f}, 5, -255.0f, 255.0f);  // Table III angle kd at 5 ms
  ASSERT_TRUE(pid.Compute(0, 0.0f, 0.0f));
  ASSERT_TRUE(pid.Compute(5, 1.0f, 0.0f));
  EXPECT_FLOAT_EQ(pid.output(), -20.0f);  // 0.1 / 0.005 per pulse
}

TEST(Pid, ComputesOnlyWhenSampleTimeElapsedSinceLastCompute) {
  Pid pid = Automatic({1.0f, 0.0f, 0.0f}, 5, -100.0f, 100.0f);
  EXPECT_TRUE(pid.Compute(0, 0.0f, 1.0f));
  EXPECT_FALSE(pid.Compute(4, 0.0f, 2.0f));
  EXPECT_FLOAT_EQ(pid.output(), 1.0f);  // held between samples
  EXPECT_TRUE(pid.Compute(5, 0.0f, 2.0f));
  EXPECT_FALSE(pid.Compute(9, 0.0f, 3.0f));
  // A late call computes, and the next sample is timed from it (lastTime = now).
  EXPECT_TRUE(pid.Compute(12, 0.0f, 3.0f));
  EXPECT_FALSE(pid.Compute(16, 0.0f, 3.0f));
  EXPECT_TRUE(pid.Compute(17, 0.0f, 3.0f));
}

TEST(Pid, SampleGatingSurvivesMillisWrap) {
  Pid pid = Automatic({1.0f, 0.0f, 0.0f}, 5, -100.0f, 100.0f);
  EXPECT_TRUE(pid.Compute(0xFFFFFFFEu, 0.0f, 1.0f));
  EXPECT_FALSE(pid.Compute(1u, 0.0f, 1.0f));  // 3 ms later
  EXPECT_TRUE(pid.Compute(3u, 0.0f, 1.0f));   // 5 ms later
}

TEST(Pid, ReverseNegatesEveryTerm) {
  Pid pid = Automatic({2.0f, 10.0f, 0.5f}, 100, -100.0f, 100.0f, PidDirection::kReverse);
  ASSERT_TRUE(pid.Compute(0, 0.0f, 4.0f));
  // -(2*4) - (1*4) = -12, no input change yet
  EXPECT_FLOAT_EQ(pid.output(), -12.0f);
  ASSERT_TRUE(pid.Compute(100, 1.0f, 4.0f));
  // -(2*3) + integral -(4+3) + 5*(1-0) = -6 - 7 + 5 = -8
  EXPECT_FLOAT_EQ(pid.output(), -8.0f);
  pid.SetDirection(PidDirection::kDirect);
  ASSERT_TRUE(pid.Compute(200, 1.0f, 4.0f));
  // 2*3 + (-7 + 3) - 0 = 2
  EXPECT_FLOAT_EQ(pid.output(), 2.0f);
}

TEST(Pid, NegativeGainsAreRejected) {
  Pid pid(PidGains{1.0f, 2.0f, 3.0f}, PidDirection::kDirect, 10, -1.0f, 1.0f);
  EXPECT_FALSE(pid.SetTunings(PidGains{-1.0f, 2.0f, 3.0f}));
  EXPECT_FALSE(pid.SetTunings(PidGains{1.0f, -0.1f, 3.0f}));
  EXPECT_FALSE(pid.SetTunings(PidGains{1.0f, 2.0f, -3.0f}));
  EXPECT_FLOAT_EQ(pid.gains().kp, 1.0f);
  EXPECT_FLOAT_EQ(pid.gains().ki, 2.0f);
  EXPECT_FLOAT_EQ(pid.gains().kd, 3.0f);
  Pid negative(PidGains{-1.0f, 0.0f, 0.0f}, PidDirection::kDirect, 10, -1.0f, 1.0f);
  EXPECT_FLOAT_EQ(negative.gains().kp, 0.0f);
}

TEST(Pid, ManualModeDoesNotComputeAndSwitchToAutomaticIsBumpless) {
  Pid pid(PidGains{0.0f, 0.0f, 0.0f}, PidDirection::kDirect, 10, -100.0f, 100.0f);
  EXPECT_FALSE(pid.Compute(0, 5.0f, 0.0f));
  pid.SetManualOutput(42.0f);
  pid.SetMode(PidMode::kAutomatic, 7.0f);
  EXPECT_FLOAT_EQ(pid.integral(), 42.0f);  // integral starts at the manual output
  ASSERT_TRUE(pid.SetTunings(PidGains{0.0f, 0.0f, 1.0f}));
  ASSERT_TRUE(pid.Compute(0, 7.0f, 0.0f));
  EXPECT_FLOAT_EQ(pid.output(), 42.0f);  // derivative from the input at the switch: none
  pid.SetManualOutput(0.0f);             // ignored in automatic
  EXPECT_FLOAT_EQ(pid.output(), 42.0f);
}

TEST(Pid, BumplessStartClampsTheManualOutput) {
  Pid pid(PidGains{0.0f, 0.0f, 0.0f}, PidDirection::kDirect, 10, -10.0f, 10.0f);
  pid.SetManualOutput(50.0f);
  pid.SetMode(PidMode::kAutomatic, 0.0f);
  EXPECT_FLOAT_EQ(pid.integral(), 10.0f);
}

TEST(Pid, OutputLimitsClampWhenAutomaticAndRejectEmptyRange) {
  Pid pid = Automatic({0.0f, 10.0f, 0.0f}, 100, -100.0f, 100.0f);
  ASSERT_TRUE(pid.Compute(0, 0.0f, 50.0f));
  EXPECT_FLOAT_EQ(pid.output(), 50.0f);
  EXPECT_FALSE(pid.SetOutputLimits(5.0f, 5.0f));
  EXPECT_FALSE(pid.SetOutputLimits(6.0f, 5.0f));
  ASSERT_TRUE(pid.SetOutputLimits(-20.0f, 20.0f));
  EXPECT_FLOAT_EQ(pid.output(), 20.0f);
  EXPECT_FLOAT_EQ(pid.integral(), 20.0f);
}

}  // namespace
}  // namespace fw
