// `pin` steps press an input like a person at a button (input_switch.h). The
// button_count fixture polls pin 30 (pull-up, button to ground) and prints
// "raw <r> debounced <d>": raw counts every high-to-low change, debounced
// only presses that stayed low for 20 ms.
#include <gtest/gtest.h>

#include <regex>

#include "cosim/engine.h"
#include "engine_test_util.h"
#include "fixture_path.h"

namespace cosim {
namespace {

constexpr PinRef kButton{'C', 7, 30};

struct Counts {
  int raw = -1;
  int debounced = -1;
  std::string serial;
};

Counts RunPresses(int presses, double bounce_s, std::uint64_t seed = 1) {
  Scenario s = test::FirmwareScenario(test::FixtureElf("button_count"), 0.2 + 0.2 * presses);
  s.seed = seed;
  for (int i = 0; i < presses; ++i) {
    s.steps.push_back(test::At(0.1 + 0.2 * i, PinStep{kButton, false, 0.1, bounce_s}));
  }
  Engine engine(s);
  const RunResult r = engine.Run();
  EXPECT_EQ(r.outcome, Outcome::kCompleted) << r.detail;
  Counts c;
  for (const auto& b : r.serial_from_firmware) c.serial.push_back(char(b.value));
  const std::regex line("raw (\\d+) debounced (\\d+)");
  for (auto it = std::sregex_iterator(c.serial.begin(), c.serial.end(), line); it != std::sregex_iterator(); ++it) {
    c.raw = std::stoi((*it)[1]);
    c.debounced = std::stoi((*it)[2]);
  }
  return c;
}

TEST(InputSwitch, CleanPressesCountOnceEach) {
  const Counts c = RunPresses(3, 0.0);
  EXPECT_EQ(c.raw, 3) << c.serial;
  EXPECT_EQ(c.debounced, 3) << c.serial;
}

TEST(InputSwitch, NoStepMeansTheButtonRestsHigh) {
  const Counts c = RunPresses(0, 0.0);
  EXPECT_EQ(c.raw, -1) << "no count printed: " << c.serial;
  EXPECT_NE(c.serial.find("ready"), std::string::npos);
}

TEST(InputSwitch, BounceFoolsTheRawCountNotTheDebouncedOne) {
  const Counts c = RunPresses(3, 0.005);
  EXPECT_GT(c.raw, 3 + 3) << "every press and release bounces at least once: " << c.serial;
  EXPECT_EQ(c.debounced, 3) << c.serial;
}

TEST(InputSwitch, BounceIsDeterministicPerSeed) {
  const Counts a = RunPresses(3, 0.005, 7);
  const Counts b = RunPresses(3, 0.005, 7);
  EXPECT_EQ(a.raw, b.raw);
  EXPECT_EQ(a.serial, b.serial);
  // Another seed draws other bursts; over 3 seeds some raw count differs.
  const Counts c = RunPresses(3, 0.005, 8);
  const Counts d = RunPresses(3, 0.005, 9);
  EXPECT_TRUE(a.raw != c.raw || a.raw != d.raw) << a.raw << " " << c.raw << " " << d.raw;
}

TEST(InputSwitch, HeldForTheRestOfTheRunCountsOnce) {
  Scenario s = test::FirmwareScenario(test::FixtureElf("button_count"), 0.3);
  s.steps.push_back(test::At(0.1, PinStep{kButton, false, 0.0, 0.0}));
  Engine engine(s);
  const RunResult r = engine.Run();
  std::string serial;
  for (const auto& b : r.serial_from_firmware) serial.push_back(char(b.value));
  EXPECT_NE(serial.find("raw 1 debounced 1"), std::string::npos) << serial;
  EXPECT_EQ(serial.find("raw 2"), std::string::npos) << serial;
}

TEST(InputSwitch, OnePinPressedAtBothLevelsIsRefused) {
  Scenario s = test::FirmwareScenario(test::FixtureElf("button_count"), 0.3);
  s.steps.push_back(test::At(0.1, PinStep{kButton, false, 0.01, 0.0}));
  s.steps.push_back(test::At(0.2, PinStep{kButton, true, 0.01, 0.0}));
  EXPECT_THROW(Engine engine(s), std::invalid_argument);
}

TEST(InputSwitch, ASensorPinCannotBePressed) {
  Scenario s = test::FirmwareScenario(test::FixtureElf("button_count"), 0.3);
  s.steps.push_back(test::At(0.1, PinStep{s.wiring.encoder_a, false, 0.01, 0.0}));
  EXPECT_THROW(Engine engine(s), std::invalid_argument);
}

}  // namespace
}  // namespace cosim
