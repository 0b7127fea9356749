// External interrupts in the low level sense, ATmega2560 datasheet 15.0
// and 15.2.1-15.2.4: "If enabled, a level triggered interrupt will generate
// an interrupt request as long as the pin is held low"; INTF7:0 "are always
// cleared when INT7:0 are configured as level interrupt"; after the sense
// is changed to "any change" only edges request the interrupt.
//
// Fixture extint_level: INT4 (PE4) in level mode, enabled; PA0 read in
// setup() selects a counting ISR (low) or a one-shot ISR that switches INT4
// to "any change" (high). Counters level_isr_runs / change_isr_runs in SRAM.
#include <gtest/gtest.h>

#include <cstdint>

#include "core_probes.h"
#include "cosim/avr.h"
#include "fixture_path.h"
#include "simavr_probes/atmega2560.h"
#include "simavr_probes/cycle_timer_pool.h"

namespace cosim::test {
namespace {

using namespace simavr_probes::atmega2560;
using simavr_probes::ActiveCycleTimers;

constexpr std::uint64_t kSetupDoneAt10msCycle = kFcpuHz / 100;  // 10 ms: setup() has long finished
constexpr std::uint64_t kHoldCycles = 10'000;
// Entry 5 + JMP 3 + RETI 5 + one main-program instruction is the shortest
// possible ISR round trip; the compiled ISR adds its pushes, counting and pops.
constexpr std::uint64_t kMinRoundTripCycles = 5 + 3 + 5 + 1;
constexpr std::uint64_t kMaxRoundTripCycles = 200;

struct LevelRun {
  Avr avr;
  ElfSymbols symbols;
  explicit LevelRun(bool one_shot)
      : avr(FixtureElf("extint_level")), symbols(ElfSymbols::Read(FixtureElf("extint_level"))) {
    avr.DrivePin('A', 0, one_shot);
    avr.DrivePin('E', 4, true);
    avr.RunUntil(Cycles{kSetupDoneAt10msCycle});
  }
  std::uint32_t level_runs() const { return ReadSramU16(avr, symbols, "level_isr_runs"); }
  std::uint32_t change_runs() const { return ReadSramU16(avr, symbols, "change_isr_runs"); }
  void HoldPin(bool level, std::uint64_t cycles) {
    avr.DrivePin('E', 4, level);
    avr.RunUntil(avr.cycle() + Cycles{cycles});
  }
};

TEST(ExtintLevel, IsrRepeatsWhileThePinIsLowAndStopsWhenItRises) {
  LevelRun run(/*one_shot=*/false);
  ASSERT_EQ(run.level_runs(), 0u) << "no request while the pin is high";

  run.HoldPin(false, kHoldCycles / 2);
  EXPECT_EQ(run.avr.raw()->data[kEifr] & (1 << 4), 0) << "INTF4 reads 0 in level mode";
  run.avr.RunUntil(run.avr.cycle() + Cycles{kHoldCycles / 2});
  const std::uint32_t while_low = run.level_runs();
  EXPECT_GE(while_low, kHoldCycles / kMaxRoundTripCycles) << "the ISR repeats while the pin is held low";
  EXPECT_LE(while_low, kHoldCycles / kMinRoundTripCycles);

  run.HoldPin(true, 200);  // a request in flight when the pin rises may still be served
  const std::uint32_t after_release = run.level_runs();
  EXPECT_LE(after_release - while_low, 1u);
  run.HoldPin(true, kHoldCycles);
  EXPECT_EQ(run.level_runs(), after_release) << "no request once the pin is high";
  EXPECT_EQ(run.change_runs(), 0u);
  EXPECT_TRUE(run.avr.FidelityErrors().empty()) << run.avr.FidelityErrors().front();
}

TEST(ExtintLevel, AfterSwitchingToAnyChangeOnlyEdgesInterrupt) {
  LevelRun run(/*one_shot=*/true);
  const int timers_idle = ActiveCycleTimers(run.avr.raw());

  run.HoldPin(false, kHoldCycles);
  EXPECT_EQ(run.level_runs(), 1u) << "the level ISR ran once, then switched INT4 to any change";
  EXPECT_EQ(run.change_runs(), 0u) << "a pin held low is no edge";
  EXPECT_EQ(ActiveCycleTimers(run.avr.raw()), timers_idle) << "nothing polls the pin held low";

  run.HoldPin(true, kHoldCycles);
  run.HoldPin(false, kHoldCycles);
  run.HoldPin(true, kHoldCycles);
  EXPECT_EQ(run.change_runs(), 3u) << "one ISR per edge";
  EXPECT_EQ(run.level_runs(), 1u);
  EXPECT_TRUE(run.avr.FidelityErrors().empty()) << run.avr.FidelityErrors().front();
}

TEST(ExtintLevel, MaskedLevelInterruptDoesNotPollOrFire) {
  // Reset-default low level sense, INT4 not enabled (as before any
  // attachInterrupt): a pin held low must neither run a timer nor an ISR.
  Avr avr(FixtureElf("int4_latency"));  // enables INT4 in "any change" mode only
  const int timers_before = ActiveCycleTimers(avr.raw());
  avr.DrivePin('E', 4, true);
  avr.DrivePin('E', 4, false);  // low from reset on, before setup() runs
  EXPECT_EQ(ActiveCycleTimers(avr.raw()), timers_before) << "no poll timer for a masked level interrupt";
}

}  // namespace
}  // namespace cosim::test
