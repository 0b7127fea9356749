// Plant::SetParams: the model changes, the run's data (state, contact,
// integrals, hand, disturbance) does not.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "plant/plant.h"
#include "quantum.h"

namespace {

void AdvanceFor(plant::Plant& p, double duration_s, const plant::ActuatorInput& input) {
  for (double t = 0.0; t < duration_s - kQuantum_s / 2; t += kQuantum_s) p.Advance(kQuantum_s, input);
}

void ExpectSameState(const plant::State& a, const plant::State& b) {
  EXPECT_EQ(a.cart_pos_m, b.cart_pos_m);
  EXPECT_EQ(a.cart_vel_m_per_s, b.cart_vel_m_per_s);
  EXPECT_EQ(a.theta_rad, b.theta_rad);
  EXPECT_EQ(a.theta_dot_rad_per_s, b.theta_dot_rad_per_s);
  EXPECT_EQ(a.motor_current_a, b.motor_current_a);
}

// Setting the parameters a plant already has changes nothing it does next:
// nothing the run had gathered (the hand's hold, a push, the integrals) is lost.
TEST(PlantSetParams, TheSameParametersContinueTheRunBitForBit) {
  const plant::AverageBridge drive{0.6, true, false};
  plant::Plant kept(plant::Table1(), plant::NearUpright(0.05)), reset(plant::Table1(), plant::NearUpright(0.05));
  for (plant::Plant* p : {&kept, &reset}) {
    p->Grab(0.1);
    p->SetDisturbance({0.3, 0.2, plant::PendulumForcePoint::kCom});
    AdvanceFor(*p, 0.05, drive);
  }
  reset.SetParams(plant::Table1());
  EXPECT_TRUE(reset.holding());
  EXPECT_EQ(reset.disturbance().cart_force_n, 0.3);
  EXPECT_EQ(reset.integral().force_n_s, kept.integral().force_n_s);
  AdvanceFor(kept, 0.05, drive);
  AdvanceFor(reset, 0.05, drive);
  ExpectSameState(kept.state(), reset.state());
  EXPECT_EQ(kept.integral().force_n_s, reset.integral().force_n_s);
  EXPECT_EQ(kept.integral().duty_s, reset.integral().duty_s);
}

// A heavier cart from the set on: the push changes the momentum the new
// masses carry by its impulse (the momentum with the old masses it does not).
double Momentum(const plant::CartPendulumParams& cp, const plant::State& s) {
  return (cp.cart_mass_kg + cp.pole_mass_kg) * s.cart_vel_m_per_s -
         cp.pole_mass_kg * cp.pivot_to_com_m * std::cos(s.theta_rad) * s.theta_dot_rad_per_s;
}

TEST(PlantSetParams, ANewCartMassTakesEffectFromTheSetOn) {
  plant::PlantParams heavy = plant::Table1();
  heavy.cart_pendulum.cart_mass_kg *= 3.0;
  plant::Plant p(plant::Table1(), plant::HangingAtRest(0.0));
  p.SetDisturbance({1.0, 0.0, plant::PendulumForcePoint::kTip});
  AdvanceFor(p, 0.1, plant::IdealForce{0.0});
  const plant::State at_set = p.state();
  p.SetParams(heavy);
  EXPECT_EQ(p.params().cart_pendulum.cart_mass_kg, heavy.cart_pendulum.cart_mass_kg);
  ExpectSameState(p.state(), at_set);
  AdvanceFor(p, 0.1, plant::IdealForce{0.0});
  EXPECT_NEAR(Momentum(heavy.cart_pendulum, p.state()) - Momentum(heavy.cart_pendulum, at_set), 0.1, 1e-9);
  const auto& light = plant::Table1().cart_pendulum;
  EXPECT_GT(std::abs(Momentum(light, p.state()) - Momentum(light, at_set) - 0.1), 0.02);
}

TEST(PlantSetParams, ACartRestingAgainstAStopStaysInContact) {
  plant::Plant p(plant::Table1(), plant::HangingAtRest(0.0));
  AdvanceFor(p, 2.0, plant::IdealForce{4.0});  // pushed into the far stop, then held there
  ASSERT_EQ(p.contact(), plant::EndStop::kMax);
  plant::PlantParams weaker = plant::Table1();
  weaker.bridge.supply_voltage_v = 6.0;
  p.SetParams(weaker);
  EXPECT_EQ(p.contact(), plant::EndStop::kMax);
  AdvanceFor(p, 0.1, plant::IdealForce{4.0});
  EXPECT_EQ(p.contact(), plant::EndStop::kMax);
  EXPECT_EQ(p.state().cart_pos_m, weaker.track.max_cart_pos_m);
  EXPECT_EQ(p.end_stop_events().size(), 0u);  // no second impact
}

TEST(PlantSetParams, BadParametersThrowAndLeaveThePlantAsItWas) {
  plant::Plant p(plant::Table1(), plant::NearUpright(0.02));
  AdvanceFor(p, 0.01, plant::IdealForce{1.0});
  const plant::State before = p.state();
  plant::PlantParams bad = plant::Table1();
  bad.cart_pendulum.cart_mass_kg = -1.0;
  EXPECT_THROW(p.SetParams(bad), std::invalid_argument);
  EXPECT_EQ(p.params().cart_pendulum.cart_mass_kg, plant::Table1().cart_pendulum.cart_mass_kg);
  ExpectSameState(p.state(), before);
  EXPECT_EQ(p.last_step().duration_s(), kQuantum_s);  // the step it had is still there
}

}  // namespace
