// The configuration's numbers against the physics and datasheets they come from.
#include "src/config.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/sonar.h"

namespace fw {
namespace {

using namespace config;

TEST(Config, AngleSampleIsShortAgainstTheUprightPendulumsDivergence) {
  // Table I: a uniform rod, m = 0.0374 kg, l = 0.38 m (COM at l/2), I = 4.5017e-4 kg m^2.
  const double m = 0.0374, lc = 0.19, inertia = 4.5017e-4, g = 9.81;
  const double rate_per_s = std::sqrt(m * g * lc / (inertia + m * lc * lc));  // ~6.2 /s
  const double e_folding_ms = 1000.0 / rate_per_s;                            // ~161 ms
  EXPECT_LT(kAngleSampleTime_ms * 20.0, e_folding_ms);
  // PID_v1's default of 100 ms would be more than half the e-folding time.
  EXPECT_GT(100.0, e_folding_ms / 2.0);
}

TEST(Config, SonarTimingFollowsTheHcSr04Datasheet) {
  EXPECT_GE(kSonarPeriod_ms, 60u);
  EXPECT_GE(kSonarTriggerPulse_us, 10u);
  EXPECT_GE(kSonarMinDistance_cm, 2.0f);
  // The timeout must cover the burst (~0.45 ms) and the round trip at the largest
  // accepted distance, but cost no more than one angle sample when the echo is lost.
  const double round_trip_us = 2.0 * kSonarMaxDistance_cm * 1e4 / SpeedOfSound_m_per_s(kAirTemperature_C);
  EXPECT_GT(double(kSonarTimeout_us), round_trip_us + 450.0);
  EXPECT_LE(kSonarTimeout_us, kAngleSampleTime_ms * 1000u);
  EXPECT_GT(kSonarMaxDistance_cm, kTravelMax_cm);
  EXPECT_EQ(kPositionSampleTime_ms, kSonarPeriod_ms);
}

TEST(Config, EncoderAndSupervisorAreConsistent) {
  EXPECT_EQ(kEncoderPulsesPerRev, 4 * 600);                      // E6B2-CWZ6C 600 ppr, x4
  EXPECT_EQ(kEncoderCountAtPowerOn, -kEncoderPulsesPerRev / 2);  // hanging, paper Sec. III
  EXPECT_LT(kCatchWindow_pulses, kFallAngle_pulses);
  EXPECT_LT(kFallAngle_pulses, kEncoderPulsesPerRev / 4);  // gives up before horizontal
  EXPECT_LT(kTravelMin_cm, kPositionSetpoint_cm);
  EXPECT_LT(kPositionSetpoint_cm, kTravelMax_cm);
  EXPECT_EQ(kEncoderPinMaskA, 1u << 4);  // pin 2 is PE4
  EXPECT_EQ(kEncoderPinMaskB, 1u << 5);  // pin 3 is PE5
}

}  // namespace
}  // namespace fw
