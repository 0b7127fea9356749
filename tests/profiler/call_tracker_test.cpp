// Execution time entry -> return from the call tracker, against cycle
// counts known from the fixtures' code: millis_loop's controlStep() is a
// 20000-cycle __builtin_avr_delay_cycles plus 27 cycles of bookkeeping and
// RET (4 LDS, ADIW, 2 ADC, 4 STS, LDI, OUT: 22; RET on a 3-byte PC: 5), and
// foreign_rig's Timer3 handler is what the ISR profiler times.
#include "cosim/call_tracker.h"

#include <gtest/gtest.h>

#include "cosim/isr_profiler.h"
#include "fixture_path.h"

namespace cosim {
namespace {

void ExpectOrdered(const CycleStats& s) {
  EXPECT_GT(s.min_cycles, 0u);
  EXPECT_LE(double(s.min_cycles), s.mean_cycles);
  EXPECT_LE(s.mean_cycles, double(s.p99_cycles));
  EXPECT_LE(s.p99_cycles, s.max_cycles);
}

TEST(CallTracker, ExecutionTimeOfABusyStepIsItsCycleCountPlusTheTicksInsideIt) {
  const auto elf = test::FixtureElf("millis_loop");
  Avr avr(elf);
  const ElfSymbols symbols = ElfSymbols::Read(elf);
  const auto step = symbols.Find("_Z11controlStepv");
  ASSERT_TRUE(step && step->is_function);
  IsrProfiler profiler(avr, &symbols);
  CallTracker tracker(avr, symbols, step->address, false);
  avr.RunUntil(FromSeconds(1.0, avr.f_cpu_hz()));

  const ExecutionTiming e = tracker.TimedExecution();
  EXPECT_NEAR(double(tracker.timed_entries()), 200.0, 2.0) << "every 5 ms";
  EXPECT_NEAR(tracker.TimedPeriod().mean_cycles, 80'000.0, 800.0);
  ASSERT_GT(e.with_isrs.count, 190u);
  ExpectOrdered(e.with_isrs);
  ExpectOrdered(e.without_isrs);
  // Without ISRs: the code's own cycles, the same every call.
  EXPECT_EQ(e.without_isrs.min_cycles, 20'027u);
  EXPECT_EQ(e.without_isrs.max_cycles, 20'027u);
  // 1.25 ms holds one 1.024 ms Timer0 tick: every call is interrupted, by
  // the tick's response, jump and handler (the profiler's duration).
  EXPECT_EQ(e.interrupted_calls, e.with_isrs.count);
  EXPECT_EQ(e.recursive_entries, 0u);
  const IsrProfile p = profiler.Snapshot();
  std::uint64_t tick_max = 0, tick_min = 0;
  for (const VectorTiming& v : p.vectors) {
    if (v.name == "TIMER0_OVF") tick_min = v.duration.min_cycles, tick_max = v.duration.max_cycles;
  }
  ASSERT_GT(tick_min, 0u);
  EXPECT_GE(e.with_isrs.min_cycles, 20'027u + tick_min + kInterruptResponseCycles + 3);
  EXPECT_LE(e.with_isrs.max_cycles, 20'027u + tick_max + kInterruptResponseCycles + 3);
}

TEST(CallTracker, AnIsrHandlersExecutionIsTheProfilersDuration) {
  const auto elf = test::FixtureElf("foreign_rig");
  Avr avr(elf);
  const ElfSymbols symbols = ElfSymbols::Read(elf);
  const auto handler = symbols.Find("__vector_32");  // TIMER3_COMPA
  ASSERT_TRUE(handler && handler->is_function);
  IsrProfiler profiler(avr, &symbols);
  CallTracker tracker(avr, symbols, handler->address, false);
  avr.RunUntil(FromSeconds(0.5, avr.f_cpu_hz()));
  const IsrProfile p = profiler.Snapshot();
  const VectorTiming* timer3 = nullptr;
  for (const VectorTiming& v : p.vectors) {
    if (v.vector == 32) timer3 = &v;
  }
  ASSERT_NE(timer3, nullptr);
  const ExecutionTiming e = tracker.TimedExecution();
  EXPECT_NEAR(double(e.with_isrs.count), 100.0, 1.0) << "200 Hz";
  EXPECT_EQ(e.with_isrs.count, timer3->duration.count);
  EXPECT_EQ(e.with_isrs.min_cycles, timer3->duration.min_cycles);
  EXPECT_EQ(e.with_isrs.max_cycles, timer3->duration.max_cycles);
  EXPECT_DOUBLE_EQ(e.with_isrs.mean_cycles, timer3->duration.mean_cycles);
  EXPECT_NEAR(tracker.TimedPeriod().mean_cycles, 80'000.0, 1.0);
}

}  // namespace
}  // namespace cosim
