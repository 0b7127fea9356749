// The recorded signals: max and RMS of B - A, and when B first parts from A
// beyond the column's tolerance.
#include <cmath>

#include "compare_test_dir.h"
#include "cosim/compare_defaults.h"
#include "cosim/input_error.h"

namespace cosim::test {
namespace {

using RecordingCompareTest = CompareDirTest;

constexpr const char* kHeader = "time_s,theta_deg,cart_position_m,duty_now,fw_ticks\n";

TEST_F(RecordingCompareTest, IdenticalRecordingsDifferNowhere) {
  const std::string csv = std::string(kHeader) + "0,1,0.1,1,5\n0.001,2,0.2,-1,6\n";
  const auto qs = CompareRecordings(Write("a.csv", csv), Write("b.csv", csv), {});
  for (const auto& q : qs) {
    EXPECT_FALSE(q.differs) << q.name;
    EXPECT_FALSE(q.exceeded) << q.name;
  }
  ASSERT_NE(Find(qs, "theta_deg"), nullptr);
  EXPECT_EQ(Find(qs, "theta_deg")->summary, "identical");
  EXPECT_EQ(Find(qs, "samples")->summary, "2 samples each, to t = 0.001 s");
}

TEST_F(RecordingCompareTest, ReportsMaxRmsAndWhenTheyPartBeyondTheTolerance) {
  // theta: +0.2 deg at 1 ms (within the default 0.5 deg), +0.8 at 2 ms, +0.6 at 3 ms.
  const auto a = Write("a.csv", std::string(kHeader) + "0,0,0,0,0\n0.001,0,0,0,0\n0.002,0,0,0,0\n0.003,0,0,0,0\n");
  const auto b =
      Write("b.csv", std::string(kHeader) + "0,0,0,0,0\n0.001,0.2,0,0,0\n0.002,0.8,0,0,0\n0.003,-0.6,0,0,0\n");
  const auto qs = CompareRecordings(a, b, {});
  const ComparedQuantity* theta = Find(qs, "theta_deg");
  ASSERT_NE(theta, nullptr);
  EXPECT_TRUE(theta->exceeded);
  ASSERT_TRUE(theta->parted_at_s);
  EXPECT_DOUBLE_EQ(*theta->parted_at_s, 0.002);
  EXPECT_DOUBLE_EQ(*theta->numbers[0].second, 0.8);                                    // max_abs
  EXPECT_DOUBLE_EQ(*theta->numbers[1].second, 0.002);                                  // at
  EXPECT_NEAR(*theta->numbers[2].second, std::sqrt((0.04 + 0.64 + 0.36) / 4), 1e-12);  // rms
  EXPECT_EQ(theta->summary, "max 0.8 deg at 0.002 s, rms 0.5099 deg; beyond 0.5 deg from t = 0.002 s");
  EXPECT_FALSE(Find(qs, "cart_position_m")->differs);
}

TEST_F(RecordingCompareTest, ScenarioToleranceAndIgnore) {
  const auto a = Write("a.csv", std::string(kHeader) + "0,0,0,1,3\n");
  const auto b = Write("b.csv", std::string(kHeader) + "0,0.8,0,-1,4\n");
  // Defaults: duty_now is reported only, fw_ticks exact.
  auto qs = CompareRecordings(a, b, {});
  EXPECT_TRUE(Find(qs, "duty_now")->differs);
  EXPECT_FALSE(Find(qs, "duty_now")->checked);
  EXPECT_FALSE(Find(qs, "duty_now")->exceeded);
  EXPECT_TRUE(Find(qs, "fw_ticks")->exceeded);
  EXPECT_TRUE(Find(qs, "theta_deg")->exceeded);
  CompareConfig config;
  config.signals["theta_deg"] = 1.0;
  config.signals["fw_ticks"] = std::nullopt;
  config.signals["duty_now"] = 1.0;
  qs = CompareRecordings(a, b, config);
  EXPECT_FALSE(Find(qs, "theta_deg")->exceeded);
  EXPECT_EQ(Find(qs, "theta_deg")->summary, "max 0.8 deg at 0.000 s, rms 0.8 deg; within 1 deg");
  EXPECT_FALSE(Find(qs, "fw_ticks")->exceeded);
  EXPECT_TRUE(Find(qs, "duty_now")->exceeded);  // 2 > 1
}

TEST_F(RecordingCompareTest, ARunThatEndsSoonerAndOtherColumnsAreDifferences) {
  const auto a = Write("a.csv", "time_s,theta_deg,fw_a\n0,0,0\n0.001,0,0\n0.002,0,0\n");
  const auto b = Write("b.csv", "time_s,theta_deg,fw_b\n0,0,0\n0.001,0,0\n");
  const auto qs = CompareRecordings(a, b, {});
  const ComparedQuantity* samples = Find(qs, "samples");
  EXPECT_TRUE(samples->exceeded);
  EXPECT_EQ(samples->summary, "A has 3 samples to t = 0.002 s, B 2 to t = 0.001 s (compared up to 0.001 s)");
  EXPECT_TRUE(Find(qs, "columns")->exceeded);
  EXPECT_EQ(Find(qs, "columns")->summary, "only in A: fw_a; only in B: fw_b");
  EXPECT_FALSE(Find(qs, "theta_deg")->differs);
}

TEST_F(RecordingCompareTest, OtherSampleTimesOrABrokenRowAreInputErrors) {
  const auto a = Write("a.csv", "time_s,theta_deg\n0,0\n0.001,0\n");
  const auto b = Write("b.csv", "time_s,theta_deg\n0,0\n0.002,0\n");
  try {
    CompareRecordings(a, b, {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("b.csv:3: expected the sample times of"), std::string::npos) << e.what();
  }
  const auto broken = Write("c.csv", "time_s,theta_deg\n0,0\n0.001,x\n");
  try {
    CompareRecordings(a, broken, {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("c.csv:3: expected 2 numbers (theta_deg is number 2), got `0.001,x`"),
              std::string::npos)
        << e.what();
  }
}

TEST(CompareDefaults, UnitsFromTheColumnNames) {
  EXPECT_EQ(ColumnUnit("theta_deg"), "deg");
  EXPECT_EQ(ColumnUnit("theta_rate_deg_per_s"), "deg/s");
  EXPECT_EQ(ColumnUnit("cart_velocity_m_per_s"), "m/s");
  EXPECT_EQ(ColumnUnit("echo_width_us"), "us");
  EXPECT_EQ(ColumnUnit("force_mean_n"), "N");
  EXPECT_EQ(ColumnUnit("fw_angle_deg"), "");  // a firmware variable is its raw value
  EXPECT_EQ(ColumnUnit("control_effort_n_s"), "N s");
  EXPECT_EQ(ColumnUnit("overshoot_percent"), "%");  // a firmware variable is its raw value
  EXPECT_EQ(DefaultTolerance("theta_deg"), 0.5);
  EXPECT_FALSE(DefaultTolerance("bridge_v").has_value());
  EXPECT_EQ(DefaultTolerance("fw_anything"), 0.0);
}

}  // namespace
}  // namespace cosim::test
