// Interrupt response time, ATmega2560 datasheet 7.8 and 7.8.1: a pin change
// on INT4 is served five cycles after the current instruction completes
// (ten when it wakes the CPU from idle sleep), the vector's JMP takes three
// more, RETI five, and after a RETI exactly one instruction of the main
// program runs before a pending interrupt is served.
//
// Fixture int4_latency announces each block of its main loop on GPIOR1 (the
// `out` starts at the stamped cycle): block 1 is 120 NOPs, block 3 is 40
// three-cycle LPMs, block 5 is SLEEP. Its INT4 ISR starts with `out GPIOR2`.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "cosim/avr.h"
#include "fixture_path.h"
#include "simavr_probes/atmega2560.h"
#include "simavr_probes/bus_access_log.h"
#include "simavr_probes/irq_subscription.h"
#include "simavr_probes/pin_schedule.h"
#include "simavr_probes/vector_log.h"

extern "C" {
#include <simavr/sim_io.h>
}

namespace cosim::test {
namespace {

using namespace simavr_probes::atmega2560;

constexpr std::uint64_t kVectorEntryCycles = 5;  // 3-byte PC (7.8.1)
constexpr std::uint64_t kSleepWakeCycles = 5;    // "increased by five clock cycles" (7.8.1)
constexpr std::uint64_t kJmpCycles = 3;          // the vector is a JMP to the ISR
constexpr std::uint64_t kOutCycles = 1;
constexpr std::uint64_t kRetiCycles = 5;
constexpr std::uint8_t kSleepBlock = 5;
// ISRs of one case are looked for within this many cycles of its block's
// announcement; unmeasured wake-up edges go well outside every window.
constexpr std::uint64_t kWindowCycles = 200;
constexpr std::uint64_t kWakeEdgeOffset = 300;

// One stimulus: which block it waits for, where the edge(s) go relative to
// the block's announcement, and when the ISR's first instruction must run.
struct Case {
  const char* name;
  std::uint8_t block;
  std::vector<std::uint64_t> edge_offsets;  // cycles after the announcing `out`
  std::vector<std::uint64_t> expected_isr_offsets;
};

std::vector<Case> Cases() {
  std::vector<Case> cases;
  // NOP i of block 1 occupies [mark+1+i, mark+2+i): an edge at a boundary
  // waits for no instruction.
  for (std::uint64_t k = 0; k < 4; ++k) {
    const std::uint64_t edge = 1 + 20 + k;
    cases.push_back({"edge between two NOPs", 1, {edge}, {edge + kVectorEntryCycles + kJmpCycles}});
  }
  // LPM j of block 3 occupies [mark+1+3j, mark+4+3j): an edge r cycles into
  // an LPM waits for its remaining (3 - r) % 3 cycles.
  for (std::uint64_t r = 0; r < 3; ++r) {
    const std::uint64_t edge = 1 + 3 * 5 + r;
    const std::uint64_t rest = (3 - r) % 3;
    cases.push_back({"edge during a 3-cycle LPM", 3, {edge}, {edge + rest + kVectorEntryCycles + kJmpCycles}});
  }
  // Block 5 sleeps from mark+2 on.
  cases.push_back({"edge waking the CPU from idle sleep",
                   kSleepBlock,
                   {30},
                   {30 + kSleepWakeCycles + kVectorEntryCycles + kJmpCycles}});
  // A second edge while the ISR runs (I clear) is pending at its RETI: the
  // ISR's `out` + RETI, one NOP of the main loop, then the entry again.
  {
    const std::uint64_t edge = 1 + 20;
    const std::uint64_t first_isr = edge + kVectorEntryCycles + kJmpCycles;
    const std::uint64_t second_isr = first_isr + kOutCycles + kRetiCycles + 1 + kVectorEntryCycles + kJmpCycles;
    cases.push_back({"edge pending during the ISR, served after RETI + one instruction",
                     1,
                     {edge, edge + 6},
                     {first_isr, second_isr}});
  }
  return cases;
}

// Waits for each case's block announcement and schedules its edges.
class Stimulus {
 public:
  Stimulus(avr_t* avr, const std::vector<Case>& cases)
      : avr_(avr),
        cases_(cases),
        pin_(avr, 'E', 4),
        marks_(avr_iomem_getirq(avr, kGpior1, nullptr, AVR_IOMEM_IRQ_ALL), &Stimulus::OnMark, this) {}

  // Cycle of the announcement each case used (0: not yet run).
  const std::vector<std::uint64_t>& marks() const noexcept { return mark_cycles_; }
  bool done() const noexcept { return next_ == cases_.size(); }

 private:
  static void OnMark(avr_irq_t*, std::uint32_t block, void* self) noexcept {
    auto* s = static_cast<Stimulus*>(self);
    const std::uint64_t now = s->avr_->cycle;
    // one case at a time, and only once the previous one's ISRs are long done
    const bool measuring = s->next_ < s->cases_.size() && now >= s->quiet_until_ && block == s->cases_[s->next_].block;
    if (!measuring) {
      // nothing else wakes the sleeping fixture: an edge far from any window
      if (block == kSleepBlock) {
        try {
          s->level_ = !s->level_;
          s->pin_.At(now + kWakeEdgeOffset, s->level_);
        } catch (...) {
        }
      }
      return;
    }
    const Case& c = s->cases_[s->next_];
    try {
      for (std::uint64_t offset : c.edge_offsets) {
        s->level_ = !s->level_;
        s->pin_.At(now + offset, s->level_);
      }
      s->mark_cycles_.push_back(now);
    } catch (...) {
      return;
    }
    s->quiet_until_ = now + 2 * kWindowCycles;
    ++s->next_;
  }

  avr_t* avr_;
  const std::vector<Case>& cases_;
  simavr_probes::PinSchedule pin_;
  std::vector<std::uint64_t> mark_cycles_;
  std::size_t next_ = 0;
  std::uint64_t quiet_until_ = 0;
  bool level_ = false;
  simavr_probes::IrqSubscription marks_;
};

TEST(InterruptLatency, Int4PinChangeToFirstIsrInstruction) {
  Avr avr(FixtureElf("int4_latency"));
  avr.DrivePin('E', 4, false);
  const std::vector<Case> cases = Cases();
  simavr_probes::BusAccessLog isr_starts(avr.raw(), kGpior2);
  simavr_probes::VectorLog int4(avr.raw(), kInt4Vector);
  Stimulus stimulus(avr.raw(), cases);

  avr.RunUntil(Cycles{kFcpuHz / 100});
  ASSERT_TRUE(stimulus.done()) << "the fixture did not run all blocks";

  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const std::uint64_t mark = stimulus.marks()[i];
    std::vector<std::uint64_t> seen;
    for (const auto& access : isr_starts.accesses()) {
      if (access.cycle > mark && access.cycle < mark + kWindowCycles) seen.push_back(access.cycle - mark);
    }
    EXPECT_EQ(seen, c.expected_isr_offsets)
        << c.name << " (cycles after the block started; edges at +" << c.edge_offsets.front() << ")";
    // simavr's "running" IRQ marks the first cycle of the vector itself
    std::vector<std::uint64_t> vectors;
    for (std::uint64_t entry : int4.entries()) {
      if (entry > mark && entry < mark + kWindowCycles) vectors.push_back(entry - mark + kJmpCycles);
    }
    EXPECT_EQ(vectors, c.expected_isr_offsets) << c.name << ": vector entries";
  }
  EXPECT_TRUE(avr.FidelityErrors().empty()) << avr.FidelityErrors().front();
}

}  // namespace
}  // namespace cosim::test
