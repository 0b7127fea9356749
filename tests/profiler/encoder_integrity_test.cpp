// The encoder check against a digitalRead-based x4 decoder sketch: exact at
// a comfortable rate, and a first lost edge found when the rate ramps past
// what its ISRs can service.
#include "cosim/encoder_integrity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cosim/isr_report.h"

#include "fixture_path.h"
#include "pin_schedule.h"
#include "simavr_probes/atmega2560.h"

namespace cosim {
namespace {

using simavr_probes::atmega2560::kInt4Vector;
using simavr_probes::atmega2560::kInt5Vector;
// 2 ms: setup() has attached the interrupts. The edges from here
// (test::QuadratureOnPe4Pe5, A leading) count the fixture up, one per edge.
constexpr std::uint64_t kAfterSetup = 32'000;

struct Rig {
  explicit Rig(const std::vector<test::PinChange>& changes)
      : elf(test::FixtureElf("profile_encoder")),
        avr(elf),
        symbols(ElfSymbols::Read(elf)),
        profiler(avr, &symbols),
        integrity(avr, ResolveIntegerVariable(symbols, "encoder_count"), profiler, {kInt4Vector, kInt5Vector}),
        schedule(avr, changes,
                 [this](std::uint64_t now, std::size_t k) { integrity.BeforeEdge(Cycles{now}, std::int64_t(k) + 1); }) {
  }

  void RunPastEnd(std::uint64_t last_cycle) {
    avr.RunUntil(Cycles{last_cycle + 16'000});
    integrity.Check(avr.cycle());
  }

  std::filesystem::path elf;
  Avr avr;
  ElfSymbols symbols;
  IsrProfiler profiler;
  EncoderIntegrity integrity;
  test::PinSchedule schedule;
};

TEST(EncoderIntegrity, ExactAtAComfortableRate) {
  // 5000 edges/s: 3200 cycles between edges, far above the ISR's length.
  const auto changes = test::QuadratureOnPe4Pe5(kAfterSetup, 100, [](std::size_t) { return 3'200u; });
  Rig rig(changes);
  rig.RunPastEnd(changes.back().cycle);
  const auto& r = rig.integrity.report();
  EXPECT_EQ(r.edges_sent, 100u);
  EXPECT_EQ(r.expected_count, 100);
  EXPECT_EQ(r.firmware_count, 100);
  EXPECT_FALSE(r.miscounted);
  EXPECT_GE(r.settled_checks, 90u);
}

TEST(EncoderIntegrity, RampPastTheLimitReportsTheFirstLostEdge) {
  // Edge rate ramps up: interval from 2000 cycles (8k edges/s) down by 1%
  // per edge to 20 cycles (800k edges/s).
  const auto interval = [](std::size_t k) {
    return std::max<std::uint64_t>(20, std::uint64_t(2000.0 * std::pow(0.99, double(k))));
  };
  const auto changes = test::QuadratureOnPe4Pe5(kAfterSetup, 600, interval);
  Rig rig(changes);
  rig.RunPastEnd(changes.back().cycle);
  const auto& r = rig.integrity.report();
  ASSERT_TRUE(r.miscounted);
  EXPECT_NE(r.count_error, 0);
  EXPECT_EQ(r.edges_sent, 600u);
  EXPECT_LT(r.first_lost_edge_index, 600u);
  EXPECT_EQ(r.first_lost_edge.count, rig.schedule.driven_at()[r.first_lost_edge_index]);
  EXPECT_EQ(r.interval_at_loss_cycles,
            rig.schedule.driven_at()[r.first_lost_edge_index] - rig.schedule.driven_at()[r.first_lost_edge_index - 1]);
  EXPECT_NEAR(r.edge_rate_at_loss_hz, 16e6 / double(r.interval_at_loss_cycles), 1e-6);

  // Physics of the loss: while each edge's ISR finishes before the next edge
  // arrives nothing can be lost, so the interval at the first loss is at most
  // the raise-to-RETI time of a counting ISR that did not have to wait (the
  // smallest latency: once edges pile up, later ones wait far longer) plus
  // what another ISR (Timer0's millis tick) can steal from the edge before it.
  const IsrProfile p = rig.profiler.Snapshot();
  std::uint64_t worst_service = 0;
  std::uint64_t worst_other = 0;
  for (const auto& v : p.vectors) {
    const std::uint64_t service = v.latency.min_cycles + v.duration.max_cycles;
    if (v.vector == kInt4Vector || v.vector == kInt5Vector) {
      worst_service = std::max(worst_service, service);
    } else {
      worst_other = std::max(worst_other, service);
    }
  }
  ASSERT_GT(worst_service, 0u);
  EXPECT_LE(r.interval_at_loss_cycles, worst_service + worst_other);
  EXPECT_GT(r.interval_at_loss_cycles, worst_service / 2) << "loss far below the ISR's own limit";
  // Past the limit the edges queue up: the last ones wait for many handlers.
  for (const auto& v : p.vectors) {
    if (v.vector == kInt4Vector || v.vector == kInt5Vector) {
      EXPECT_GT(v.latency.max_cycles, v.duration.max_cycles) << v.name;
    }
  }
  std::printf("%s", FormatIsrReportTable(IsrReport{p, std::nullopt, r}, &rig.symbols).c_str());
}

}  // namespace
}  // namespace cosim
