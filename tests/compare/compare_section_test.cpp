// The scenario's `compare:` section: tolerances in the columns' own units,
// and one-line errors naming file, line and value.
#include "scenario_dir_test.h"

namespace cosim::test {
namespace {

using CompareSectionTest = ScenarioDirTest;

constexpr const char* kBase = "name: c\nfirmware: fw/hello.elf\nduration: 1 s\n";

TEST_F(CompareSectionTest, TolerancesInTheColumnsUnits) {
  const Scenario s = Load(std::string(kBase) +
                          "recording: {firmware_symbols: [next_report_ms]}\n"
                          "compare:\n"
                          "  signals: {theta_deg: 0.2 deg, cart_position_m: 1 mm, echo_width_us: 0.1 ms,\n"
                          "            theta_rate_deg_per_s: 1 rad/s, fw_next_report_ms: 2, duty_now: ignore}\n"
                          "  metrics: 2 %\n"
                          "  serial: ignore\n"
                          "  profile: {relative: 5 %, absolute: 2 us}\n");
  EXPECT_DOUBLE_EQ(*s.compare.signals.at("theta_deg"), 0.2);
  EXPECT_DOUBLE_EQ(*s.compare.signals.at("cart_position_m"), 0.001);
  EXPECT_DOUBLE_EQ(*s.compare.signals.at("echo_width_us"), 100.0);
  EXPECT_NEAR(*s.compare.signals.at("theta_rate_deg_per_s"), 57.29577951, 1e-6);
  EXPECT_DOUBLE_EQ(*s.compare.signals.at("fw_next_report_ms"), 2.0);
  EXPECT_FALSE(s.compare.signals.at("duty_now").has_value());
  EXPECT_DOUBLE_EQ(*s.compare.metric_relative, 0.02);
  EXPECT_EQ(s.compare.serial_checked, false);
  EXPECT_DOUBLE_EQ(*s.compare.profile_relative, 0.05);
  EXPECT_DOUBLE_EQ(*s.compare.profile_absolute_s, 2e-6);
}

TEST_F(CompareSectionTest, NoSectionLeavesTheDefaults) {
  const Scenario s = Load(kBase);
  EXPECT_TRUE(s.compare.signals.empty());
  EXPECT_FALSE(s.compare.metric_relative);
  EXPECT_FALSE(s.compare.serial_checked);
}

TEST_F(CompareSectionTest, MalformedSectionsAreOneLineErrors) {
  EXPECT_EQ(ErrorOf(std::string(kBase) + "compare: {signals: {theta: 1 deg}}\n"),
            "s.yaml:4:21: expected one of the keys cart_position_m, cart_velocity_m_per_s, theta_deg, "
            "theta_rate_deg_per_s, force_n, force_mean_n, force_abs_mean_n, force_min_n, force_max_n, bridge_v, "
            "bridge_mean_v, motor_current_a, motor_current_mean_a, duty, duty_now, encoder_count_sent, "
            "encoder_edges_sent, echo_width_us, disturbance_cart_n, disturbance_pendulum_n, held in "
            "`compare.signals`, got `theta`");
  EXPECT_EQ(
      ErrorOf(std::string(kBase) + "compare: {signals: {theta_deg: 1 cm}}\n"),
      "s.yaml:4:32: expected an angle (rad, mrad, deg, rev) for `compare.signals.theta_deg`, got a length `1 cm`");
  // A firmware variable's column only when the recording has it.
  const std::string not_recorded = ErrorOf(std::string(kBase) + "compare: {signals: {fw_ticks: 1}}\n");
  EXPECT_EQ(not_recorded.substr(0, 38), "s.yaml:4:21: expected one of the keys ");
  EXPECT_NE(not_recorded.find(" in `compare.signals`, got `fw_ticks`"), std::string::npos) << not_recorded;
  EXPECT_EQ(ErrorOf(std::string(kBase) + "compare: {signals: {held: -1}}\n"),
            "s.yaml:4:27: expected a number >= 0 or `ignore` for `compare.signals.held`, got `-1`");
  EXPECT_EQ(ErrorOf(std::string(kBase) + "compare: {serial: loose}\n"),
            "s.yaml:4:19: expected one of exact, ignore for `compare.serial`, got `loose`");
  EXPECT_EQ(ErrorOf(std::string(kBase) + "compare: {tolerance: 1}\n").substr(0, 41),
            "s.yaml:4:11: expected one of the keys sig");
}

}  // namespace
}  // namespace cosim::test
