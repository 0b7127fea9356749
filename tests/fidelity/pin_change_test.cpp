// Pin-change interrupts (datasheet 15.2.5-15.2.8: any change of an enabled
// PCINTn pin sets PCIFx and, with PCIEx set, requests the group's vector).
// simavr's ATmega2560 declares the block for port B (PCINT0-7) only; port
// J/E0 (PCINT1 group) and port K (PCINT2 group) have none, so their
// interrupts never fire. This test pins that down, so the README's
// peripheral table stays true: if a simavr patch adds them, it fails here.
//
// Fixture pin_change: one enabled pin per group, each ISR counts its runs.
#include <gtest/gtest.h>

#include "core_probes.h"
#include "cosim/avr.h"
#include "fixture_path.h"

namespace cosim::test {
namespace {

constexpr std::uint64_t kSetupDoneAt1msCycle = 16'000;  // 1 ms at 16 MHz: setup has long finished
constexpr std::uint64_t kBetweenEdgesCycles = 2'000;
constexpr int kEdges = 10;

struct PinChangeRun {
  Avr avr{FixtureElf("pin_change")};
  ElfSymbols symbols{ElfSymbols::Read(FixtureElf("pin_change"))};
  PinChangeRun() {
    for (auto [port, bit] : {std::pair{'B', 0}, std::pair{'J', 0}, std::pair{'K', 0}}) avr.DrivePin(port, bit, true);
    avr.RunUntil(Cycles{kSetupDoneAt1msCycle});
  }
  // `edges` changes of one pin, each given time to be served.
  void Toggle(char port, int bit, int edges) {
    bool level = true;
    for (int i = 0; i < edges; ++i) {
      level = !level;
      avr.DrivePin(port, bit, level);
      avr.RunUntil(avr.cycle() + Cycles{kBetweenEdgesCycles});
    }
  }
  std::uint32_t Runs(const char* counter) const { return ReadSramU16(avr, symbols, counter); }
};

TEST(PinChange, PortBGroupInterruptsOnEveryChange) {
  PinChangeRun run;
  EXPECT_EQ(run.Runs("group0_runs"), 0u) << "no change yet";
  run.Toggle('B', 0, kEdges);
  EXPECT_EQ(run.Runs("group0_runs"), std::uint32_t(kEdges)) << "falling and rising edges alike";
  EXPECT_EQ(run.Runs("group1_runs"), 0u);
  EXPECT_EQ(run.Runs("group2_runs"), 0u);
}

TEST(PinChange, PortJAndPortKGroupsAreNotModelled) {
  PinChangeRun run;
  run.Toggle('J', 0, kEdges);
  run.Toggle('K', 0, kEdges);
  EXPECT_EQ(run.Runs("group1_runs"), 0u) << "simavr models PCINT1 now: update README's peripheral table";
  EXPECT_EQ(run.Runs("group2_runs"), 0u) << "simavr models PCINT2 now: update README's peripheral table";
  EXPECT_EQ(run.Runs("group0_runs"), 0u);
}

}  // namespace
}  // namespace cosim::test
