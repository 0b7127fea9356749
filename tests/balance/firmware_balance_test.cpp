// The paper's firmware (firmware/pendulum, unchanged ELF) against the plant:
// what its gains do to the pendulum and the cart, checked against the
// linear analysis of the cascade, and the sensitivity checks of a mis-wired rig.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include "config.h"
#include "cosim/engine.h"
#include "cosim/plant_config.h"
#include "cosim/scenario_loader.h"
#include "fixture_path.h"
#include "plant/plant_params.h"
#include "plant/sonar_mount.h"

namespace cosim {
namespace {

constexpr double kGravity_m_per_s2 = 9.80665;
constexpr double kReleaseTime_s = 2.0;  // the scenarios' release step

Scenario LoadFirmwareScenario(const std::string& name) {
  LoadOptions load;
  load.variables["COSIM_FIRMWARE_DIR"] = test::FirmwareFile("").string();
  return LoadScenario(test::SourceFile("scenarios/firmware/" + name + ".yaml"), load);
}

// No files: everything is in the result.
RunResult RunInMemory(const Scenario& scenario) { return Engine(scenario, EngineOptions{}).Run(); }

RunResult RunFirmwareScenario(const std::string& name) { return RunInMemory(LoadFirmwareScenario(name)); }

// The firmware's view of the cart: its distance from the sonar, in cm.
double SonarDistance_cm(const Sample& s) {
  return 100.0 * plant::DistanceToCart_m(plant::SonarMount{}, s[kColCartPosition_m]);
}

// Position PID gains of Table III in SI, through the firmware's units
// (pulses of angle setpoint per cm of position error).
double PositionGain_rad_per_m(double gain_pulses_per_cm) {
  const double rad_per_pulse = 2.0 * std::numbers::pi / fw::config::kEncoderPulsesPerRev;
  return gain_pulses_per_cm * rad_per_pulse / 0.01;
}

TEST(TableThreeGains, AngleLoopBalancesUntilTheUndampedCartSwingReachesTheTravelLimit) {
  const RunResult r = RunFirmwareScenario("release_table3_gains");
  ASSERT_FALSE(r.samples.empty());

  // With the inner loop holding the angle at its setpoint, the cart's
  // acceleration is g * angle setpoint = -g kp (x - x_ref): a harmonic
  // oscillator of angular frequency sqrt(g kp) with damping ratio
  // g kd / (2 sqrt(g kp)). Table III makes that 0.71 rad/s and 0.0007.
  const double kp = PositionGain_rad_per_m(fw::config::kPositionKp);
  const double kd = PositionGain_rad_per_m(fw::config::kPositionKd);
  const double omega_rad_per_s = std::sqrt(kGravity_m_per_s2 * kp);
  const double damping_ratio = kGravity_m_per_s2 * kd / (2.0 * omega_rad_per_s);
  EXPECT_LT(damping_ratio, 0.01);
  const double half_period_s = std::numbers::pi / omega_rad_per_s;

  const double setpoint_cm = fw::config::kPositionSetpoint_cm;
  std::optional<double> up_crossing_s, down_crossing_s, at_limit_s;
  double max_distance_cm = 0.0, worst_theta_deg = 0.0;
  double previous_cm = SonarDistance_cm(r.samples.front());
  for (const Sample& s : r.samples) {
    const double t = s[kColTime_s];
    const double d = SonarDistance_cm(s);
    if (t > kReleaseTime_s) {
      if (!at_limit_s && d <= fw::config::kTravelMin_cm) at_limit_s = t;
      if (!at_limit_s) {
        if (t > kReleaseTime_s + 0.5) worst_theta_deg = std::max(worst_theta_deg, std::fabs(s[kColTheta_deg]));
        max_distance_cm = std::max(max_distance_cm, d);
        if (!up_crossing_s && previous_cm < setpoint_cm && d >= setpoint_cm) up_crossing_s = t;
        if (up_crossing_s && !down_crossing_s && previous_cm > setpoint_cm && d <= setpoint_cm) down_crossing_s = t;
      }
    }
    previous_cm = d;
  }

  // The angle loop works: within a degree and a half of upright for seconds.
  EXPECT_LT(worst_theta_deg, 1.5);
  ASSERT_TRUE(at_limit_s) << "the cart never reached the travel limit";
  EXPECT_GT(*at_limit_s - kReleaseTime_s, 4.0) << "balanced only briefly";
  // The cart overshoots the 10 cm setpoint by more than its initial 3 cm error
  // (no damping) and swings back past it after about half a period.
  EXPECT_GT(max_distance_cm, setpoint_cm + 3.0);
  ASSERT_TRUE(up_crossing_s && down_crossing_s);
  EXPECT_NEAR(*down_crossing_s - *up_crossing_s, half_period_s, 0.2 * half_period_s);
  // It falls only after the firmware stopped driving at the limit.
  EXPECT_EQ(r.outcome, Outcome::kFell);
  ASSERT_TRUE(r.fell_at_s);
  EXPECT_GT(*r.fell_at_s, *at_limit_s);
  EXPECT_EQ(r.encoder_check.mismatches, 0u);
}

TEST(DampedPositionLoop, StaysUpThirtySecondsInsideTheTrackAndCountsEveryEdge) {
  const RunResult r = RunFirmwareScenario("release_damped_position_loop");
  EXPECT_EQ(r.outcome, Outcome::kCompleted) << r.detail;
  EXPECT_FALSE(r.fell_at_s);
  EXPECT_NEAR(r.simulated_s, 32.0, 1e-9);
  EXPECT_EQ(r.end_stops.count, 0u);
  double worst_theta_deg = 0.0, min_cm = 1e9, max_cm = -1e9, last_5s_sum_cm = 0.0;
  int last_5s_samples = 0;
  for (const Sample& s : r.samples) {
    const double t = s[kColTime_s];
    if (t < kReleaseTime_s + 0.5) continue;
    worst_theta_deg = std::max(worst_theta_deg, std::fabs(s[kColTheta_deg]));
    min_cm = std::min(min_cm, SonarDistance_cm(s));
    max_cm = std::max(max_cm, SonarDistance_cm(s));
    if (t >= 27.0) {
      last_5s_sum_cm += SonarDistance_cm(s);
      ++last_5s_samples;
    }
  }
  EXPECT_LT(worst_theta_deg, 3.0);
  EXPECT_GT(min_cm, fw::config::kTravelMin_cm);
  EXPECT_LT(max_cm, fw::config::kTravelMax_cm);
  ASSERT_GT(last_5s_samples, 4000);
  EXPECT_NEAR(last_5s_sum_cm / last_5s_samples, fw::config::kPositionSetpoint_cm, 1.0);
  // The firmware's own counter, read from its SRAM, equals the count sent at
  // every sample with no edge in flight, from the first after its start-up.
  ASSERT_TRUE(r.encoder_check.available);
  ASSERT_TRUE(r.encoder_check.synchronised);
  EXPECT_LT(r.encoder_check.synchronised->count, 16'000'000u / 100) << "counter initialised late";
  EXPECT_GT(r.encoder_check.samples_checked, 30'000u);
  EXPECT_EQ(r.encoder_check.mismatches, 0u);
  ASSERT_TRUE(r.encoder_count_firmware);
  EXPECT_EQ(*r.encoder_count_firmware, r.encoder_count_sent);
}

bool FirmwareSaid(const RunResult& r, const std::string& text) {
  std::string all;
  for (const SerialByte& b : r.serial_from_firmware) all.push_back(char(b.value));
  return all.find(text) != std::string::npos;
}

TEST(PinCondition, HandLetsGoWhenTheFirmwareFirstDrivesIn1) {
  const RunResult r = RunFirmwareScenario("release_when_motor_engages");
  EXPECT_EQ(r.outcome, Outcome::kCompleted) << r.detail;
  EXPECT_TRUE(r.step_notes.empty()) << r.step_notes.front();
  // The firmware's catch, from its serial line's cycle stamp.
  std::string text;
  std::optional<double> caught_s;
  for (const SerialByte& b : r.serial_from_firmware) {
    text.push_back(char(b.value));
    if (!caught_s && text.ends_with("caught")) caught_s = ToSeconds(b.cycle, 16'000'000);
  }
  ASSERT_TRUE(caught_s);
  std::optional<double> released_s;
  for (const Sample& s : r.samples) {
    if (s[kColTime_s] > 1.75 && s[kColHeld] == 0.0) {
      released_s = s[kColTime_s];
      break;
    }
  }
  ASSERT_TRUE(released_s);
  // Armed, then IN1 high at its next 5 ms angle sample, seen within a 1 ms poll.
  EXPECT_GT(*released_s, *caught_s - 0.001);
  EXPECT_LT(*released_s, *caught_s + fw::config::kAngleSampleTime_ms * 1e-3 + 0.002);
}

TEST(PinCondition, APinThatNeverChangesTimesOutWithANote) {
  Scenario scenario = LoadFirmwareScenario("release_when_motor_engages");
  scenario.duration_s = 3.0;
  auto& wait = std::get<WaitUntilStep>(scenario.steps[2].action);
  wait.condition.pin = PinRef{'A', 4, 26};  // nothing drives pin 26
  wait.timeout_s = 0.2;
  const RunResult r = RunInMemory(scenario);
  ASSERT_EQ(r.step_notes.size(), 1u);
  EXPECT_NE(r.step_notes[0].find("wait timed out after 0.2"), std::string::npos) << r.step_notes[0];
}

TEST(Hand, SensorsHandMaxRateSetsHowFastItLiftsThePendulum) {
  Scenario scenario = LoadFirmwareScenario("release_table3_gains");
  scenario.duration_s = 1.5;
  scenario.sensor_overrides["hand.max_rate_rad_per_s"] = std::numbers::pi / 2;  // 90 deg/s
  const RunResult r = RunInMemory(scenario);
  // From hanging (180 deg) towards -10 deg the short way round: through
  // -90 deg after one second at 90 deg/s (the hand's spring lags a little).
  const Sample& at_1s = r.samples.at(1000);
  ASSERT_NEAR(at_1s[kColTime_s], 1.0, 1e-9);
  EXPECT_NEAR(at_1s[kColTheta_deg], -90.0, 5.0);
}

TEST(MiswiredRig, SwappedEncoderWiresMakeThePendulumFall) {
  const RunResult r = RunFirmwareScenario("swapped_encoder_wires");
  EXPECT_EQ(r.outcome, Outcome::kFell);
  EXPECT_EQ(std::string(OutcomeName(r.outcome)), "fell");
  ASSERT_TRUE(r.fell_at_s);
  // It catches the mirrored angle and pushes the wrong way: down within a second.
  EXPECT_TRUE(FirmwareSaid(r, "caught angle_pulses=20"));
  EXPECT_LT(*r.fell_at_s, kReleaseTime_s + 1.0);
}

TEST(MiswiredRig, DisconnectedEnableMakesThePendulumFall) {
  const RunResult r = RunFirmwareScenario("ena_disconnected");
  EXPECT_EQ(r.outcome, Outcome::kFell);
  ASSERT_TRUE(r.fell_at_s);
  EXPECT_TRUE(FirmwareSaid(r, "caught angle_pulses=-20"));
  // An unpowered motor only drags: no current flows (the back-EMF stays
  // inside the diodes' clamp), the belt force is the motor's viscous friction
  // back-driven through the gearbox.
  const plant::PlantParams rig = MakePlantParams("rig", {});
  const double rate_per_m = rig.motor.gear_ratio / rig.belt.pulley_radius_m;
  const double drag_n_per_m_per_s =
      rig.motor.viscous_friction_n_m_s_per_rad * rate_per_m * rate_per_m / rig.motor.gear_efficiency;
  double fastest_m_per_s = 0.0;
  for (const Sample& s : r.samples) {
    ASSERT_EQ(s[kColDuty], 0.0) << "at t = " << s[kColTime_s];
    ASSERT_EQ(s[kColMotorCurrent_a], 0.0) << "at t = " << s[kColTime_s];
    ASSERT_NEAR(s[kColForce_n], -drag_n_per_m_per_s * s[kColCartVelocity_m_per_s], 1e-9) << "at t = " << s[kColTime_s];
    fastest_m_per_s = std::max(fastest_m_per_s, std::fabs(s[kColCartVelocity_m_per_s]));
  }
  EXPECT_GT(fastest_m_per_s, 0.01) << "the falling pendulum drags the cart";
}

}  // namespace
}  // namespace cosim
