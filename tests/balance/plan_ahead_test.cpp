// The engine plans the plant ahead of the CPU and cuts the plan where the
// bridge pins change sooner than it expected (engine.h). With the paper's firmware driving the
// motor's 490 Hz PWM, that must give the run that waking every quantum gives.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "cosim/engine.h"
#include "cosim/scenario_loader.h"
#include "fixture_path.h"

namespace cosim {
namespace {

Scenario ReleaseScenario(double duration_s) {
  LoadOptions load;
  load.variables["COSIM_FIRMWARE_DIR"] = test::FirmwareFile("").string();
  Scenario s = LoadScenario(test::SourceFile("scenarios/firmware/release_table3_gains.yaml"), load);
  s.duration_s = duration_s;
  return s;
}

RunResult RunPlanningAhead(const Scenario& s, std::uint32_t quanta) {
  EngineOptions options;
  options.plan_ahead_quanta = quanta;
  return Engine(s, options).Run();
}

TEST(FirmwarePlanAhead, BalancesAsWakingEveryQuantumDoes) {
  // The release at 2 s, then 0.8 s of balancing: the motor busy both ways.
  const Scenario s = ReleaseScenario(2.8);
  const RunResult every = RunPlanningAhead(s, 1);
  const RunResult ahead = RunPlanningAhead(s, EngineOptions{}.plan_ahead_quanta);

  EXPECT_EQ(every.engine_wakes, std::uint64_t(2.8 * 100'000) + 1);
  EXPECT_LT(ahead.engine_wakes, every.engine_wakes / 10);
  // Timer3's phase-correct PWM centres its pulse, so a new duty moves both
  // edges: one comes earlier than the engine expects, and cuts the plan, in
  // most PWM periods once the firmware drives the motor (measured: 412).
  EXPECT_GT(ahead.plan_cuts, 200u);

  ASSERT_EQ(every.samples.size(), ahead.samples.size());
  double worst_theta_deg = 0.0, worst_x_m = 0.0;
  for (std::size_t i = 0; i < every.samples.size(); ++i) {
    // Wrapped: hanging at the start, one run may read -180 deg and the other 180.
    const double d_theta_deg = std::remainder(every.samples[i][kColTheta_deg] - ahead.samples[i][kColTheta_deg], 360.0);
    worst_theta_deg = std::max(worst_theta_deg, std::fabs(d_theta_deg));
    worst_x_m =
        std::max(worst_x_m, std::fabs(every.samples[i][kColCartPosition_m] - ahead.samples[i][kColCartPosition_m]));
  }
  // Sub-steps of 10 us against up to 1 ms (50 us near zero current) in a
  // feedback loop that quantises the angle to 0.15 deg: the runs part by a
  // count now and then and the loop pulls them together again (measured:
  // 0.30 deg, 1.4 mm).
  EXPECT_LT(worst_theta_deg, 0.5);
  EXPECT_LT(worst_x_m, 2e-3);
  EXPECT_EQ(ahead.encoder_check.mismatches, 0u);
  EXPECT_EQ(every.encoder_check.mismatches, 0u);
}

}  // namespace
}  // namespace cosim
