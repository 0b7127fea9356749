// The engine plans the plant ahead, to the quantum in which it expects the
// next bridge pin edge, and cuts the plan at the end of any quantum in which
// a pin changed before it (engine.h). Driving the motor open loop with a
// fixed PWM, hardware and bit-banged, the cart must move as it does when the
// engine wakes every quantum.
#include <gtest/gtest.h>

#include <cmath>

#include "cosim/engine.h"
#include "engine_test_util.h"
#include "fixture_path.h"
#include "plant/plant_params.h"

namespace cosim {
namespace {

// pwm_readback: pin 13 fast PWM 65/256 at 976.6 Hz, pin 6 bit-banged 300 us
// of every 1000 us, IN1 high, IN2 low.
Scenario OpenLoopDrive(PinRef ena) {
  Scenario s = test::FirmwareScenario(test::FixtureElf("pwm_readback"), 0.4);
  s.wiring.motor_ena = ena;
  return s;
}

RunResult Run(Scenario s, std::uint32_t plan_ahead_quanta, double max_substep_s) {
  s.plant_overrides["integrator.max_substep_s"] = max_substep_s;
  EngineOptions options;
  options.plan_ahead_quanta = plan_ahead_quanta;
  return Engine(s, options).Run();
}

void ExpectSameMotion(PinRef ena, double pwm_hz) {
  const Scenario s = OpenLoopDrive(ena);
  // Same 10 us sub-steps: waking every quantum, or planning ahead (the
  // default) and cutting at the pin changes, is the same integration.
  const std::uint32_t ahead_quanta = EngineOptions{}.plan_ahead_quanta;
  ASSERT_GT(ahead_quanta, 8u);
  const RunResult every = Run(s, 1, 10e-6);
  const RunResult ahead = Run(s, ahead_quanta, 10e-6);
  ASSERT_EQ(every.samples.size(), ahead.samples.size());
  EXPECT_EQ(every.plan_cuts, 0u);
  EXPECT_LT(ahead.engine_wakes, every.engine_wakes / 4);
  // Two edges per PWM period, each in its own quantum, and a wake at the end
  // of each. A steady PWM's edges come where the engine expects them, at the
  // end of a plan: hardly any cuts a plan short.
  const double edges = 2.0 * 0.4 * pwm_hz;
  EXPECT_GT(double(ahead.engine_wakes), edges);
  EXPECT_LT(double(ahead.plan_cuts), 0.05 * edges);
  const Sample& a = every.samples.back();
  const Sample& b = ahead.samples.back();
  ASSERT_GT(a[kColCartVelocity_m_per_s], 0.1) << "the motor drives the cart";
  EXPECT_NEAR(b[kColCartVelocity_m_per_s], a[kColCartVelocity_m_per_s], 1e-9 * a[kColCartVelocity_m_per_s]);
  EXPECT_NEAR(b[kColCartPosition_m], a[kColCartPosition_m], 1e-9 * a[kColCartPosition_m]);
  EXPECT_NEAR(b[kColMotorCurrent_a], a[kColMotorCurrent_a], 1e-6);

  // The default sub-steps (exponential RK4 up to 1 ms, half the knee's time
  // constant near zero current) against a 1 us reference: 0.12 % of the speed
  // at 976 Hz, 0.09 % at the bit-banged 1 kHz (10 us sub-steps: 0.002 %).
  const RunResult fine = Run(s, ahead_quanta, 1e-6);
  const RunResult preset = Run(s, ahead_quanta, plant::IntegratorParams{}.max_substep_s);
  const double v_ref = fine.samples.back()[kColCartVelocity_m_per_s];
  EXPECT_NEAR(preset.samples.back()[kColCartVelocity_m_per_s], v_ref, 0.003 * v_ref);
  EXPECT_NEAR(a[kColCartVelocity_m_per_s], v_ref, 1e-4 * v_ref);
}

TEST(PlanAhead, HardwarePwmMovesTheCartAsSteppingEveryQuantumDoes) { ExpectSameMotion(PinRef{'B', 7, 13}, 976.5625); }

TEST(PlanAhead, BitBangedEnableMovesTheCartAsSteppingEveryQuantumDoes) { ExpectSameMotion(PinRef{'H', 3, 6}, 1000.0); }

}  // namespace
}  // namespace cosim
