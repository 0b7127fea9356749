#include "plant/l298n.h"

#include <gtest/gtest.h>

#include <cmath>

#include "plant/plant.h"

namespace {

using plant::BridgeMode;
using plant::BridgePins;

TEST(L298n, TruthTable) {
  EXPECT_EQ(plant::Decode({true, true, false}), BridgeMode::kForward);
  EXPECT_EQ(plant::Decode({true, false, true}), BridgeMode::kReverse);
  EXPECT_EQ(plant::Decode({true, true, true}), BridgeMode::kBrake);
  EXPECT_EQ(plant::Decode({true, false, false}), BridgeMode::kBrake);
  for (bool in1 : {false, true}) {
    for (bool in2 : {false, true}) EXPECT_EQ(plant::Decode({false, in1, in2}), BridgeMode::kCoast);
  }
}

TEST(L298n, DropIsAboutTwoVoltsAtOneAmpWithinTheDatasheetMaximum) {
  const plant::BridgeParams b;
  EXPECT_NEAR(plant::BridgeDrop_v(b, 1.0), 2.0, 0.1);  // DESIGN.md: ~2 V at 1 A
  EXPECT_LT(plant::BridgeDrop_v(b, 1.0), 3.2);         // L298 datasheet: total drop max at 1 A
  EXPECT_LT(plant::BridgeDrop_v(b, 2.0), 4.9);         // ... and at 2 A
  EXPECT_DOUBLE_EQ(plant::BridgeDrop_v(b, -1.0), -plant::BridgeDrop_v(b, 1.0));
  EXPECT_EQ(plant::BridgeDrop_v(b, 0.0), 0.0);
}

TEST(L298n, CoastClampsWhileCurrentFlowsAndFloatsAtTheBackEmfAfterwards) {
  const plant::BridgeParams b;
  const double clamp = b.supply_voltage_v + 2 * b.diode_forward_v;
  EXPECT_EQ(plant::CoastTerminalVoltage_v(b, 0.5, 3.0), -clamp);
  EXPECT_EQ(plant::CoastTerminalVoltage_v(b, -0.5, 3.0), clamp);
  EXPECT_EQ(plant::CoastTerminalVoltage_v(b, 0.0, 3.0), 3.0);
  EXPECT_EQ(plant::CoastTerminalVoltage_v(b, 0.0, 20.0), clamp);
}

plant::PlantParams LightPendulumLongRail() {
  plant::PlantParams params = plant::Table1();
  params.cart_pendulum.pole_mass_kg = 1e-6;
  params.cart_pendulum.pole_inertia_com_kg_m2 = 1e-9;
  params.track.min_cart_pos_m = -3.0;
  params.track.max_cart_pos_m = 3.0;
  return params;
}

TEST(L298n, CoastCurrentFallsToZeroAndStaysThere) {
  plant::Plant p(LightPendulumLongRail());
  for (int i = 0; i < 20000; ++i) p.Advance(10e-6, plant::AverageBridge{1.0, true, false});
  ASSERT_GT(p.state().motor_current_a, 0.05);
  // Freewheel into the supply: di/dt ~ -(14 V + emf)/L, i.e. well under 100 us.
  for (int i = 0; i < 10; ++i) p.Advance(10e-6, plant::AverageBridge{0.0, true, false});
  EXPECT_EQ(p.state().motor_current_a, 0.0);
  const double v = p.state().cart_vel_m_per_s;
  for (int i = 0; i < 1000; ++i) {
    p.Advance(10e-6, plant::AverageBridge{0.0, true, false});
    ASSERT_EQ(p.state().motor_current_a, 0.0);
  }
  // With no current the cart only loses speed to motor friction: slowly.
  EXPECT_GT(p.state().cart_vel_m_per_s, 0.9 * v);
}

TEST(L298n, BrakeStopsTheCartFasterThanCoast) {
  double speed_lost[2] = {};
  for (int brake = 0; brake < 2; ++brake) {
    plant::Plant p(LightPendulumLongRail());
    for (int i = 0; i < 20000; ++i) p.Advance(10e-6, plant::AverageBridge{1.0, true, false});
    const double v0 = p.state().cart_vel_m_per_s;
    const plant::ActuatorInput stop = brake ? plant::ActuatorInput{plant::AverageBridge{1.0, true, true}}
                                            : plant::ActuatorInput{plant::AverageBridge{0.0, true, true}};
    for (int i = 0; i < 5000; ++i) p.Advance(10e-6, stop);  // 50 ms
    speed_lost[brake] = v0 - p.state().cart_vel_m_per_s;
  }
  // Coast loses speed only to friction (time constant ~0.3 s); the shorted
  // motor brakes through R + bridge (~30 ms).
  EXPECT_GT(speed_lost[0], 0.0);
  EXPECT_GT(speed_lost[1], 4.0 * speed_lost[0]);
}

TEST(L298n, SteadyPinSequenceEqualsFullDutyAverage) {
  plant::Plant a(LightPendulumLongRail()), b(LightPendulumLongRail());
  for (int i = 0; i < 1000; ++i) {
    a.Advance(10e-6, plant::AverageBridge{1.0, true, false});
    b.Advance(10e-6, plant::PinSequence(BridgePins{true, true, false}));
  }
  EXPECT_EQ(a.state_vector(), b.state_vector());
}

TEST(L298n, PinChangeMidStepEqualsTwoHalfSteps) {
  plant::Plant whole(LightPendulumLongRail()), halves(LightPendulumLongRail());
  for (int i = 0; i < 200; ++i) {
    plant::PinSequence seq(BridgePins{true, true, false});
    seq.Add(5e-6, BridgePins{false, true, false});
    whole.Advance(10e-6, seq);
    halves.Advance(5e-6, plant::PinSequence(BridgePins{true, true, false}));
    halves.Advance(5e-6, plant::PinSequence(BridgePins{false, true, false}));
  }
  EXPECT_LT((whole.state_vector() - halves.state_vector()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(L298n, EnaPwmAtLightLoadRunsFasterThanTheDutyTimesSupplyAverage) {
  // 490 Hz ENA PWM at 50 %: the off-time is coast (fast decay), the current dies
  // out and the motor floats instead of braking, so at light load the speed
  // climbs well above the averaged model's, though not to full speed.
  plant::Plant pwm(LightPendulumLongRail()), averaged(LightPendulumLongRail()), full(LightPendulumLongRail());
  const int period_steps = 204;  // 2.04 ms, 490 Hz at 10 us steps
  for (int i = 0; i < 100 * period_steps; ++i) {
    const bool on = (i % period_steps) < period_steps / 2;
    pwm.Advance(10e-6, plant::PinSequence(BridgePins{on, true, false}));
    averaged.Advance(10e-6, plant::AverageBridge{0.5, true, false});
    full.Advance(10e-6, plant::PinSequence(BridgePins{true, true, false}));
  }
  EXPECT_GT(pwm.state().cart_vel_m_per_s, 1.3 * averaged.state().cart_vel_m_per_s);
  EXPECT_LT(pwm.state().cart_vel_m_per_s, 0.9 * full.state().cart_vel_m_per_s);
  // The averaged model at 50 % is close to half the full-drive speed.
  EXPECT_NEAR(averaged.state().cart_vel_m_per_s / full.state().cart_vel_m_per_s, 0.5, 0.05);
}

// The plant takes whole PWM phases in a few long sub-steps (up to 1 ms):
// the freewheel current after each on-phase must still die at its zero
// crossing, not at the end of a sub-step, and the RK4 stages must not see
// the diodes' clamp flip on the way (Drive::freewheel_sign).
TEST(L298n, LongSubStepsThroughPwmPhasesMatchAFineReference) {
  plant::PlantParams fine_params = LightPendulumLongRail();
  fine_params.integrator.max_substep_s = 1e-6;
  plant::Plant coarse(LightPendulumLongRail()), fine(fine_params);
  for (int period = 0; period < 400; ++period) {  // 1 kHz, 30 % on, 0.4 s
    coarse.Advance(300e-6, plant::AverageBridge{1.0, true, false});
    coarse.Advance(700e-6, plant::AverageBridge{0.0, true, false});
    for (int q = 0; q < 100; ++q) fine.Advance(10e-6, plant::AverageBridge{q < 30 ? 1.0 : 0.0, true, false});
    ASSERT_EQ(coarse.state().motor_current_a, 0.0) << "period " << period << ": the current outlived the coast";
  }
  ASSERT_GT(fine.state().cart_vel_m_per_s, 0.1);
  EXPECT_NEAR(coarse.state().cart_vel_m_per_s, fine.state().cart_vel_m_per_s, 2e-3 * fine.state().cart_vel_m_per_s);
  EXPECT_NEAR(coarse.state().cart_pos_m, fine.state().cart_pos_m, 2e-3 * fine.state().cart_pos_m);
}

}  // namespace
