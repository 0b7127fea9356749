// The hang rule (fault_monitor.h, README "When a run is hung") on real
// firmware: healthy firmware that spins, sleeps or floods the UART for longer
// than hang_timeout (0.5 s) is alive; true hangs are hung at the exact time
// the rule gives, with the reason.
#include <gtest/gtest.h>

#include <string>

#include "cosim/engine.h"
#include "engine_test_util.h"
#include "fixture_path.h"

namespace cosim {
namespace {

constexpr double kHangTimeout_s = 0.5;  // Scenario's default

RunResult RunFixture(const std::string& name, double duration_s, std::vector<TimedStep> steps = {},
                     EngineOptions options = {}) {
  Scenario s = test::FirmwareScenario(test::FixtureElf(name), duration_s);
  s.steps = std::move(steps);
  Engine engine(s, options);  // keeps the serial bytes the checks read
  RunResult r = engine.Run();
  return r;
}

double ReadAfter(const std::string& name, double duration_s, const std::string& variable) {
  Scenario s = test::FirmwareScenario(test::FixtureElf(name), duration_s);
  EngineOptions options;
  options.keep_samples = false;
  Engine engine(s, options);
  const RunResult r = engine.Run();
  EXPECT_EQ(r.outcome, Outcome::kCompleted) << r.detail;
  return test::ReadVariable(engine.avr(), variable);
}

double SiteSeconds(const RunResult& r) { return r.site ? ToSeconds(r.site->cycle, test::kFcpuHz) : -1.0; }

// --- alive ------------------------------------------------------------------

TEST(HangRule, EmptyMainLoopWithATimerInterruptDoingTheWorkIsAlive) {
  // 2 s of `for (;;) {}` in main(): the old rule called this hung at 0.5 s.
  const double ticks = ReadAfter("isr_only_loop", 2.0, "ticks:u32");
  EXPECT_GE(ticks, 1999.0);  // one compare match per ms
  EXPECT_LE(ticks, 2000.0);
}

TEST(HangRule, IdleSleepWokenByATimerIsAlive) {
  Scenario s = test::FirmwareScenario(test::FixtureElf("idle_sleep_timer"), 2.0);
  Engine engine(s);
  const RunResult r = engine.Run();
  ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.detail;
  const double overflows = test::ReadVariable(engine.avr(), "overflows:u32");
  EXPECT_EQ(overflows, 122.0);  // 2 s / (1024 * 256 / 16 MHz = 16.384 ms)
  EXPECT_EQ(test::ReadVariable(engine.avr(), "wakes:u32"), overflows) << "each overflow ends one sleep";
}

TEST(HangRule, ArduinoSleepIdleFixtureIsAlive) {
  const RunResult r = RunFixture("sleep_idle", 1.5);
  EXPECT_EQ(r.outcome, Outcome::kCompleted) << r.detail;
}

TEST(HangRule, ArduinoMicrosMillisFixtureIsAlive) {
  const RunResult r = RunFixture("micros_millis", 2.1);
  EXPECT_EQ(r.outcome, Outcome::kCompleted) << r.detail;
  EXPECT_EQ(SplitLines(r.serial_from_firmware, false).size(), 2u) << SerialText(r.serial_from_firmware);
}

TEST(HangRule, PollingUartEchoFedMoreOftenThanTheTimeoutIsAlive) {
  std::vector<TimedStep> steps;
  std::string sent;
  for (int i = 0; i < 5; ++i) {
    const std::string line = "ping " + std::to_string(i) + "\n";
    steps.push_back(test::At(0.1 + 0.3 * i, SerialWriteStep{line}));
    sent += line;
  }
  const RunResult r = RunFixture("uart_poll_echo", 1.6, steps);
  EXPECT_EQ(r.outcome, Outcome::kCompleted) << r.detail;
  EXPECT_EQ(SerialText(r.serial_from_firmware), sent);
}

TEST(HangRule, UartFloodWithInterruptsOffIsAlive) {
  const RunResult r = RunFixture("uart_flood", 1.0);
  ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.detail;
  // 117647 baud, 10 bits a frame: 1360 cycles a byte, back to back.
  const double expected = 16e6 / 1360.0;
  EXPECT_NEAR(double(r.serial_from_firmware.size()), expected, 2.0);
  const std::string text = SerialText(r.serial_from_firmware);
  EXPECT_EQ(text.substr(0, 30), "ABCDEFGHIJKLMNOPQRSTUVWXYZABCD");
}

// --- the watchdog loop --------------------------------------------------------

TEST(HangRule, WatchdogLoopStopsAtTheFirstResetByDefault) {
  const RunResult r = RunFixture("watchdog_loop", 1.0);
  ASSERT_EQ(r.outcome, Outcome::kWatchdogReset) << r.detail;
  EXPECT_EQ(r.watchdog_resets, 1u);
  // WDTO_15MS: 2048 cycles of the 128 kHz watchdog oscillator = 16 ms after it is armed.
  EXPECT_NEAR(SiteSeconds(r), 0.016, 0.0002);
  EXPECT_EQ(SerialText(r.serial_from_firmware), "boot 0\r\n");
}

TEST(HangRule, WatchdogLoopRebootsEvery16MsAndIsNeverHung) {
  EngineOptions options;
  options.stop_on_watchdog_reset = false;
  const RunResult r = RunFixture("watchdog_loop", 1.0, {}, options);
  ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.detail;
  ASSERT_GE(r.watchdog_reset_sites.size(), 2u);
  EXPECT_EQ(r.watchdog_resets, r.watchdog_reset_sites.size());
  const double period_s = ToSeconds(r.watchdog_reset_sites[1].cycle - r.watchdog_reset_sites[0].cycle, test::kFcpuHz);
  EXPECT_NEAR(period_s, 0.016, 0.0002);  // 16 ms from the boot's WDR
  const double first_s = ToSeconds(r.watchdog_reset_sites[0].cycle, test::kFcpuHz);
  EXPECT_EQ(r.watchdog_resets, 1 + std::uint64_t((1.0 - first_s) / period_s));
  const std::string text = SerialText(r.serial_from_firmware);
  EXPECT_EQ(text.rfind("boot 0\r\nboot 1\r\nboot 2\r\n", 0), 0u) << text;
  EXPECT_NE(text.find("boot " + std::to_string(r.watchdog_resets) + "\r\n"), std::string::npos) << text;
}

// --- true hangs ---------------------------------------------------------------

TEST(HangRule, SpinWithInterruptsDisabledIsHungTheTimeoutAfterTheLastPinChange) {
  const RunResult r = RunFixture("hang_cli_spin", 2.0);
  ASSERT_EQ(r.outcome, Outcome::kHung) << r.detail;
  EXPECT_EQ(r.detail, "no activity for hang_timeout, interrupts disabled");
  // The tenth toggle of PB7 is at 90 ms.
  EXPECT_NEAR(SiteSeconds(r), 0.090 + kHangTimeout_s, 0.002);
  ASSERT_TRUE(r.site);
  EXPECT_EQ(r.site->symbol.rfind("main+", 0), 0u) << r.site->symbol;
}

TEST(HangRule, SleepWithInterruptsDisabledIsHungAtOnce) {
  const RunResult r = RunFixture("hang_sleep_cli", 2.0);
  ASSERT_EQ(r.outcome, Outcome::kHung) << r.detail;
  EXPECT_EQ(r.detail, "asleep with interrupts disabled");
  EXPECT_NEAR(SiteSeconds(r), 0.050, 0.001);
}

TEST(HangRule, SleepWithEverySourceMaskedIsHungAtOnce) {
  const RunResult r = RunFixture("hang_sleep_masked", 2.0);
  ASSERT_EQ(r.outcome, Outcome::kHung) << r.detail;
  EXPECT_EQ(r.detail, "asleep with no interrupt source enabled to wake it");
  // The 25th overflow at 25 * 4.096 ms; the next engine wake sees the sleep.
  EXPECT_GE(SiteSeconds(r), 0.1024);
  EXPECT_LT(SiteSeconds(r), 0.1024 + 0.002);
}

TEST(HangRule, LongLoopWithEverySourceMaskedIsHungTheTimeoutAfterTheLastInterrupt) {
  const RunResult r = RunFixture("hang_masked_spin", 2.0);
  ASSERT_EQ(r.outcome, Outcome::kHung) << r.detail;
  EXPECT_EQ(r.detail, "no activity for hang_timeout, no interrupt source enabled");
  EXPECT_NEAR(SiteSeconds(r), 0.1024 + kHangTimeout_s, 0.002);
}

TEST(HangRule, HandlerThatNeverReturnsIsStuckEvenWhileItTogglesAPin) {
  const RunResult r = RunFixture("hang_in_isr", 2.0);
  ASSERT_EQ(r.outcome, Outcome::kHung) << r.detail;
  EXPECT_EQ(r.detail, "stuck inside an interrupt handler");
  // The 100th compare match, at 100 ms, never returns.
  EXPECT_NEAR(SiteSeconds(r), 0.100 + kHangTimeout_s, 0.002);
  ASSERT_TRUE(r.site);
  EXPECT_EQ(r.site->symbol.rfind("__vector_17", 0), 0u) << r.site->symbol;
}

TEST(HangRule, PollingWaitThatSeesNothingForTheTimeoutIsHung) {
  // The rule is about what can be observed: a wait that polls a register,
  // with no interrupt and no output, looks exactly like a dead CPU (raise
  // hang_timeout for firmware that waits longer in silence).
  const RunResult r = RunFixture("uart_poll_echo", 2.0, {test::At(0.1, SerialWriteStep{"x"})});
  ASSERT_EQ(r.outcome, Outcome::kHung) << r.detail;
  EXPECT_EQ(r.detail, "no activity for hang_timeout, interrupts disabled");
  ASSERT_EQ(r.serial_from_firmware.size(), 1u);
  const double echoed_s = ToSeconds(r.serial_from_firmware[0].cycle, test::kFcpuHz);
  EXPECT_NEAR(SiteSeconds(r), echoed_s + kHangTimeout_s, 0.002);
}

TEST(HangRule, HangTimeoutIsTheScenarios) {
  Scenario s = test::FirmwareScenario(test::FixtureElf("hang_cli_spin"), 2.0);
  s.hang_timeout_s = 0.2;
  Engine engine(s);
  const RunResult r = engine.Run();
  ASSERT_EQ(r.outcome, Outcome::kHung) << r.detail;
  EXPECT_NEAR(SiteSeconds(r), 0.090 + 0.2, 0.002);
}

}  // namespace
}  // namespace cosim
