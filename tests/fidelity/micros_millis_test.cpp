// micros() and millis() against simulated time over 60 s, exact to their
// tick definitions (Arduino core wiring.c on the ATmega2560's Timer0: fast
// PWM, prescaler 64, so TCNT0 counts every 64 cycles and overflows every
// 16384):
// - micros() = 4 us x the Timer0 ticks since the clock was selected (its
//   overflow count, plus one when TOV0 is pending, times 256, plus TCNT0);
//   against the cycle of its TCNT0 read that is fixed to within one tick
//   (the prescaler's phase at start), and it must not drift;
// - millis() = n + floor(3 n / 125) after n overflow ISRs (1 ms and 3/125
//   of a ms per 1.024 ms overflow).
//
// Fixture micros_millis reads both with interrupts off once a second,
// holding pin 13 (PB7) high meanwhile, and prints "millis micros".
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <regex>
#include <string>
#include <vector>

#include "cosim/avr.h"
#include "cosim/uart_capture.h"
#include "fixture_path.h"
#include "simavr_probes/atmega2560.h"
#include "simavr_probes/bus_access_log.h"
#include "simavr_probes/irq_subscription.h"
#include "simavr_probes/pins.h"
#include "simavr_probes/vector_log.h"

namespace cosim::test {
namespace {

using namespace simavr_probes::atmega2560;
using simavr_probes::BusAccessLog;
using simavr_probes::VectorLog;

constexpr std::int64_t kTickCycles = 64;
constexpr std::int64_t kTicksPerOverflow = 256;
constexpr int kSeconds = 60;

// The cycle of each TCNT0 access made while pin 13 is high, and the number
// of Timer0 overflow ISRs entered before pin 13 went high.
class SampleWindows {
 public:
  SampleWindows(avr_t* avr, const BusAccessLog& tcnt0, const VectorLog& timer0)
      : avr_(avr),
        tcnt0_(tcnt0),
        timer0_(timer0),
        pin_(simavr_probes::PinIrq(avr, 'B', 7), &SampleWindows::OnPin, this) {}

  struct Window {
    std::uint64_t open, close;
    std::size_t isrs_before;
  };
  const std::vector<Window>& windows() const noexcept { return windows_; }

 private:
  static void OnPin(avr_irq_t* irq, std::uint32_t value, void* self) noexcept {
    auto* s = static_cast<SampleWindows*>(self);
    if (value == irq->value) return;
    try {
      if (value)
        s->windows_.push_back({s->avr_->cycle, 0, s->timer0_.entries().size()});
      else if (!s->windows_.empty())
        s->windows_.back().close = s->avr_->cycle;
    } catch (...) {
    }
  }
  avr_t* avr_;
  const BusAccessLog& tcnt0_;
  const VectorLog& timer0_;
  std::vector<Window> windows_;
  simavr_probes::IrqSubscription pin_;
};

TEST(MicrosMillis, ExactToTheirTickDefinitionsOver60Seconds) {
  Avr avr(FixtureElf("micros_millis"));
  UartCapture uart(avr);
  BusAccessLog tccr0b(avr.raw(), kTccr0b);
  BusAccessLog tcnt0(avr.raw(), kTcnt0);
  VectorLog timer0(avr.raw(), kTimer0OverflowVector);
  SampleWindows samples(avr.raw(), tcnt0, timer0);

  avr.RunUntil(Cycles{kSeconds * kFcpuHz + kFcpuHz / 10});

  // the clock select write that starts Timer0 (CS02:0 != 0)
  const auto start = std::find_if(tccr0b.accesses().begin(), tccr0b.accesses().end(),
                                  [](const simavr_probes::StampedValue& a) { return (a.value & 0x07) != 0; });
  ASSERT_NE(start, tccr0b.accesses().end()) << "Timer0 never started";
  const std::int64_t t0 = std::int64_t(start->cycle);

  const std::regex line_re("(\\d+) (\\d+)\r\n");
  const std::string text = uart.text();
  std::vector<std::pair<std::int64_t, std::int64_t>> reported;  // millis, micros
  for (auto it = std::sregex_iterator(text.begin(), text.end(), line_re); it != std::sregex_iterator(); ++it) {
    reported.emplace_back(std::stoll((*it)[1].str()), std::stoll((*it)[2].str()));
  }
  ASSERT_EQ(reported.size(), std::size_t(kSeconds)) << text;
  ASSERT_GE(samples.windows().size(), reported.size());

  std::int64_t min_offset = kTickCycles, max_offset = -kTickCycles;
  for (std::size_t i = 0; i < reported.size(); ++i) {
    const auto& w = samples.windows()[i];
    std::vector<std::uint64_t> reads;
    for (const auto& a : tcnt0.accesses()) {
      if (a.cycle > w.open && a.cycle < w.close) reads.push_back(a.cycle);
    }
    ASSERT_EQ(reads.size(), 1u) << "sample " << i << ": one TCNT0 read (micros) per window";
    const auto [ms, us] = reported[i];

    const std::int64_t n = std::int64_t(w.isrs_before);
    EXPECT_EQ(ms, n + (3 * n) / 125) << "sample " << i << ": millis after " << n << " overflow ISRs";
    EXPECT_EQ(ms, std::int64_t(i + 1) * 1000) << "sample " << i << ": the fixture samples on whole seconds of millis";

    EXPECT_EQ(us % 4, 0);
    const std::int64_t ticks = us / 4;
    const std::int64_t overflows = ticks / kTicksPerOverflow;
    EXPECT_TRUE(overflows == n || overflows == n + 1)
        << "sample " << i << ": micros counts " << overflows << " overflows, " << n << " ISRs ran";
    const std::int64_t offset = (std::int64_t(reads[0]) - t0) - ticks * kTickCycles;
    EXPECT_GE(offset, -kTickCycles) << "sample " << i;
    EXPECT_LT(offset, kTickCycles) << "sample " << i;
    min_offset = std::min(min_offset, offset);
    max_offset = std::max(max_offset, offset);
  }
  EXPECT_LT(max_offset - min_offset, kTickCycles) << "micros() drifts against simulated time";
  EXPECT_TRUE(avr.FidelityErrors().empty()) << avr.FidelityErrors().front();
}

}  // namespace
}  // namespace cosim::test
