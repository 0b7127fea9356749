// Plant::Continue and Plant::RewindTo: what the engine's plan-ahead rests on.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "plant/plant.h"

namespace {

// Table I with the rig's friction: every term of the model acts.
plant::PlantParams Rig() {
  plant::PlantParams p = plant::Table1();
  p.friction = plant::RigFriction();
  return p;
}

plant::State NearUprightFalling() {
  plant::State s = plant::HangingAtRest(0.05);
  s.theta_rad = 0.3;  // near upright, falling: every state component moves
  s.theta_dot_rad_per_s = 1.5;
  s.cart_vel_m_per_s = -0.2;
  return s;
}

double Gap(const plant::State& a, const plant::State& b) {
  return std::max({std::abs(a.cart_pos_m - b.cart_pos_m), std::abs(a.cart_vel_m_per_s - b.cart_vel_m_per_s),
                   std::abs(a.theta_rad - b.theta_rad), std::abs(a.theta_dot_rad_per_s - b.theta_dot_rad_per_s),
                   std::abs(a.motor_current_a - b.motor_current_a) * 1e-3});
}

TEST(PlantRewind, RewindingIsIntegratingOnlyThatFar) {
  const plant::AverageBridge drive{0.6, true, false};
  plant::Plant planned(Rig(), NearUprightFalling());
  planned.Advance(1e-3, drive);
  const plant::StepTrace before = planned.last_step();
  std::size_t i = 0;
  while (before[i].t1_s <= 0.37e-3) ++i;
  ASSERT_GT(i, 0u);
  ASSERT_LT(before[i].t0_s, 0.37e-3);
  planned.RewindTo(0.37e-3);
  EXPECT_NEAR(planned.last_step().duration_s(), 0.37e-3, 1e-15);
  EXPECT_EQ(planned.last_step().size(), i + 1);
  // The piece holding 0.37 ms, taken again from its start: the same RK4 step.
  plant::Plant direct(Rig(), plant::FromVector(before[i].y0));
  direct.Advance(0.37e-3 - before[i].t0_s, drive);
  EXPECT_LT(Gap(planned.state(), direct.state()), 1e-12);
  EXPECT_NEAR(planned.actuator_force_n(), direct.actuator_force_n(), 1e-9);
  // And the physics: against a 1 us reference. The pieces here are 50 us
  // through the knee, then one of 900 us (rewound to 270 us) while the
  // current rises at L/R = 256 us: the current's response is exact for a
  // held drive, the mechanical states take it in by RK4's quadrature
  // (measured: 1.0e-5 rad/s, 2.7e-6 m/s, 0.02 % of the current).
  plant::PlantParams fine_params = Rig();
  fine_params.integrator.max_substep_s = 1e-6;
  plant::Plant fine(fine_params, NearUprightFalling());
  for (int k = 0; k < 37; ++k) fine.Advance(10e-6, drive);
  EXPECT_LT(Gap(planned.state(), fine.state()), 2e-5);
  EXPECT_NEAR(planned.state().motor_current_a, fine.state().motor_current_a,
              2e-3 * std::abs(fine.state().motor_current_a));
}

TEST(PlantRewind, ContinueKeepsTheStepAndSwitchesTheInput) {
  plant::Plant joined(Rig(), NearUprightFalling());
  joined.Advance(10e-6, plant::AverageBridge{0.3, true, false});
  joined.Continue(150e-6, plant::AverageBridge{1.0, false, true});
  plant::Plant apart(Rig(), NearUprightFalling());
  apart.Advance(10e-6, plant::AverageBridge{0.3, true, false});
  const plant::State middle = apart.state();
  apart.Advance(150e-6, plant::AverageBridge{1.0, false, true});
  EXPECT_NEAR(joined.last_step().duration_s(), 160e-6, 1e-15);
  EXPECT_LT(Gap(joined.state(), apart.state()), 1e-12);
  EXPECT_LT(Gap(joined.StateAt(10e-6), middle), 1e-12);
  // Rewinding into the second input's part integrates it with that input
  // (a reverse drive there: the rewound current is below the first part's end).
  joined.RewindTo(60e-6);
  plant::Plant again(Rig(), NearUprightFalling());
  again.Advance(10e-6, plant::AverageBridge{0.3, true, false});
  again.Advance(50e-6, plant::AverageBridge{1.0, false, true});
  EXPECT_LT(Gap(joined.state(), again.state()), 1e-5);
  EXPECT_LT(joined.state().motor_current_a, middle.motor_current_a - 0.1);
}

TEST(PlantRewind, EventsAfterTheRewindAreForgotten) {
  plant::State fast = plant::HangingAtRest(0.0);
  fast.cart_pos_m = Rig().track.max_cart_pos_m - 1e-3;
  fast.cart_vel_m_per_s = 1.0;  // hits the stop after 1 ms
  plant::Plant p(Rig(), fast);
  p.Advance(2e-3, plant::AverageBridge{0.0, false, false});
  ASSERT_FALSE(p.end_stop_events().empty());
  const double hit_s = p.end_stop_events()[0].t_s;
  // The swinging pendulum may pull the cart off the stop and back again.
  ASSERT_TRUE(p.end_stop_events().size() == 1 || p.end_stop_events()[1].t_s > hit_s + 0.2e-3);
  p.RewindTo(hit_s + 0.2e-3);
  EXPECT_EQ(p.end_stop_events().size(), 1u) << "the hit before the rewind point stays, later ones go";
  p.RewindTo(hit_s - 0.2e-3);
  EXPECT_TRUE(p.end_stop_events().empty());
  EXPECT_LT(p.state().cart_pos_m, Rig().track.max_cart_pos_m);
  EXPECT_GT(p.state().cart_vel_m_per_s, 0.9) << "before the hit the cart still moves toward the stop";
}

TEST(PlantRewind, OutsideTheStepIsAnError) {
  plant::Plant p(Rig(), NearUprightFalling());
  p.Advance(1e-3, plant::AverageBridge{0.5, true, false});
  EXPECT_THROW(p.RewindTo(1.1e-3), std::out_of_range);
  EXPECT_THROW(p.RewindTo(-1e-6), std::out_of_range);
  EXPECT_NO_THROW(p.RewindTo(1e-3));  // the end: nothing to do
}

}  // namespace
