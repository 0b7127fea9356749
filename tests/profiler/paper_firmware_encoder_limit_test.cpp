// How fast an encoder the paper firmware (firmware/pendulum, the real ELF)
// can count: quadrature edges on pins 2/3 (INT4/INT5) at a comfortable rate;
// at a rate that rises 0.5% per edge until its ISRs lose one; and at constant
// rates stepped down until one is lost. The sustained rate is the fastest
// swing the firmware survives (2400 edges per turn); a quick ramp gets
// further because it rarely meets another ISR at the critical spacing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cosim/encoder_integrity.h"
#include "cosim/isr_report.h"
#include "fixture_path.h"
#include "pin_schedule.h"
#include "simavr_probes/atmega2560.h"

namespace cosim {
namespace {

using simavr_probes::atmega2560::kInt4Vector;
using simavr_probes::atmega2560::kInt5Vector;
// 3 ms: setup() has attached both interrupts (it does so before the banner).
// The edges from here (test::QuadratureOnPe4Pe5, A toggling first) count the
// paper firmware down, one per edge.
constexpr std::uint64_t kAfterBanner = 48'000;
constexpr double kEdgesPerTurn = 2400.0;  // 600 ppr decoded x4 (config.h)

struct PaperFirmwareRig {
  explicit PaperFirmwareRig(const std::vector<test::PinChange>& changes)
      : elf(test::FirmwareFile("pendulum/pendulum_firmware.elf")),
        avr(elf),
        symbols(ElfSymbols::Read(elf)),
        profiler(avr, &symbols) {
    // The encoder's outputs drive both pins low from power-on (its phase 00).
    avr.DrivePin('E', 4, false);
    avr.DrivePin('E', 5, false);
    avr.RunUntil(Cycles{kAfterBanner - 1'000});
    const FirmwareVariable counter = ResolveIntegerVariable(symbols, "encoder_count");
    initial_count = avr.ReadInteger(counter).value();
    integrity.emplace(avr, counter, profiler, std::vector<int>{kInt4Vector, kInt5Vector}, initial_count);
    schedule.emplace(avr, changes, [this](std::uint64_t now, std::size_t k) {
      integrity->BeforeEdge(Cycles{now}, initial_count - std::int64_t(k) - 1);
    });
  }
  const EncoderIntegrityReport& RunPast(std::uint64_t last_cycle) {
    avr.RunUntil(Cycles{last_cycle + 16'000});
    integrity->Check(avr.cycle());
    return integrity->report();
  }

  std::filesystem::path elf;
  Avr avr;
  ElfSymbols symbols;
  IsrProfiler profiler;
  std::int64_t initial_count = 0;
  std::optional<EncoderIntegrity> integrity;
  std::optional<test::PinSchedule> schedule;
};

TEST(PaperFirmwareEncoder, CountsEveryEdgeOfAFastSwing) {
  // 20 000 edges/s (800 cycles apart): 52 rad/s, several times what a
  // pendulum falling from upright reaches.
  const auto changes = test::QuadratureOnPe4Pe5(kAfterBanner, 400, [](std::size_t) { return 800u; });
  PaperFirmwareRig rig(changes);
  EXPECT_EQ(rig.initial_count, -1200) << "hanging at power-on (config.h)";
  const auto& r = rig.RunPast(changes.back().cycle);
  EXPECT_EQ(r.edges_sent, 400u);
  EXPECT_EQ(r.firmware_count, -1600);
  EXPECT_FALSE(r.miscounted);
  EXPECT_GE(r.settled_checks, 350u);
}

TEST(PaperFirmwareEncoder, FirstLostEdgeOnARisingRate) {
  // 5000 edges/s rising 0.5% per edge to 400 000 edges/s (40 cycles).
  const auto interval = [](std::size_t k) {
    return std::max<std::uint64_t>(40, std::uint64_t(3200.0 * std::pow(0.995, double(k))));
  };
  const auto changes = test::QuadratureOnPe4Pe5(kAfterBanner, 1'200, interval);
  PaperFirmwareRig rig(changes);
  const auto& r = rig.RunPast(changes.back().cycle);
  ASSERT_TRUE(r.miscounted);
  EXPECT_EQ(r.first_lost_edge.count, rig.schedule->driven_at()[r.first_lost_edge_index]);
  // No edge is lost while the next one comes after the counting ISR has
  // finished even when it had to wait for the longest other ISR: the loss
  // needs an interval below that worst service time.
  const IsrProfile p = rig.profiler.Snapshot();
  std::uint64_t counting_service = 0, other_service = 0;
  for (const auto& v : p.vectors) {
    const std::uint64_t service = v.latency.min_cycles + v.duration.max_cycles;
    ((v.vector == kInt4Vector || v.vector == kInt5Vector) ? counting_service : other_service) =
        std::max((v.vector == kInt4Vector || v.vector == kInt5Vector) ? counting_service : other_service, service);
  }
  ASSERT_GT(counting_service, 0u);
  EXPECT_LE(r.interval_at_loss_cycles, counting_service + other_service);
  EXPECT_GT(r.interval_at_loss_cycles, kInterruptResponseCycles + 3) << "faster than the CPU reaches the vector";
  std::printf("%s", FormatIsrReportTable(IsrReport{p, std::nullopt, r}, &rig.symbols).c_str());
  std::printf("paper firmware: first edge lost %.0f edges/s apart = %.1f rad/s = %.0f rpm of the pendulum\n",
              r.edge_rate_at_loss_hz, r.edge_rate_at_loss_hz * 2.0 * M_PI / kEdgesPerTurn,
              r.edge_rate_at_loss_hz * 60.0 / kEdgesPerTurn);
}

TEST(PaperFirmwareEncoder, SustainedRateSweep) {
  // 20 000 edges at each constant spacing from 400 cycles (40 000 edges/s)
  // down: the slowest spacing at which an edge is lost is where a pair of
  // edges can meet another ISR (UART, Timer0) and be merged while it runs.
  std::uint64_t slowest_lost = 0, fastest_exact_above = 0;
  std::uint64_t worst_service = 0;
  for (std::uint64_t spacing = 400; spacing >= 140; spacing -= 10) {
    const auto changes = test::QuadratureOnPe4Pe5(kAfterBanner, 20'000, [spacing](std::size_t) { return spacing; });
    PaperFirmwareRig rig(changes);
    const auto& r = rig.RunPast(changes.back().cycle);
    if (r.miscounted && slowest_lost == 0) slowest_lost = spacing;
    if (!r.miscounted && slowest_lost == 0) fastest_exact_above = spacing;
    if (slowest_lost == spacing) {
      // The longest time an edge can wait plus its own ISR: the counting
      // ISR's service after the longest other ISR.
      const IsrProfile p = rig.profiler.Snapshot();
      std::uint64_t counting = 0, other = 0;
      for (const auto& v : p.vectors) {
        const std::uint64_t service = v.latency.min_cycles + v.duration.max_cycles;
        std::uint64_t& slot = (v.vector == kInt4Vector || v.vector == kInt5Vector) ? counting : other;
        slot = std::max(slot, service);
      }
      worst_service = counting + other;
      std::printf(
          "paper firmware, sustained: exact at %llu cycles (%.0f edges/s, %.0f rad/s), first loss at %llu "
          "cycles (%.0f edges/s, %.0f rad/s) at edge #%llu\n",
          static_cast<unsigned long long>(fastest_exact_above), 16e6 / double(fastest_exact_above),
          16e6 / double(fastest_exact_above) * 2.0 * M_PI / kEdgesPerTurn, static_cast<unsigned long long>(spacing),
          16e6 / double(spacing), 16e6 / double(spacing) * 2.0 * M_PI / kEdgesPerTurn,
          static_cast<unsigned long long>(r.first_lost_edge_index));
      break;
    }
  }
  ASSERT_GT(slowest_lost, 0u) << "no loss down to 140 cycles";
  EXPECT_GT(fastest_exact_above, slowest_lost);
  EXPECT_LE(slowest_lost, worst_service) << "a loss needs two edges within one wait plus service";
}

}  // namespace
}  // namespace cosim
