// An Avr gives back everything simavr allocated for it: a 10 000-run sweep
// leaked 54 MB through avr_terminate before patch 0045 (~5.4 KB per MCU:
// the core's IRQs, their names and hooks, the IRQ pool).
#include <malloc.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <memory>

#include "cosim/avr.h"
#include "cosim/uart_capture.h"
#include "fixture_path.h"

namespace cosim {
namespace {

// glibc's per-thread cache counts freed blocks as in use: the heap is only
// measurable with it off (CTest sets GLIBC_TUNABLES for this executable).
bool CacheOff() {
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  return tunables != nullptr && std::strstr(tunables, "glibc.malloc.tcache_count=0") != nullptr;
}

std::size_t HeapInUse() { return mallinfo2().uordblks; }

void RunOnce() {
  Avr avr(test::FixtureElf("hello"));
  UartCapture uart(avr);  // hooks on the MCU's IRQs: freed with them
  avr.RunUntil(avr.cycle() + Cycles{160'000});
}

TEST(AvrLifetime, ConstructingAndDestroyingLeavesNoHeapBehind) {
  if (!CacheOff()) GTEST_SKIP() << "needs GLIBC_TUNABLES=glibc.malloc.tcache_count=0 (set by CTest)";
  RunOnce();  // one-time allocations (logger, locale, libelf) happen here
  const std::size_t before = HeapInUse();
  constexpr int kRuns = 50;
  for (int i = 0; i < kRuns; ++i) RunOnce();
  const std::size_t after = HeapInUse();
  const double per_run_bytes = after > before ? double(after - before) / kRuns : 0.0;
  EXPECT_LT(per_run_bytes, 16.0) << "heap grew by " << after - before << " bytes over " << kRuns << " MCUs";
}

}  // namespace
}  // namespace cosim
