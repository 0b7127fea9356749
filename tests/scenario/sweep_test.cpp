// A sweep becomes one scenario per value with the value applied where the
// parameter lives; trends are checked across the runs' summary metrics.
#include "cosim/sweep.h"

#include <gtest/gtest.h>

namespace cosim {
namespace {

// A numeric sweep's values, as the loader gives them (the text is not used).
std::vector<SweepValue> Numbers(std::initializer_list<double> numbers) {
  std::vector<SweepValue> values;
  for (const double n : numbers) values.push_back(SweepValue{std::to_string(n), n});
  return values;
}

Scenario ModelScenario() {
  Scenario s;
  s.name = "s";
  s.controller = Scenario::Controller::kModel;
  return s;
}

TEST(SweepTest, NoSweepIsOneUnlabelledRun) {
  const auto points = ExpandSweep(ModelScenario());
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].label, "");
}

TEST(SweepTest, EachValueGoesWhereItsParameterLives) {
  Scenario s = ModelScenario();
  s.sweep = Sweep{"model.setpoint_m", SweepKind::kNumber, Numbers({0.1, 0.25}), {}, {}};
  const auto points = ExpandSweep(s);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_DOUBLE_EQ(points[0].scenario.model.setpoint_m, 0.1);
  EXPECT_DOUBLE_EQ(points[1].scenario.model.setpoint_m, 0.25);
  EXPECT_EQ(points[1].label, "2-setpoint_m=0.25");
  EXPECT_FALSE(points[1].scenario.sweep.has_value());

  Scenario p = ModelScenario();
  ApplyParameter(p, "plant.cart_pendulum.pole_mass_kg", 0.6);
  ApplyParameter(p, "sensors.encoder.edge_jitter_s", 1e-6);
  ApplyParameter(p, "model.gains.kp_angle", 30.0);
  ApplyParameter(p, "initial.theta_rad", 0.05);
  EXPECT_DOUBLE_EQ(p.plant_overrides.at("cart_pendulum.pole_mass_kg"), 0.6);
  EXPECT_DOUBLE_EQ(p.sensor_overrides.at("encoder.edge_jitter_s"), 1e-6);
  EXPECT_DOUBLE_EQ(p.model.gains.at("kp_angle"), 30.0);
  EXPECT_DOUBLE_EQ(p.initial.theta_rad, 0.05);
  EXPECT_THROW(ApplyParameter(p, "colour", 1.0), std::invalid_argument);
}

// Labels name the runs' files: values that print alike at 4 digits, and a
// value listed twice, still give one label each.
TEST(SweepTest, LabelsAreUniqueAndExact) {
  Scenario s = ModelScenario();
  s.sweep =
      Sweep{"model.gains.kp_angle", SweepKind::kNumber, Numbers({204.26, 204.30, 204.26, 0.1, 1e-7, 3e20}), {}, {}};
  const auto points = ExpandSweep(s);
  ASSERT_EQ(points.size(), 6u);
  EXPECT_EQ(points[0].label, "1-kp_angle=204.26");
  EXPECT_EQ(points[1].label, "2-kp_angle=204.3");
  EXPECT_EQ(points[2].label, "3-kp_angle=204.26");
  EXPECT_EQ(points[3].label, "4-kp_angle=0.1");
  EXPECT_EQ(points[4].label, "5-kp_angle=1e-07");
  EXPECT_EQ(points[5].label, "6-kp_angle=3e+20");
  // Shortest round trip: the text reads back as exactly the value.
  EXPECT_EQ(std::stod(points[1].label.substr(points[1].label.find('=') + 1)), 204.30);

  s.sweep->values.assign(12, SweepValue{"0.5", 0.5});
  const auto twelve = ExpandSweep(s);
  EXPECT_EQ(twelve[0].label, "01-kp_angle=0.5") << "padded: the files list in sweep order";
  EXPECT_EQ(twelve[11].label, "12-kp_angle=0.5");
}

TEST(SweepTest, TrendsMustBeStrict) {
  const Sweep sweep{
      "model.setpoint_m", SweepKind::kNumber, Numbers({0.1, 0.2, 0.3}), {{"grows", "max_cart_travel", true, 7}}, {}};
  auto metrics = [](double a, double b, double c) {
    return std::vector<std::vector<MetricValue>>{
        {{"max_cart_travel_m", a}}, {{"max_cart_travel_m", b}}, {{"max_cart_travel_m", c}}};
  };
  const auto pass = EvaluateTrends(sweep, metrics(0.1, 0.2, 0.4));
  ASSERT_EQ(pass.size(), 1u);
  EXPECT_TRUE(pass[0].passed) << pass[0].message;
  EXPECT_EQ(pass[0].unit, "m");
  EXPECT_EQ(pass[0].source_line, 7);
  const auto flat = EvaluateTrends(sweep, metrics(0.1, 0.2, 0.2));
  EXPECT_FALSE(flat[0].passed);
  EXPECT_EQ(flat[0].message,
            "max_cart_travel 0.1, 0.2, 0.2 m for setpoint_m = 0.1, 0.2, 0.3, expected strictly increasing");
  EXPECT_EQ(SummaryMetricName("overshoot"), "overshoot_percent");
  EXPECT_EQ(SummaryMetricName("wobble"), "");
}

}  // namespace
}  // namespace cosim
