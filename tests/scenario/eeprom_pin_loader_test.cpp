// The loader's `eeprom:` section and `pin` steps: what a good file gives, and
// the one-line error (file:line:column) for each bad input.
#include <gtest/gtest.h>

#include <fstream>

#include "cosim/scenario_loader.h"
#include "fixture_path.h"
#include "scenario_dir_test.h"
#include "scenario_text.h"

namespace cosim {
namespace {

namespace fs = std::filesystem;

using EepromPinLoader = test::ScenarioDirTest;

constexpr const char* kElf = "name: t\nfirmware: fw/hello.elf\nduration: 10 s\n";
constexpr const char* kHex = "name: t\nfirmware: fw/hello.hex\nduration: 10 s\n";

TEST_F(EepromPinLoader, EepromDefaultsToErasedAndNotKept) {
  const Scenario s = Load(kElf);
  EXPECT_EQ(s.eeprom.initial, EepromConfig::Initial::kErased);
  EXPECT_TRUE(s.eeprom.keep_file.empty());
}

TEST_F(EepromPinLoader, EepromInitialFirmwareAndKeepRelativeToTheScenario) {
  const Scenario s = Load(std::string(kHex) + "eeprom: {initial: firmware, keep: board.bin}\n");
  EXPECT_EQ(s.eeprom.initial, EepromConfig::Initial::kFirmware);
  EXPECT_EQ(s.eeprom.keep_file, (dir_ / "board.bin").lexically_normal());
  EXPECT_EQ(Load(std::string(kElf) + "eeprom: {initial: elf}\n").eeprom.initial, EepromConfig::Initial::kFirmware);
}

TEST_F(EepromPinLoader, EepromInitialElfWithAHexNamesFirmware) {
  EXPECT_EQ(ErrorOf(std::string(kHex) + "eeprom: {initial: elf}\n"),
            "s.yaml:4:19: expected `firmware` for `eeprom.initial` with a HEX firmware (its records at 0x810000), "
            "got `elf`");
}

TEST_F(EepromPinLoader, EepromInitialFileIsReadAtLoad) {
  std::ofstream(dir_ / "image.bin") << std::string(4096, '\xff');
  const Scenario s = Load(std::string(kElf) + "eeprom: {initial: image.bin}\n");
  EXPECT_EQ(s.eeprom.initial, EepromConfig::Initial::kFile);
  EXPECT_EQ(s.eeprom.initial_file, (dir_ / "image.bin").lexically_normal());
  std::ofstream(dir_ / "short.bin") << "xy";
  const std::string e = ErrorOf(std::string(kElf) + "eeprom: {initial: short.bin}\n");
  EXPECT_EQ(e.rfind("s.yaml:4:19: expected `erased`, `firmware` or an EEPROM file", 0), 0u) << e;
  EXPECT_NE(e.find("got 2 bytes"), std::string::npos) << e;
  EXPECT_NE(ErrorOf(std::string(kElf) + "eeprom: {initial: none.bin}\n").find("EEPROM file not found"),
            std::string::npos);
}

TEST_F(EepromPinLoader, EepromKeepBesideAScenarioNamedWithoutADirectory) {
  Write(std::string(kElf) + "eeprom: {keep: board.bin}\n");
  const fs::path before = fs::current_path();
  fs::current_path(dir_);
  Scenario s;
  EXPECT_NO_THROW(s = LoadScenario("s.yaml"));
  fs::current_path(before);
  EXPECT_EQ(s.eeprom.keep_file, fs::path("board.bin"));
}

TEST_F(EepromPinLoader, EepromKeepNeedsAnExistingDirectory) {
  EXPECT_EQ(ErrorOf(std::string(kElf) + "eeprom: {keep: no/such/dir.bin}\n"),
            "s.yaml:4:16: expected a file in an existing directory, relative to the scenario, for `eeprom.keep`, got "
            "`no/such/dir.bin`");
}

TEST_F(EepromPinLoader, EepromKeepWithASweepIsRefused) {
  const std::string e = ErrorOf(std::string(kElf) +
                                "eeprom: {keep: board.bin}\n"
                                "sweep: {parameter: plant.cart_mass, values: [0.5 kg, 0.6 kg]}\n");
  EXPECT_EQ(e,
            "s.yaml:4:16: expected no `eeprom.keep` in a scenario with `sweep` (its runs would write one file at "
            "once), got one");
}

TEST_F(EepromPinLoader, EepromUnknownKeyAndModelRunsAreRefused) {
  EXPECT_NE(ErrorOf(std::string(kElf) + "eeprom: {inital: erased}\n").find("inital"), std::string::npos);
  const std::string model =
      "name: t\nduration: 1 s\ncontroller: model\nmodel: {gains: {kp_angle: 1, n_angle: 100, n_pos: 100}}\n"
      "eeprom: {initial: erased}\n";
  EXPECT_NE(ErrorOf(model).find("expected no `eeprom` with `controller: model`"), std::string::npos) << ErrorOf(model);
}

TEST_F(EepromPinLoader, PinStepReadsPinLevelDurationAndBounce) {
  const Scenario s = Load(std::string(kElf) +
                          "steps:\n  - {at: 1 s, pin: {pin: 30, level: low, for: 100 ms, bounce: 5 ms}}\n"
                          "  - {at: 2 s, pin: {pin: A3, level: high}}\n");
  ASSERT_EQ(s.steps.size(), 2u);
  const auto& p = std::get<PinStep>(s.steps[0].action);
  EXPECT_EQ(p.pin.port, 'C');
  EXPECT_EQ(p.pin.bit, 7);
  EXPECT_EQ(p.pin.arduino_pin, 30);
  EXPECT_FALSE(p.level);
  EXPECT_DOUBLE_EQ(p.duration_s, 0.1);
  EXPECT_DOUBLE_EQ(p.bounce_s, 0.005);
  const auto& q = std::get<PinStep>(s.steps[1].action);
  EXPECT_TRUE(q.level);
  EXPECT_EQ(q.duration_s, 0.0) << "no `for`: held for the rest of the run";
  EXPECT_EQ(q.pin.port, 'F');
}

TEST_F(EepromPinLoader, PinStepOnAWiredPinIsRefused) {
  EXPECT_EQ(ErrorOf(std::string(kElf) + "steps:\n  - {at: 1 s, pin: {pin: 2, level: low}}\n"),
            "s.yaml:5:26: expected a pin no rig signal uses for `steps[0].pin.pin`, got pin 2 (wiring.encoder_a)");
}

TEST_F(EepromPinLoader, PinStepBadValuesAreRefused) {
  EXPECT_NE(ErrorOf(std::string(kElf) + "steps:\n  - {at: 1 s, pin: {pin: 0, level: low}}\n")
                .find("a pin other than 0 and 1"),
            std::string::npos);
  EXPECT_NE(ErrorOf(std::string(kElf) + "steps:\n  - {at: 1 s, pin: {pin: 30, level: down}}\n").find("low"),
            std::string::npos);
  EXPECT_NE(ErrorOf(std::string(kElf) + "steps:\n  - {at: 1 s, pin: {pin: 30, level: low, for: 2 ms, bounce: 5 ms}}\n")
                .find("a bounce shorter than the press"),
            std::string::npos);
  EXPECT_NE(ErrorOf(std::string(kElf) + "steps:\n  - {at: 1 s, pin: {level: low}}\n").find("pin"), std::string::npos);
}

TEST_F(EepromPinLoader, ModelRunRejectsPinSteps) {
  const std::string model =
      "name: t\nduration: 1 s\ncontroller: model\nmodel: {gains: {kp_angle: 1, n_angle: 100, n_pos: 100}}\n"
      "steps:\n  - {at: 0.5 s, pin: {pin: 30, level: low}}\n";
  const std::string e = ErrorOf(model);
  EXPECT_NE(e.find("got `pin` (it needs firmware)"), std::string::npos) << e;
}

}  // namespace
}  // namespace cosim
