#include "plant/plant.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "allocation_counter.h"
#include "plant/encoder.h"
#include "quantum.h"

namespace {

TEST(Plant, AdvanceStateAtAndEncoderEdgesAllocateNothing) {
  plant::State start = plant::HangingAtRest(0.1);
  start.theta_dot_rad_per_s = 3.0;
  plant::Plant p(plant::Table1(), start);
  plant::Encoder enc(plant::EncoderParams{});
  plant::EncoderEdges edges;
  plant::PinSequence pwm(plant::BridgePins{true, true, false});
  pwm.Add(4e-6, plant::BridgePins{false, true, false});
  const plant::ActuatorInput inputs[] = {plant::AverageBridge{0.4, true, false}, pwm, plant::IdealForce{3.0}};
  p.Advance(kQuantum_s, inputs[0]);  // warm-up
  const std::size_t before = plant_test::AllocationCount();
  double sink = 0;
  for (int i = 0; i < 3000; ++i) {
    p.Advance(kQuantum_s, inputs[i % 3]);
    enc.CountChangesInStep(p.last_step(), edges);
    sink += p.StateAt(3e-6).theta_rad + double(edges.size);
  }
  EXPECT_EQ(plant_test::AllocationCount() - before, 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(Plant, ForceOnTheCartChangesMomentumByItsImpulse) {
  plant::Plant p(plant::Table1(), plant::HangingAtRest(0.0));
  p.SetDisturbance({1.0, 0.0, plant::PendulumForcePoint::kTip});
  for (int i = 0; i < 20000; ++i) p.Advance(kQuantum_s, plant::IdealForce{0.0});  // 0.2 s
  const auto& cp = p.params().cart_pendulum;
  const plant::State s = p.state();
  const double momentum = (cp.cart_mass_kg + cp.pole_mass_kg) * s.cart_vel_m_per_s -
                          cp.pole_mass_kg * cp.pivot_to_com_m * std::cos(s.theta_rad) * s.theta_dot_rad_per_s;
  EXPECT_NEAR(momentum, 1.0 * 0.2, 1e-9);
}

TEST(Plant, PushingTheTipTowardPlusXTiltsThePendulumTheOtherWayToPushingTheCart) {
  // Upright at rest: a +x push at the tip turns the pendulum toward +x (theta
  // decreasing); a +x push on the cart makes theta increase.
  plant::Plant tip(plant::Table1(), plant::NearUpright(0.0)), cart(plant::Table1(), plant::NearUpright(0.0));
  tip.SetDisturbance({0.0, 1.0, plant::PendulumForcePoint::kTip});
  cart.SetDisturbance({1.0, 0.0, plant::PendulumForcePoint::kTip});
  for (int i = 0; i < 1000; ++i) {
    tip.Advance(kQuantum_s, plant::IdealForce{0.0});
    cart.Advance(kQuantum_s, plant::IdealForce{0.0});
  }
  EXPECT_LT(tip.state().theta_rad, 0.0);
  EXPECT_GT(cart.state().theta_rad, 0.0);
}

TEST(Plant, ForceAtTheComTurnsThePendulumLessThanAtTheTip) {
  plant::Plant tip(plant::Table1(), plant::NearUpright(0.0)), com(plant::Table1(), plant::NearUpright(0.0));
  tip.SetDisturbance({0.0, 1.0, plant::PendulumForcePoint::kTip});
  com.SetDisturbance({0.0, 1.0, plant::PendulumForcePoint::kCom});
  for (int i = 0; i < 1000; ++i) {
    tip.Advance(kQuantum_s, plant::IdealForce{0.0});
    com.Advance(kQuantum_s, plant::IdealForce{0.0});
  }
  EXPECT_LT(std::abs(com.state().theta_rad), 0.6 * std::abs(tip.state().theta_rad));
}

TEST(Plant, HandHoldsThePendulumNearUprightAndReleaseLetsItFall) {
  plant::Plant p(plant::Table1(), plant::NearUpright(0.02));
  p.Grab(0.05);
  for (int i = 0; i < 100000; ++i) p.Advance(kQuantum_s, plant::IdealForce{0.0});  // 1 s
  EXPECT_NEAR(p.state().theta_rad, 0.05, 1e-3);
  EXPECT_NEAR(p.state().theta_dot_rad_per_s, 0.0, 1e-3);
  p.Release();
  EXPECT_FALSE(p.holding());
  for (int i = 0; i < 100000; ++i) p.Advance(kQuantum_s, plant::IdealForce{0.0});
  EXPECT_GT(p.state().theta_rad, 1.0);  // fell, toward the side it leaned to
}

TEST(Plant, LongerSubStepsAgreeWithTheDefault) {
  // Model-in-the-loop use: 0.2 ms steps as in the reproduction notes' check.
  plant::PlantParams coarse_params = plant::Table1();
  coarse_params.integrator.max_substep_s = 2e-4;
  plant::State start = plant::NearUpright(0.1);
  plant::Plant fine(plant::Table1(), start), coarse(coarse_params, start);
  for (int i = 0; i < 2500; ++i) {  // 0.5 s
    coarse.Advance(2e-4, plant::IdealForce{1.0});
    for (int k = 0; k < 20; ++k) fine.Advance(kQuantum_s, plant::IdealForce{1.0});
  }
  EXPECT_LT((fine.state_vector() - coarse.state_vector()).head<4>().cwiseAbs().maxCoeff(), 1e-6);
}

TEST(Plant, QuasiStaticCurrentAgreesWithTheDynamicOneOnTheMechanics) {
  plant::PlantParams qs_params = plant::Table1();
  qs_params.integrator.electrical = plant::ElectricalModel::kQuasiStatic;
  plant::Plant dynamic(plant::Table1(), plant::HangingAtRest(0.0)), quasi(qs_params, plant::HangingAtRest(0.0));
  EXPECT_TRUE(quasi.quasi_static_current());
  for (int i = 0; i < 30000; ++i) {  // 0.3 s full forward
    dynamic.Advance(kQuantum_s, plant::AverageBridge{1.0, true, false});
    quasi.Advance(kQuantum_s, plant::AverageBridge{1.0, true, false});
  }
  EXPECT_NEAR(quasi.state().cart_vel_m_per_s / dynamic.state().cart_vel_m_per_s, 1.0, 5e-3);
  EXPECT_NEAR(quasi.state().motor_current_a / dynamic.state().motor_current_a, 1.0, 2e-2);
}

TEST(Plant, TinyInductanceStaysStableAtTheTenMicrosecondStep) {
  plant::PlantParams params = plant::Table1();
  params.motor.inductance_h = 1e-7;  // L/R ~ 4 ns
  plant::Plant p(params, plant::HangingAtRest(0.0));
  EXPECT_TRUE(p.quasi_static_current());
  for (int i = 0; i < 10000; ++i) p.Advance(kQuantum_s, plant::AverageBridge{1.0, true, false});
  EXPECT_TRUE(std::isfinite(p.state().motor_current_a));
  EXPECT_GT(p.state().motor_current_a, 0.0);
  EXPECT_LT(p.state().motor_current_a, 2.0);  // below stall
}

TEST(Plant, ShortInductanceSubStepsInsteadOfGoingUnstable) {
  plant::PlantParams params = plant::Table1();
  params.motor.inductance_h = 2e-4;  // L/R_max ~ 7 us: dynamic with shorter sub-steps
  plant::Plant p(params, plant::HangingAtRest(0.0));
  EXPECT_FALSE(p.quasi_static_current());
  // Half the knee's L / (V_knee / I_knee): 5 us.
  EXPECT_LE(p.substep_s(), 5e-6 * (1.0 + 1e-12));
  for (int i = 0; i < 10000; ++i) p.Advance(kQuantum_s, plant::AverageBridge{1.0, true, false});
  EXPECT_TRUE(std::isfinite(p.state().motor_current_a));
  EXPECT_LT(p.state().motor_current_a, 2.0);
}

// A held drive at amperes, in advances as long as the engine's plans: the
// sub-steps reach lambda h = 3.4 with the default motor (the 1 ms cap) and
// 5.4 with a tenth of its inductance (whose plans are 160 us). The
// exponential integrator must settle the current where 10 us steps do
// (Lawson's RK4, used before it, had the current 0.2 % and 11 % high).
// A 500 kg cart keeps the motor near stall for the whole 0.4 s.
TEST(Plant, HeldDriveSettlesAtTheRightCurrentInLongSubSteps) {
  for (const double inductance_h : {2e-3, 2e-4}) {
    plant::PlantParams params = plant::Table1();
    params.motor.inductance_h = inductance_h;
    params.cart_pendulum.cart_mass_kg = 500.0;
    plant::PlantParams fine_params = params;
    fine_params.integrator.max_substep_s = kQuantum_s;
    plant::Plant coarse(params, plant::HangingAtRest(0.0));
    plant::Plant fine(fine_params, plant::HangingAtRest(0.0));
    // As long as the engine plans: up to 128 quanta, 32 sub-steps at the knee.
    const int quanta = std::min(128, int(32.0 * coarse.substep_s() / kQuantum_s));
    const plant::AverageBridge drive{1.0, true, false};
    for (int k = 0; k < 40'000 / quanta; ++k) {
      coarse.Advance(quanta * kQuantum_s, drive);
      for (int j = 0; j < quanta; ++j) fine.Advance(kQuantum_s, drive);
    }
    const plant::StepTrace& last = coarse.last_step();
    const double last_piece_s = last[last.size() - 1].t1_s - last[last.size() - 1].t0_s;
    EXPECT_GT(last_piece_s * params.motor.resistance_ohm / inductance_h, 1.0) << "long sub-steps, L = " << inductance_h;
    ASSERT_GT(fine.state().motor_current_a, 1.0) << "near stall";
    EXPECT_NEAR(coarse.state().motor_current_a, fine.state().motor_current_a, 1e-4 * fine.state().motor_current_a)
        << "L = " << inductance_h;
    EXPECT_NEAR(coarse.state().cart_vel_m_per_s, fine.state().cart_vel_m_per_s, 1e-4 * fine.state().cart_vel_m_per_s)
        << "L = " << inductance_h;
  }
}

TEST(Plant, SameInputsGiveBitIdenticalRuns) {
  plant::Plant a(plant::Table1(), plant::NearUpright(0.01)), b(plant::Table1(), plant::NearUpright(0.01));
  for (int i = 0; i < 5000; ++i) {
    const plant::ActuatorInput in = plant::AverageBridge{0.5 + 0.5 * std::sin(i * 1e-3), i % 2 == 0, i % 2 == 1};
    a.Advance(kQuantum_s, in);
    b.Advance(kQuantum_s, in);
  }
  EXPECT_EQ(a.state_vector(), b.state_vector());
}

TEST(Plant, IdealForceSaturatesAtTwelveNewtons) {
  plant::Plant big(plant::Table1(), plant::HangingAtRest(0.0)), limit(plant::Table1(), plant::HangingAtRest(0.0));
  big.Advance(5e-4, plant::IdealForce{100.0});
  limit.Advance(5e-4, plant::IdealForce{12.0});
  EXPECT_EQ(big.state_vector(), limit.state_vector());
  EXPECT_EQ(big.actuator_force_n(), 12.0);
}

TEST(Plant, BadStepOrPinTimesThrow) {
  plant::Plant p(plant::Table1());
  EXPECT_THROW(p.Advance(0.0, plant::IdealForce{0.0}), std::invalid_argument);
  plant::PinSequence late(plant::BridgePins{});
  late.Add(20e-6, plant::BridgePins{true, true, false});
  EXPECT_THROW(p.Advance(kQuantum_s, late), std::invalid_argument);
}

}  // namespace
