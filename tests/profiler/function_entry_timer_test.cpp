// Loop timing from entries into a function, checked against the ISR
// profiler's handler starts: the INT4 handler of the fixed-length sketch is
// a function entered once per stimulus edge.
#include <gtest/gtest.h>

#include <algorithm>

#include "cosim/isr_profiler.h"
#include "cosim/loop_timer.h"
#include "fixture_path.h"
#include "pin_schedule.h"

namespace cosim {
namespace {

class HandlerStarts : public IsrObserver {
 public:
  void OnIsrEntered(const IsrEvent& e) noexcept override {
    if (e.vector == 5) starts.push_back(e.handler_start.count);
  }
  void OnIsrReturned(const IsrEvent&) noexcept override {}
  std::vector<std::uint64_t> starts;
};

TEST(FunctionEntryTimer, EntriesAreTheFunctionsFirstInstructionCycles) {
  const auto elf = test::FixtureElf("isr_fixed_length");
  Avr avr(elf);
  const ElfSymbols symbols = ElfSymbols::Read(elf);
  const auto handler = symbols.Find("__vector_5");
  ASSERT_TRUE(handler && handler->is_function);
  IsrProfiler profiler(avr, &symbols);
  HandlerStarts log;
  profiler.SetObserver(&log);
  FunctionEntryTimer entries(avr, handler->address, "__vector_5");
  // Rising edges 3000..3029 cycles apart: no two periods alike.
  std::vector<test::PinChange> changes;
  std::uint64_t t = 16'000;
  for (int k = 0; k < 30; ++k) {
    changes.push_back({t, 'E', 4, true});
    changes.push_back({t + 1'000, 'E', 4, false});
    t += 3'000 + std::uint64_t(k);
  }
  test::PinSchedule pulses(avr, changes);
  avr.RunUntil(Cycles{t + 2'000});

  ASSERT_EQ(log.starts.size(), 30u);
  std::vector<std::uint64_t> periods;
  for (std::size_t i = 1; i < log.starts.size(); ++i) periods.push_back(log.starts[i] - log.starts[i - 1]);
  const LoopTiming timing = entries.Summary();
  EXPECT_EQ(timing.source, "entries into __vector_5");
  EXPECT_EQ(timing.edges, 30u);
  ASSERT_EQ(timing.period.count, periods.size());
  EXPECT_EQ(timing.period.min_cycles, *std::min_element(periods.begin(), periods.end()));
  EXPECT_EQ(timing.period.max_cycles, *std::max_element(periods.begin(), periods.end()));
  EXPECT_EQ(timing.jitter_cycles, timing.period.max_cycles - timing.period.min_cycles);
  EXPECT_NEAR(timing.period.mean_cycles, double(log.starts.back() - log.starts.front()) / 29.0, 1e-9);
  EXPECT_GE(timing.jitter_cycles, 28u) << "the stimulus periods differ by up to 28 cycles";
}

TEST(VariableChangeTimer, OneChangePerUpdateOfAMultiByteCounter) {
  // gdb_target's Tick() increments the 16-bit tick_count first thing, once a
  // millisecond: its changes keep the entries' periods exactly, also across
  // 255 -> 256, where both bytes change.
  const auto elf = test::FixtureElf("gdb_target");
  Avr avr(elf);
  const ElfSymbols symbols = ElfSymbols::Read(elf);
  FunctionEntryTimer entries(avr, symbols.Find("_Z4Tickv").value_or(ElfSymbol{}).address, "Tick");
  VariableChangeTimer changes(avr, ResolveIntegerVariable(symbols, "tick_count"));
  avr.RunUntil(FromSeconds(0.3, avr.f_cpu_hz()));
  const auto n = std::uint64_t(avr.ReadInteger(ResolveIntegerVariable(symbols, "tick_count")).value());
  ASSERT_GT(n, 256u);
  const LoopTiming by_entry = entries.Summary();
  const LoopTiming by_change = changes.Summary();
  EXPECT_EQ(by_change.source, "changes of tick_count");
  EXPECT_EQ(by_change.edges, n);
  EXPECT_EQ(by_entry.edges, n);
  EXPECT_EQ(by_change.period.min_cycles, by_entry.period.min_cycles);
  EXPECT_EQ(by_change.period.max_cycles, by_entry.period.max_cycles);
  EXPECT_DOUBLE_EQ(by_change.period.mean_cycles, by_entry.period.mean_cycles);
  EXPECT_GE(by_change.period.min_cycles, 16'000u) << "delay(1) waits at least 1 ms";
}

}  // namespace
}  // namespace cosim
