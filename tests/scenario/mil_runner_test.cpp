// The model-in-the-loop runner against physical facts of the cart-pendulum it
// integrates, and its sampled controller against its continuous one.
#include "cosim/mil_runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cosim/verdict.h"
#include "plant/plant_params.h"

namespace cosim {
namespace {

Scenario Uncontrolled(double theta0_rad, double duration_s) {
  Scenario s;
  s.name = "mil";
  s.controller = Scenario::Controller::kModel;
  s.duration_s = duration_s;
  s.initial.theta_rad = theta0_rad;
  return s;  // no gains: the controller's force is 0
}

// Small oscillations of the pendulum on a free cart (no friction):
// omega^2 = m g d (M + m) / ((M + m) Ip - (m d)^2), Ip = I + m d^2.
double FreeCartOmega_rad_per_s(const plant::CartPendulumParams& p) {
  const double md = p.pole_mass_kg * p.pivot_to_com_m;
  const double total = p.cart_mass_kg + p.pole_mass_kg;
  return std::sqrt(md * p.gravity_m_per_s2 * total / (total * plant::PivotInertia_kg_m2(p) - md * md));
}

TEST(MilRunnerTest, HangingPendulumSwingsAtItsSmallAnglePeriod) {
  const RunResult r = RunModelInTheLoop(Uncontrolled(-std::numbers::pi + 0.01, 5.0));
  // Upward zero crossings of theta + pi.
  std::vector<double> crossings;
  for (std::size_t i = 1; i < r.samples.size(); ++i) {
    const double a = r.samples[i - 1][kColTheta_deg] + 180.0;
    const double b = r.samples[i][kColTheta_deg] + 180.0;
    if (a < 0.0 && b >= 0.0) {
      const double t0 = r.samples[i - 1][kColTime_s];
      const double t1 = r.samples[i][kColTime_s];
      crossings.push_back(t0 + (t1 - t0) * (-a) / (b - a));
    }
  }
  ASSERT_GE(crossings.size(), 3u);
  const double period_s = (crossings.back() - crossings.front()) / double(crossings.size() - 1);
  const double expected_s = 2.0 * std::numbers::pi / FreeCartOmega_rad_per_s(plant::Table1().cart_pendulum);
  EXPECT_NEAR(period_s, expected_s, 1e-3 * expected_s);
  EXPECT_EQ(r.outcome, Outcome::kCompleted);
}

TEST(MilRunnerTest, UprightWithoutControlFallsNoSoonerThanTheLinearModelSays) {
  const double theta0_rad = 1.0 * std::numbers::pi / 180.0;
  const Scenario s = Uncontrolled(theta0_rad, 5.0);
  const RunResult r = RunModelInTheLoop(s);
  ASSERT_EQ(r.outcome, Outcome::kFell);
  ASSERT_TRUE(r.fell_at_s);
  // Linearised, theta = theta0 cosh(lambda t) with lambda^2 = the omega^2
  // above; sin(theta) < theta, so the real pendulum reaches 90 deg later.
  const double lambda = FreeCartOmega_rad_per_s(plant::Table1().cart_pendulum);
  const double linear_s = std::acosh((std::numbers::pi / 2) / theta0_rad) / lambda;
  EXPECT_GT(*r.fell_at_s, linear_s);
  EXPECT_LT(*r.fell_at_s, 1.5 * linear_s);
}

// The model's cart has no stops: it passes them, and each crossing from
// inside the track is an end-stop hit, at the interpolated instant.
TEST(MilRunnerTest, CrossingATrackEndIsAnEndStopHit) {
  Scenario s = Uncontrolled(-std::numbers::pi, 1.0);  // hanging at rest: the cart coasts (Table I: no friction)
  s.initial.cart_velocity_m_per_s = 1.0;
  const plant::TrackParams track = plant::Table1().track;
  const RunResult r = RunModelInTheLoop(s);
  ASSERT_EQ(r.end_stops.count, 1u);
  ASSERT_EQ(r.end_stops.first.size(), 1u);
  EXPECT_TRUE(r.end_stops.first[0].far_stop);
  EXPECT_NEAR(r.end_stops.first[0].t_s, track.max_cart_pos_m / 1.0, 1e-6);
  EXPECT_NEAR(r.end_stops.first[0].impact_speed_m_per_s, 1.0, 1e-6);

  Scenario back = s;
  back.initial.cart_velocity_m_per_s = -0.5;
  Expectation never;
  never.kind = Expectation::Kind::kEndStopHits;
  never.name = "never";
  back.expectations.push_back(never);
  const RunResult b = RunModelInTheLoop(back);
  ASSERT_EQ(b.end_stops.count, 1u);
  EXPECT_FALSE(b.end_stops.first[0].far_stop);
  EXPECT_NEAR(b.end_stops.first[0].t_s, -track.min_cart_pos_m / 0.5, 1e-6);
  const std::vector<ExpectationResult> verdict = EvaluateExpectations(back, b);
  ASSERT_EQ(verdict.size(), 1u);
  EXPECT_FALSE(verdict[0].passed);
  EXPECT_EQ(verdict[0].message.rfind("1 end-stop hit, expected at most 0; first at 0.1000 s (near stop, 0.5 m/s)", 0),
            0u)
      << verdict[0].message;
}

TEST(MilRunnerTest, StopOnFallEndsTheRunAtTheFall) {
  MilOptions options;
  options.stop_on_fall = true;
  const RunResult r = RunModelInTheLoop(Uncontrolled(1.0 * std::numbers::pi / 180.0, 5.0), options);
  ASSERT_EQ(r.outcome, Outcome::kFell);
  EXPECT_NEAR(r.simulated_s, *r.fell_at_s, 1e-9);
  ASSERT_FALSE(r.samples.empty());
  EXPECT_NEAR(r.samples.back()[kColTime_s], *r.fell_at_s, 1e-9);
  EXPECT_GE(std::abs(r.samples.back()[kColTheta_deg]), 90.0);
}

TEST(MilRunnerTest, SampledControllerConvergesToTheContinuousOne) {
  Scenario s = Uncontrolled(0.0, 20.0);
  s.model.gains = {{"kp_angle", 204.26}, {"kd_angle", 3.70}, {"n_angle", 75.30},
                   {"kp_pos", -0.03},    {"kd_pos", -0.24},  {"n_pos", 9.48}};
  s.model.setpoint_m = 0.1;
  auto peak_angle = [](const Scenario& sc) {
    const RunResult r = RunModelInTheLoop(sc);
    EXPECT_EQ(r.outcome, Outcome::kCompleted);
    for (const MetricValue& m : SummaryMetrics(sc, r)) {
      if (m.name == "peak_angle_deg") return m.value;
    }
    return std::nan("");
  };
  const double continuous = peak_angle(s);
  s.model.sample_time_s = 2e-3;
  const double coarse = peak_angle(s);
  s.model.sample_time_s = 4e-4;
  const double fine = peak_angle(s);
  EXPECT_LT(std::abs(fine - continuous), std::abs(coarse - continuous));
  EXPECT_NEAR(fine, continuous, 0.05 * continuous);
}

}  // namespace
}  // namespace cosim
