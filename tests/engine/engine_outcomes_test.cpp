// Each way a run can end is its own outcome, with the cycle, PC and symbol of
// the firmware where it happened (the faults fixture fails on command).
#include <gtest/gtest.h>

#include "cosim/engine.h"
#include "engine_test_util.h"
#include "fixture_path.h"

namespace cosim {
namespace {

constexpr double kCommandAt_s = 0.2;

RunResult RunFault(const std::string& command, double duration_s = 1.5, EngineOptions options = {}) {
  Scenario s = test::FirmwareScenario(test::FixtureElf("faults"), duration_s);
  s.steps.push_back(test::At(kCommandAt_s, SerialWriteStep{command}));
  Engine engine(s, options);
  return engine.Run();
}

double AtSeconds(const FirmwareSite& site) { return ToSeconds(site.cycle, test::kFcpuHz); }

TEST(EngineOutcomes, CompletedRunReachesTheEndTime) {
  const RunResult r = RunFault("", 0.5);
  EXPECT_EQ(r.outcome, Outcome::kCompleted) << r.detail;
  EXPECT_EQ(OutcomeName(r.outcome), "completed");
  EXPECT_EQ(r.simulated.count, 8'000'000u);
  EXPECT_EQ(r.samples.size(), 501u) << "one sample per ms, both ends included";
  EXPECT_NE(SerialText(r.serial_from_firmware).find("alive 400"), std::string::npos);
  EXPECT_FALSE(r.encoder_check.available) << "the fixture has no encoder counter";
}

TEST(EngineOutcomes, JumpPastTheCodeIsACrash) {
  const RunResult r = RunFault("j");
  ASSERT_EQ(r.outcome, Outcome::kCrashed) << r.detail;
  // Refused at the EICALL itself (simavr patch 0044), which names its target.
  EXPECT_EQ(r.detail.rfind("eicall to 0x1E000 outside the code (0x00000-0x", 0), 0u) << r.detail;
  ASSERT_TRUE(r.site);
  EXPECT_LT(r.site->pc_byte_address, 0x1E000u);
  EXPECT_EQ(r.site->symbol.find("beyond the code"), std::string::npos) << r.site->symbol;
  EXPECT_GT(AtSeconds(*r.site), kCommandAt_s);
  EXPECT_LT(AtSeconds(*r.site), kCommandAt_s + 0.01);
}

TEST(EngineOutcomes, RunawayRecursionOverflowsTheStack) {
  const RunResult r = RunFault("r");
  ASSERT_EQ(r.outcome, Outcome::kCrashed) << r.detail;
  EXPECT_EQ(r.detail, "stack overflowed into the static data (.data/.bss)");
  ASSERT_TRUE(r.site);
  EXPECT_EQ(r.site->symbol.rfind("_Z7Recurseh+", 0), 0u) << r.site->symbol;
}

TEST(EngineOutcomes, InvalidOpcodeIsACrashAtItsAddress) {
  const RunResult r = RunFault("o");
  ASSERT_EQ(r.outcome, Outcome::kCrashed) << r.detail;
  EXPECT_EQ(r.detail, "invalid opcode");
  ASSERT_TRUE(r.site);
  EXPECT_NE(r.site->symbol.find("+0x"), std::string::npos) << r.site->symbol;
  EXPECT_LT(AtSeconds(*r.site), kCommandAt_s + 0.01);
}

TEST(EngineOutcomes, TightLoopWithInterruptsOffIsAHangAfterTheTimeout) {
  const RunResult r = RunFault("h");
  ASSERT_EQ(r.outcome, Outcome::kHung) << r.detail;
  EXPECT_EQ(r.detail, "no activity for hang_timeout, interrupts disabled");
  ASSERT_TRUE(r.site);
  // Scenario default hang_timeout_s = 0.5, counted from the last byte of "fail h".
  EXPECT_NEAR(AtSeconds(*r.site), kCommandAt_s + 0.5, 0.01);
  EXPECT_NE(r.site->symbol.find("+0x"), std::string::npos) << r.site->symbol;
}

TEST(EngineOutcomes, SleepWithInterruptsOffIsAHangAtOnce) {
  const RunResult r = RunFault("s");
  ASSERT_EQ(r.outcome, Outcome::kHung) << r.detail;
  EXPECT_EQ(r.detail, "asleep with interrupts disabled");
  ASSERT_TRUE(r.site);
  EXPECT_LT(AtSeconds(*r.site), kCommandAt_s + 0.01);
}

TEST(EngineOutcomes, WatchdogResetStopsTheRunAndIsCounted) {
  const RunResult r = RunFault("w");
  ASSERT_EQ(r.outcome, Outcome::kWatchdogReset) << r.detail;
  EXPECT_EQ(r.watchdog_resets, 1u);
  ASSERT_TRUE(r.site);
  // WDTO_15MS: 2048 cycles of the 128 kHz watchdog oscillator = 16 ms.
  EXPECT_NEAR(AtSeconds(*r.site), kCommandAt_s + 0.016, 0.003);
}

TEST(EngineOutcomes, RunCanContinueThroughAWatchdogReset) {
  EngineOptions options;
  options.stop_on_watchdog_reset = false;
  const RunResult r = RunFault("w", 0.6, options);
  EXPECT_EQ(r.outcome, Outcome::kCompleted) << r.detail;
  EXPECT_EQ(r.watchdog_resets, 1u);
  const std::string text = SerialText(r.serial_from_firmware);
  const auto first = text.find("faults\r\n");
  ASSERT_NE(first, std::string::npos);
  EXPECT_NE(text.find("faults\r\n", first + 1), std::string::npos) << "the firmware boots again:\n" << text;
  EXPECT_NE(text.find("alive", text.find("faults\r\n", first + 1)), std::string::npos) << text;
}

TEST(EngineOutcomes, WallClockLimit) {
  Scenario s = test::FirmwareScenario(test::FixtureElf("faults"), 1000.0);
  s.wall_clock_limit_s = 0.2;
  EngineOptions options;
  options.keep_samples = false;
  Engine engine(s, options);
  const RunResult r = engine.Run();
  EXPECT_EQ(r.outcome, Outcome::kWallClockLimit) << r.detail;
  EXPECT_GE(r.wall_s, 0.2);
  EXPECT_LT(r.wall_s, 0.4);
}

}  // namespace
}  // namespace cosim
