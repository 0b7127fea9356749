// The cascade and its supervision: catch, fall, travel limit, lost position.
#include "src/cascade_controller.h"

#include <gtest/gtest.h>

#include "src/config.h"

namespace fw {
namespace {

ControlInputs At(uint32_t now_ms, int32_t angle, float position_cm = 10.0f, bool valid = true, bool updated = false) {
  return ControlInputs{now_ms, angle, position_cm, valid, updated, now_ms};
}

// Holds the pendulum at `angle` from t=0 until the catch hold time has passed.
CascadeController Caught(int32_t angle, float position_cm = 10.0f) {
  CascadeController c(DefaultCascadeSettings());
  const CascadeSettings s = DefaultCascadeSettings();
  EXPECT_EQ(c.Update(At(0, angle, position_cm)), ControlEvent::kNone);
  EXPECT_EQ(c.Update(At(s.catch_hold_ms, angle, position_cm)), ControlEvent::kCaught);
  return c;
}

TEST(CascadeController, DefaultsAreTableThreeExperimentalGains) {
  const CascadeSettings s = DefaultCascadeSettings();
  EXPECT_FLOAT_EQ(s.angle.gains.kp, 30.0f);
  EXPECT_FLOAT_EQ(s.angle.gains.ki, 28.6f);
  EXPECT_FLOAT_EQ(s.angle.gains.kd, 0.1f);
  EXPECT_FLOAT_EQ(s.position.gains.kp, 0.1945f);
  EXPECT_FLOAT_EQ(s.position.gains.ki, 0.0f);
  EXPECT_FLOAT_EQ(s.position.gains.kd, 0.000357f);
  EXPECT_FLOAT_EQ(s.angle.output_min, -255.0f);
  EXPECT_FLOAT_EQ(s.angle.output_max, 255.0f);
  EXPECT_EQ(s.min_pwm, 50);
  // The 3 deg the co-simulated hand brings the pendulum to must be catchable
  // (2400 pulses per 360 deg).
  EXPECT_GE(s.catch_window_pulses, 3 * 2400 / 360);
  EXPECT_GT(s.fall_angle_pulses, s.catch_window_pulses);
}

TEST(CascadeController, IdlesWithMotorOffWhileHanging) {
  CascadeController c(DefaultCascadeSettings());
  for (uint32_t t = 0; t < 2000; t += 5) {
    EXPECT_EQ(c.Update(At(t, -1200)), ControlEvent::kNone);
    EXPECT_EQ(c.motor().pwm, 0);
  }
  EXPECT_EQ(c.state(), ControlState::kWaitingForUpright);
}

TEST(CascadeController, CatchesOnlyAfterBeingHeldNearUpright) {
  const CascadeSettings s = DefaultCascadeSettings();
  CascadeController c(s);
  c.Update(At(0, 10));
  c.Update(At(s.catch_hold_ms - 1, 10));
  EXPECT_EQ(c.state(), ControlState::kWaitingForUpright);
  c.Update(At(s.catch_hold_ms, s.catch_window_pulses + 1));  // swung out: timer restarts
  c.Update(At(s.catch_hold_ms + 1, 10));
  EXPECT_EQ(c.Update(At(2 * s.catch_hold_ms, 10)), ControlEvent::kNone);
  EXPECT_EQ(c.Update(At(2 * s.catch_hold_ms + 1, 10)), ControlEvent::kCaught);
  EXPECT_EQ(c.state(), ControlState::kBalancing);
}

TEST(CascadeController, NeedsAKnownPositionToCatch) {
  const CascadeSettings s = DefaultCascadeSettings();
  CascadeController c(s);
  c.Update(At(0, 0, 10.0f, false));
  c.Update(At(s.catch_hold_ms * 3, 0, 10.0f, false));
  EXPECT_EQ(c.state(), ControlState::kWaitingForUpright);
}

TEST(CascadeController, LeaningTowardsTheSensorDrivesTowardsIt) {
  // angle +2 pulses: error -2; P = -60, I = -2 * 28.6 * 0.005 = -0.286 -> -60.286.
  CascadeController c = Caught(2);
  EXPECT_NEAR(c.output(), -60.286f, 1e-3f);
  EXPECT_EQ(c.motor().direction, -1);
  // |demand| 60 -> 50 + 59 * 205 / 254 = 97.6
  EXPECT_EQ(c.motor().pwm, 98);
}

TEST(CascadeController, AngleLoopRunsAtItsSampleTime) {
  const CascadeSettings s = DefaultCascadeSettings();
  CascadeController c = Caught(-1);
  const uint32_t t0 = s.catch_hold_ms;
  int computes = 0;
  for (uint32_t t = t0 + 1; t <= t0 + 100; ++t) {
    c.Update(At(t, -1));
    if (c.angle_computed()) ++computes;
  }
  EXPECT_EQ(computes, int(100 / s.angle.sample_time_ms));
}

TEST(CascadeController, PositionErrorLeansThePendulumTowardsTheTarget) {
  // REVERSE position loop: cart at 5 cm, target 10 cm (+x): the angle setpoint is
  // negative (top towards +x), -0.1945 * 5 = -0.9725 pulses; no derivative yet.
  CascadeController c = Caught(0, 5.0f);
  const CascadeSettings s = DefaultCascadeSettings();
  c.Update(At(s.catch_hold_ms + 1, 0, 5.0f, true, true));
  EXPECT_NEAR(c.angle_setpoint_pulses(), -0.9725f, 1e-4f);
  c.SetPositionDirection(PidDirection::kDirect);  // the paper's rig
  c.Update(At(s.catch_hold_ms + 1 + s.position.sample_time_ms, 0, 5.0f, true, true));
  EXPECT_NEAR(c.angle_setpoint_pulses(), 0.9725f, 1e-4f);
}

TEST(CascadeController, GivesUpBeyondTheFallAngle) {
  const CascadeSettings s = DefaultCascadeSettings();
  CascadeController c = Caught(5);
  EXPECT_NE(c.motor().pwm, 0);
  EXPECT_EQ(c.Update(At(s.catch_hold_ms + 10, s.fall_angle_pulses)), ControlEvent::kNone);
  EXPECT_EQ(c.Update(At(s.catch_hold_ms + 20, -s.fall_angle_pulses - 1)), ControlEvent::kFell);
  EXPECT_EQ(c.motor().pwm, 0);
  EXPECT_EQ(c.motor().direction, 0);
  EXPECT_EQ(c.state(), ControlState::kWaitingForUpright);
}

TEST(CascadeController, NeverDrivesFurtherPastATravelLimit) {
  const CascadeSettings s = DefaultCascadeSettings();
  // Negative angle (top towards +x) demands +x; at the far limit that is refused.
  CascadeController c = Caught(-5, s.travel_max_cm + 1.0f);
  EXPECT_EQ(c.motor().pwm, 0);
  EXPECT_TRUE(c.travel_limited());
  // ...but driving back towards the track is allowed.
  c.Update(At(s.catch_hold_ms + 10, 5, s.travel_max_cm + 1.0f));
  EXPECT_EQ(c.motor().direction, -1);
  EXPECT_FALSE(c.travel_limited());
  CascadeController near = Caught(5, s.travel_min_cm - 0.5f);
  EXPECT_EQ(near.motor().pwm, 0);
  EXPECT_TRUE(near.travel_limited());
}

TEST(CascadeController, StopsWhenThePositionIsLost) {
  const CascadeSettings s = DefaultCascadeSettings();
  CascadeController c = Caught(3);
  EXPECT_EQ(c.Update(At(s.catch_hold_ms + 5, 3, 10.0f, false)), ControlEvent::kPositionLost);
  EXPECT_EQ(c.motor().pwm, 0);
}

TEST(CascadeController, DisableStopsAndEnableWaitsForUprightAgain) {
  const CascadeSettings s = DefaultCascadeSettings();
  CascadeController c = Caught(4);
  c.Disable();
  EXPECT_EQ(c.state(), ControlState::kDisabled);
  EXPECT_EQ(c.motor().pwm, 0);
  c.Update(At(1000, 0));
  c.Update(At(5000, 0));
  EXPECT_EQ(c.state(), ControlState::kDisabled);
  c.Enable();
  EXPECT_EQ(c.state(), ControlState::kWaitingForUpright);
  c.Update(At(6000, 0));
  EXPECT_EQ(c.Update(At(6000 + s.catch_hold_ms, 0)), ControlEvent::kCaught);
  // Restart is bumpless: the integral from the first run is gone.
  EXPECT_FLOAT_EQ(c.angle_pid().integral(), 0.0f);
}

TEST(CascadeController, SetpointMustLieWithinTheTravel) {
  const CascadeSettings s = DefaultCascadeSettings();
  CascadeController c(s);
  EXPECT_TRUE(c.SetPositionSetpoint(20.0f));
  EXPECT_FLOAT_EQ(c.position_setpoint_cm(), 20.0f);
  EXPECT_FALSE(c.SetPositionSetpoint(s.travel_max_cm + 0.1f));
  EXPECT_FALSE(c.SetPositionSetpoint(s.travel_min_cm - 0.1f));
  EXPECT_FLOAT_EQ(c.position_setpoint_cm(), 20.0f);
}

}  // namespace
}  // namespace fw
