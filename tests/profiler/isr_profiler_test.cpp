// The ISR profiler against fixture sketches whose interrupt timing follows
// from the AVR instruction set manual and the ATmega2560 datasheet.
#include "cosim/isr_profiler.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "cosim/atmega2560_vectors.h"
#include "cosim/firmware_variables.h"
#include "fixture_path.h"
#include "pin_schedule.h"
#include "simavr_probes/atmega2560.h"

namespace cosim {
namespace {

using simavr_probes::atmega2560::kInt4Vector;
constexpr int kTimer0Ovf = 23;  // __vector_23, Arduino's millis() tick
constexpr std::uint64_t kJmpCycles = 3;

class EventLog : public IsrObserver {
 public:
  void OnIsrEntered(const IsrEvent& e) noexcept override { entered.push_back(e); }
  void OnIsrReturned(const IsrEvent& e) noexcept override { returned.push_back(e); }
  std::vector<IsrEvent> entered, returned;
};

const VectorTiming* FindVector(const IsrProfile& p, int vector) {
  for (const auto& v : p.vectors) {
    if (v.vector == vector) return &v;
  }
  return nullptr;
}

// INT4 rising edges every ~2000 cycles from 1 ms on, each lowered 600 cycles later.
std::vector<test::PinChange> Int4Pulses(int count) {
  std::vector<test::PinChange> changes;
  for (int k = 0; k < count; ++k) {
    const std::uint64_t rise = 16'000 + std::uint64_t(k) * 2'003;
    changes.push_back({rise, 'E', 4, true});
    changes.push_back({rise + 600, 'E', 4, false});
  }
  return changes;
}

TEST(IsrProfiler, FixedLengthIsrIsMeasuredToTheCycle) {
  const auto elf = test::FixtureElf("isr_fixed_length");
  Avr avr(elf);
  const ElfSymbols symbols = ElfSymbols::Read(elf);
  IsrProfiler profiler(avr, &symbols);
  EventLog log;
  profiler.SetObserver(&log);
  test::EdgeLog pin13(avr, 'B', 7);
  constexpr int kEdges = 40;
  test::PinSchedule pulses(avr, Int4Pulses(kEdges));
  avr.RunUntil(Cycles{16'000 + kEdges * 2'003 + 2'000});

  // 3n + 20 cycles from the first instruction to the end of RETI: the sum
  // of the instruction set manual's cycle counts, listed in the fixture.
  const auto n = std::uint64_t(avr.ReadInteger(ResolveIntegerVariable(symbols, "isr_loop_iterations")).value());
  ASSERT_GT(n, 0u);
  const std::uint64_t handler_cycles = 3 * n + 20;

  const IsrProfile p = profiler.Snapshot();
  const VectorTiming* int4 = FindVector(p, kInt4Vector);
  ASSERT_NE(int4, nullptr);
  EXPECT_EQ(int4->name, "INT4");
  EXPECT_EQ(int4->handler, "__vector_5");
  EXPECT_EQ(int4->raised_count, std::uint64_t(kEdges));
  EXPECT_EQ(int4->duration.count, std::uint64_t(kEdges));
  EXPECT_EQ(int4->duration.min_cycles, handler_cycles);
  EXPECT_EQ(int4->duration.max_cycles, handler_cycles);
  // Raised at an instruction boundary with I set: the 5-cycle response and
  // the vector's 3-cycle JMP (datasheet 7.8.1). More only when the edge
  // came while another ISR (Timer0's) had interrupts disabled.
  EXPECT_EQ(int4->latency.min_cycles, kInterruptResponseCycles + kJmpCycles);
  EXPECT_LE(int4->latency.p99_cycles, int4->latency.max_cycles);

  // The handler's own pin marks agree with the profiler's timestamps: PB7
  // rises in the first instruction (SBI) and falls in CBI, 2 + 5 cycles
  // (CBI, RETI) before the end of RETI.
  ASSERT_EQ(pin13.rises.size(), std::size_t(kEdges));
  ASSERT_EQ(pin13.falls.size(), std::size_t(kEdges));
  std::vector<IsrEvent> int4_events;
  std::copy_if(log.returned.begin(), log.returned.end(), std::back_inserter(int4_events),
               [](const IsrEvent& e) { return e.vector == kInt4Vector; });
  ASSERT_EQ(int4_events.size(), std::size_t(kEdges));
  int unblocked = 0;
  for (int k = 0; k < kEdges; ++k) {
    const IsrEvent& e = int4_events[std::size_t(k)];
    EXPECT_EQ(e.handler_start.count, pin13.rises[std::size_t(k)]) << "edge " << k;
    EXPECT_EQ(e.reti_end.count, pin13.falls[std::size_t(k)] + 2 + 5) << "edge " << k;
    EXPECT_EQ(e.handler_start - e.accepted, Cycles{kInterruptResponseCycles + kJmpCycles});
    EXPECT_EQ(e.raised.count, pulses.driven_at()[std::size_t(2 * k)]) << "edge " << k;
    if ((e.handler_start - e.raised).count == kInterruptResponseCycles + kJmpCycles) ++unblocked;
  }
  // Timer0's ISR (a few us every 1.024 ms) can delay only a few of 40 edges.
  EXPECT_GE(unblocked, kEdges - 8);

  const VectorTiming* timer0 = FindVector(p, kTimer0Ovf);
  ASSERT_NE(timer0, nullptr);
  EXPECT_EQ(timer0->name, "TIMER0_OVF");
  // Timer0 overflows every 64 * 256 cycles once init() has started it.
  const double window = double(p.window_cycles());
  EXPECT_NEAR(double(timer0->duration.count), window / (64.0 * 256.0), 2.0);

  // Time in ISRs: exactly the sum of every ISR's response + handler.
  std::uint64_t expected_isr = 0;
  for (const IsrEvent& e : log.returned) expected_isr += (e.reti_end - e.accepted).count;
  EXPECT_EQ(p.isr_cycles, expected_isr);
  EXPECT_EQ(p.max_depth, 1);
  EXPECT_EQ(int4->nested_count, 0u);
  EXPECT_EQ(int4->self_cycles, kEdges * (handler_cycles + kInterruptResponseCycles + kJmpCycles));
}

TEST(IsrProfiler, AnEdgeDuringTheIsrWaitsForItsReti) {
  // Two INT4 rising edges 100 cycles apart: the second comes while the
  // first one's 320-cycle handler runs with interrupts disabled, so its
  // latency runs from its own edge to after that RETI (and the one
  // instruction the CPU executes after RETI, datasheet 7.8).
  const auto elf = test::FixtureElf("isr_fixed_length");
  Avr avr(elf);
  IsrProfiler profiler(avr);
  EventLog log;
  profiler.SetObserver(&log);
  test::PinSchedule pulses(
      avr, {{20'000, 'E', 4, true}, {20'050, 'E', 4, false}, {20'100, 'E', 4, true}, {20'150, 'E', 4, false}});
  avr.RunUntil(Cycles{22'000});
  std::vector<IsrEvent> int4;
  std::copy_if(log.returned.begin(), log.returned.end(), std::back_inserter(int4),
               [](const IsrEvent& e) { return e.vector == kInt4Vector; });
  ASSERT_EQ(int4.size(), 2u);
  EXPECT_EQ(int4[0].raised.count, pulses.driven_at()[0]);
  EXPECT_EQ(int4[1].raised.count, pulses.driven_at()[2]);
  EXPECT_TRUE(int4[1].raise_seen);
  EXPECT_GE(int4[1].accepted.count, int4[0].reti_end.count + 1) << "one instruction after RETI";
  EXPECT_LE(int4[1].accepted.count, int4[0].reti_end.count + 5) << "the longest instruction is 5 cycles";
  const VectorTiming* timing = FindVector(profiler.Snapshot(), kInt4Vector);
  ASSERT_NE(timing, nullptr);
  EXPECT_EQ(timing->latency.max_cycles, (int4[1].handler_start - int4[1].raised).count);
  EXPECT_GT(timing->latency.max_cycles, 200u);
}

TEST(IsrProfiler, IrqOffWindowIsCaughtWithItsLength) {
  const auto elf = test::FixtureElf("irq_off_window");
  Avr avr(elf);
  const ElfSymbols symbols = ElfSymbols::Read(elf);
  IsrProfiler profiler(avr, &symbols);
  avr.RunUntil(FromSeconds(0.02, avr.f_cpu_hz()));

  const auto n = std::uint64_t(avr.ReadInteger(ResolveIntegerVariable(symbols, "window_iterations")).value());
  const auto windows = std::uint64_t(avr.ReadInteger(ResolveIntegerVariable(symbols, "windows_done")).value());
  ASSERT_GT(windows, 3u);
  // CLI's first cycle to SEI's first cycle: CLI 1 + n x (SBIW 2 + BRNE 2) - 1.
  const std::uint64_t window_cycles = 4 * n;

  const IsrProfile p = profiler.Snapshot();
  EXPECT_EQ(p.longest_irq_off_outside_isr.cause, IrqOffStretch::Cause::kInstruction);
  EXPECT_EQ(p.longest_irq_off_outside_isr.length_cycles, window_cycles);
  EXPECT_DOUBLE_EQ(double(p.longest_irq_off_outside_isr.length_cycles) * 1e6 / avr.f_cpu_hz(), 100.0);
  // The CLI it names is the fixture's: a CLI opcode inside main (loop() is
  // inlined there by LTO).
  const std::uint32_t pc = p.longest_irq_off_outside_isr.pc;
  const std::uint16_t opcode = std::uint16_t(avr.raw()->flash[pc] | (avr.raw()->flash[pc + 1] << 8));
  EXPECT_EQ(opcode, 0x94f8) << "CLI";
  EXPECT_NE(symbols.Describe(pc).find("main"), std::string::npos) << symbols.Describe(pc);
  // No ISR of this sketch (Timer0's tick) keeps interrupts off that long.
  EXPECT_EQ(p.longest_irq_off.length_cycles, window_cycles);
  // crt0 and init() run with I clear until init()'s SEI.
  EXPECT_GT(p.boot_irq_off_cycles, 0u);
  EXPECT_LT(p.boot_irq_off_cycles, 10'000u);
}

TEST(IsrProfiler, RestartForgetsEarlierInterrupts) {
  const auto elf = test::FixtureElf("isr_fixed_length");
  Avr avr(elf);
  IsrProfiler profiler(avr);
  test::PinSchedule pulses(avr, Int4Pulses(10));
  avr.RunUntil(Cycles{16'000 + 5 * 2'003 - 100});  // five edges in
  profiler.Restart();
  avr.RunUntil(Cycles{16'000 + 10 * 2'003 + 2'000});
  const VectorTiming* int4 = FindVector(profiler.Snapshot(), kInt4Vector);
  ASSERT_NE(int4, nullptr);
  EXPECT_EQ(int4->duration.count, 5u);
  EXPECT_TRUE(int4->handler.empty()) << "no symbols given";
}

TEST(IsrProfiler, BusyWhileRaisedOrRunning) {
  Avr avr(test::FixtureElf("isr_fixed_length"));
  IsrProfiler profiler(avr);
  avr.RunUntil(Cycles{16'000});
  EXPECT_FALSE(profiler.busy(kInt4Vector));
  avr.DrivePin('E', 4, true);  // between instructions: pending until the next one ends
  EXPECT_TRUE(profiler.busy(kInt4Vector));
  avr.RunUntil(Cycles{16'000 + 100});
  EXPECT_TRUE(profiler.busy(kInt4Vector));  // 320-cycle handler still running
  avr.RunUntil(Cycles{16'000 + 1'000});
  EXPECT_FALSE(profiler.busy(kInt4Vector));
}

}  // namespace
}  // namespace cosim
