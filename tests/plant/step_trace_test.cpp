#include "plant/step_trace.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "plant/plant.h"

namespace {

plant::State SwingingFromHanging() {
  plant::State s = plant::HangingAtRest(0.1);
  s.theta_rad += 1.5;
  s.theta_dot_rad_per_s = 2.0;
  s.cart_vel_m_per_s = 0.05;
  return s;
}

TEST(StepTrace, EndsAreTheStepsStartAndEndStates) {
  plant::Plant p(plant::Table1(), SwingingFromHanging());
  const plant::StateVector before = p.state_vector();
  p.Advance(10e-6, plant::AverageBridge{0.7, true, false});
  EXPECT_EQ(p.last_step().start(), before);
  EXPECT_EQ(p.last_step().VectorAt(0.0), before);
  EXPECT_EQ(p.last_step().VectorAt(10e-6), p.state_vector());
  EXPECT_DOUBLE_EQ(p.last_step().duration_s(), 10e-6);
}

TEST(StepTrace, InterpolationInsideAStepMatchesAFineReference) {
  // After 2 ms of drive (the current past the bridge-drop knee), one 100 us step
  // (10 pieces) interpolated at 37 us vs. a run with 1 us sub-steps to 37 us.
  const plant::ActuatorInput drive = plant::AverageBridge{1.0, false, true};
  plant::Plant warm(plant::Table1(), SwingingFromHanging());
  for (int i = 0; i < 200; ++i) warm.Advance(10e-6, drive);
  plant::PlantParams fine_params = plant::Table1();
  fine_params.integrator.max_substep_s = 1e-6;
  plant::PlantParams coarse_params = plant::Table1();
  coarse_params.integrator.max_substep_s = 10e-6;
  plant::Plant coarse(coarse_params, warm.state());
  plant::Plant fine(fine_params, warm.state());
  coarse.Advance(100e-6, drive);
  fine.Advance(37e-6, drive);
  const plant::StateVector diff = coarse.last_step().VectorAt(37e-6) - fine.state_vector();
  EXPECT_LT(std::abs(diff[0]), 1e-12);  // m
  EXPECT_LT(std::abs(diff[1]), 1e-10);  // m/s
  EXPECT_LT(std::abs(diff[2]), 1e-12);  // rad
  EXPECT_LT(std::abs(diff[3]), 1e-10);  // rad/s
  EXPECT_LT(std::abs(diff[4]), 1e-8);   // A
  // ... and linear interpolation between the knots would be far worse.
  const plant::StateVector linear =
      0.3 * coarse.last_step().VectorAt(30e-6) + 0.7 * coarse.last_step().VectorAt(40e-6) - fine.state_vector();
  EXPECT_GT(std::abs(linear[1]), 100 * std::abs(diff[1]));
}

TEST(StepTrace, OutsideTheStepThrows) {
  plant::Plant p(plant::Table1(), SwingingFromHanging());
  p.Advance(10e-6, plant::IdealForce{0.0});
  EXPECT_THROW(p.StateAt(11e-6), std::out_of_range);
  EXPECT_THROW(p.StateAt(-1e-6), std::out_of_range);
}

TEST(StepTrace, TooManySubStepsThrowsInsteadOfAllocating) {
  plant::Plant p(plant::Table1(), SwingingFromHanging());
  EXPECT_THROW(p.Advance(1.0, plant::IdealForce{0.0}), std::length_error);
}

}  // namespace
