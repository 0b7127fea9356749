// Sweeps over what is not a number: a serial_write step's `${value}` (gains a
// firmware takes over UART), the seed, and the firmware file. Each loads to
// text values, expands to runs with the value applied and a filename-safe
// label, and each misuse is one exact loader message.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <variant>

#include "cosim/scenario_parameters.h"
#include "cosim/sweep.h"
#include "scenario_dir_test.h"

namespace cosim {
namespace {

using SweepKindsLoaderTest = test::ScenarioDirTest;

constexpr const char* kSweepKindsHead = "name: t\nfirmware: fw/hello.elf\nduration: 10 s\n";
// steps[0] a hold, steps[1] the template.
constexpr const char* kSerialSteps =
    "steps:\n  - {at: 0 s, hold: 0 deg}\n  - {at: 1 s, serial_write: \"gp ${value} 0 ${value}\\n\"}\n";

std::string SerialText(const Scenario& s, std::size_t step) {
  return std::get<SerialWriteStep>(s.steps[step].action).text;
}

TEST(SweepKinds, NamesTellTheKind) {
  EXPECT_EQ(SweepKindOf("seed"), SweepKind::kSeed);
  EXPECT_EQ(SweepKindOf("firmware"), SweepKind::kFirmware);
  EXPECT_EQ(SweepKindOf("steps[3].serial_write"), SweepKind::kSerialText);
  EXPECT_EQ(SweepKindOf("steps[3].disturb.force"), SweepKind::kNumber);
  EXPECT_EQ(SweepKindOf("plant.cart_mass"), SweepKind::kNumber);
  EXPECT_EQ(ParseSerialStepParameter("steps[12].serial_write"), 12u);
  EXPECT_FALSE(ParseSerialStepParameter("steps[].serial_write"));
  EXPECT_FALSE(ParseSerialStepParameter("steps[1].serial_write.text"));
  EXPECT_FALSE(ParseSerialStepParameter("steps[1.serial_write"));
}

TEST_F(SweepKindsLoaderTest, SerialTemplateFillsEveryPlaceholder) {
  const Scenario s = Load(std::string(kSweepKindsHead) + kSerialSteps +
                          "sweep: {parameter: \"steps[1].serial_write\", values: [20, 25, \"30.5\", \"a b/c\"]}\n");
  ASSERT_TRUE(s.sweep);
  EXPECT_EQ(s.sweep->kind, SweepKind::kSerialText);
  EXPECT_EQ(s.sweep->parameter, "steps[1].serial_write");
  ASSERT_EQ(s.sweep->values.size(), 4u);
  EXPECT_EQ(s.sweep->values[2].text, "30.5");
  EXPECT_DOUBLE_EQ(*s.sweep->values[2].number, 30.5);
  EXPECT_FALSE(s.sweep->values[3].number) << "not a number: no trends over it";

  const auto points = ExpandSweep(s);
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(SerialText(points[0].scenario, 1), "gp 20 0 20\n");
  EXPECT_EQ(SerialText(points[2].scenario, 1), "gp 30.5 0 30.5\n");
  EXPECT_EQ(SerialText(points[3].scenario, 1), "gp a b/c 0 a b/c\n") << "verbatim";
  EXPECT_EQ(SerialText(s, 1), "gp ${value} 0 ${value}\n") << "the sweep's own scenario keeps its template";
  EXPECT_EQ(points[0].label, "1-serial_write=20");
  EXPECT_EQ(points[3].label, "4-serial_write=a_b_c") << "filename-safe";
  EXPECT_EQ(points[3].value_text, "a b/c");
  EXPECT_FALSE(points[0].scenario.sweep);
}

TEST_F(SweepKindsLoaderTest, SerialTemplateWithNumbersHasTrends) {
  const Scenario s = Load(std::string(kSweepKindsHead) + kSerialSteps +
                          "sweep:\n  parameter: steps[1].serial_write\n  values: [0.1, 0.2, 0.3]\n"
                          "  expect:\n    - {metric: overshoot, trend: decreasing}\n"
                          "    - {outcome: completed, up_to: [0.15, 0.25]}\n");
  ASSERT_EQ(s.sweep->trends.size(), 1u);
  ASSERT_EQ(s.sweep->limits.size(), 1u);
  EXPECT_DOUBLE_EQ(s.sweep->limits[0].low, 0.15);
}

TEST_F(SweepKindsLoaderTest, SeedsAreWholeNumbers) {
  const Scenario s =
      Load(std::string(kSweepKindsHead) + "seed: 9\nsweep: {parameter: seed, values: [1, 2, 18446744073709551615]}\n");
  ASSERT_TRUE(s.sweep);
  EXPECT_EQ(s.sweep->kind, SweepKind::kSeed);
  EXPECT_EQ(s.sweep->values[2].text, "18446744073709551615");
  EXPECT_FALSE(s.sweep->values[0].number) << "a seed is no magnitude";
  const auto points = ExpandSweep(s);
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[0].scenario.seed, 1u);
  EXPECT_EQ(points[2].scenario.seed, 18446744073709551615u) << "exact: no trip through a double";
  EXPECT_EQ(points[1].label, "2-seed=2");
  EXPECT_EQ(points[1].value_text, "2");
}

TEST_F(SweepKindsLoaderTest, FirmwareFilesResolveAsFirmwareDoes) {
  std::filesystem::create_directories(dir_ / "other");
  std::filesystem::copy_file(dir_ / "fw" / "hello.hex", dir_ / "other" / "hello-2.hex");
  ::setenv("SWEEP_DIR", (dir_ / "other").c_str(), 1);  // as ${COSIM_FIRMWARE_DIR} would be
  const Scenario s = Load(std::string(kSweepKindsHead) +
                          "sweep: {parameter: firmware, values: [fw/hello.elf, \"${SWEEP_DIR}/hello-2.hex\"]}\n");
  ASSERT_TRUE(s.sweep);
  EXPECT_EQ(s.sweep->kind, SweepKind::kFirmware);
  EXPECT_EQ(s.sweep->values[0].text, (dir_ / "fw" / "hello.elf").lexically_normal().string());
  EXPECT_EQ(s.sweep->values[1].text, (dir_ / "other" / "hello-2.hex").lexically_normal().string());
  const auto points = ExpandSweep(s);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[1].scenario.firmware, dir_ / "other" / "hello-2.hex");
  EXPECT_EQ(points[0].label, "1-firmware=hello");
  EXPECT_EQ(points[1].label, "2-firmware=hello-2");
  EXPECT_EQ(points[1].value_text, (dir_ / "other" / "hello-2.hex").string());
}

TEST_F(SweepKindsLoaderTest, PlaceholderNothingSweepsIsAnError) {
  EXPECT_EQ(ErrorOf(std::string(kSweepKindsHead) + kSerialSteps),
            "s.yaml:6:29: expected no `${value}` in `steps[1].serial_write` (only a sweep fills it in: `sweep: "
            "{parameter: \"steps[1].serial_write\", values: [...]}`), got \"gp ${value} 0 ${value}\\n\"");
  EXPECT_EQ(ErrorOf(std::string(kSweepKindsHead) + kSerialSteps + "sweep: {parameter: seed, values: [1, 2]}\n"),
            "s.yaml:6:29: expected no `${value}` in `steps[1].serial_write` (only a sweep fills it in: `sweep: "
            "{parameter: \"steps[1].serial_write\", values: [...]}`), got \"gp ${value} 0 ${value}\\n\"");
}

TEST_F(SweepKindsLoaderTest, SerialSweepNeedsATemplateStep) {
  const std::string head = std::string(kSweepKindsHead) + kSerialSteps;
  EXPECT_EQ(ErrorOf(head + "sweep: {parameter: \"steps[0].serial_write\", values: [1, 2]}\n"),
            "s.yaml:7:20: expected `steps[0]` to be a serial_write step for `sweep.parameter`, got another action");
  EXPECT_EQ(ErrorOf(head + "sweep: {parameter: \"steps[2].serial_write\", values: [1, 2]}\n"),
            "s.yaml:7:20: expected a step index below 2 (the scenario's steps) in `sweep.parameter`, got "
            "steps[2].serial_write");
  EXPECT_EQ(ErrorOf(std::string(kSweepKindsHead) + "steps:\n  - {at: 1 s, serial_write: \"st\\n\"}\n" +
                    "sweep: {parameter: \"steps[0].serial_write\", values: [1, 2]}\n"),
            "s.yaml:6:20: expected a `${value}` in `steps[0].serial_write` for the sweep to fill, got \"st\\n\"");
  EXPECT_EQ(ErrorOf(head + "sweep: {parameter: \"steps[1].serial_write\", values: [1, [2]]}\n"),
            "s.yaml:7:57: expected a text for `sweep.values[1]`, got a list");
}

TEST_F(SweepKindsLoaderTest, SeedsMustBeWhole) {
  EXPECT_EQ(ErrorOf(std::string(kSweepKindsHead) + "sweep: {parameter: seed, values: [1, 2.5]}\n"),
            "s.yaml:4:38: expected a whole number from 0 to 18446744073709551615 for `sweep.values[1]`, got `2.5`");
}

TEST_F(SweepKindsLoaderTest, FirmwareMustExistAndRunFirmware) {
  EXPECT_EQ(
      ErrorOf(std::string(kSweepKindsHead) + "sweep: {parameter: firmware, values: [fw/hello.elf, fw/gone.elf]}\n"),
      "s.yaml:4:53: expected an existing firmware file (ELF or HEX) relative to the scenario for "
      "`sweep.values[1]`, got `fw/gone.elf` (no file " +
          (dir_ / "fw" / "gone.elf").string() + ")");
  std::ofstream(dir_ / "fw" / "junk.elf") << "not an ELF";
  EXPECT_EQ(
      ErrorOf(std::string(kSweepKindsHead) + "sweep: {parameter: firmware, values: [fw/junk.elf, fw/hello.elf]}\n")
          .rfind("s.yaml:4:39: expected an ATmega2560 ELF or Intel HEX file for `sweep.values[0]`, got "
                 "`fw/junk.elf` (",
                 0),
      0u);
  EXPECT_EQ(ErrorOf("name: m\ncontroller: model\nduration: 5 s\nmodel: {gains: {kp_angle: 1}}\n"
                    "sweep: {parameter: firmware, values: [a.elf, b.elf]}\n"),
            "s.yaml:5:20: expected a firmware scenario for `sweep.parameter: firmware`, got `controller: model` (it "
            "runs no firmware)");
  LoadOptions options;
  options.firmware_override = dir_ / "fw" / "hello.hex";
  EXPECT_THROW(LoadScenario(Write(std::string(kSweepKindsHead) +
                                  "sweep: {parameter: firmware, values: [fw/hello.elf, fw/hello.hex]}\n"),
                            options),
               InputError)
      << "--firmware would be lost";
}

TEST_F(SweepKindsLoaderTest, TrendsAndLimitsNeedNumbers) {
  EXPECT_EQ(ErrorOf(std::string(kSweepKindsHead) +
                    "sweep: {parameter: seed, values: [1, 2], expect: [{metric: overshoot, trend: increasing}]}\n"),
            "s.yaml:4:50: expected numeric `sweep.values` for the sweep's trends and limits (`expect`), got "
            "`sweep.values[0]` `1` (a seed is no magnitude)");
  EXPECT_EQ(ErrorOf(std::string(kSweepKindsHead) + "sweep: {parameter: firmware, values: [fw/hello.elf, fw/hello.hex], "
                                                   "expect: [{outcome: completed, up_to: [1, 2]}]}\n"),
            "s.yaml:4:76: expected numeric `sweep.values` for the sweep's trends and limits (`expect`), got "
            "`sweep.values[0]` `fw/hello.elf`");
  EXPECT_EQ(ErrorOf(std::string(kSweepKindsHead) + kSerialSteps +
                    "sweep: {parameter: \"steps[1].serial_write\", values: [1, fast], "
                    "expect: [{metric: overshoot, trend: increasing}]}\n"),
            "s.yaml:7:72: expected numeric `sweep.values` for the sweep's trends and limits (`expect`), got "
            "`sweep.values[1]` `fast`");
}

TEST_F(SweepKindsLoaderTest, MonteCarloDrawsOnlyNumbers) {
  EXPECT_EQ(ErrorOf(std::string(kSweepKindsHead) + "monte_carlo:\n  runs: 4\n  parameters:\n"
                                                   "    - {parameter: seed, choice: [1, 2]}\n"),
            "s.yaml:7:19: expected a numeric parameter for `monte_carlo.parameters[0].parameter` (a Monte Carlo "
            "gives each run its own seed; firmware files and serial text are `sweep:`'s to vary), got `seed`");
  EXPECT_EQ(ErrorOf(std::string(kSweepKindsHead) + kSerialSteps + "monte_carlo:\n  runs: 4\n"),
            "s.yaml:6:29: expected no `${value}` in `steps[1].serial_write` (only a sweep fills it in: `sweep: "
            "{parameter: \"steps[1].serial_write\", values: [...]}`), got \"gp ${value} 0 ${value}\\n\"");
}

}  // namespace
}  // namespace cosim
