// USART frame timing, ATmega2560 datasheet 22.3-22.4: a frame is 1 start
// bit, the data bits (UCSZn), a parity bit if UPMn1:0 != 0 and 1 or 2 stop
// bits (USBSn); a bit lasts 8 x (UBRRn + 1) cycles with U2Xn set, 16 x
// (UBRRn + 1) without. A burst of bytes written back to back therefore
// leaves the UART exactly one frame apart.
//
// Fixture serial_frames sends 32 bytes 'A'+i in each format i of: 9600 8N1,
// 9600 8E2, 115200 8N1, 115200 8E2, 250000 8N1, 250000 8E2.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "cosim/avr.h"
#include "fixture_path.h"
#include "simavr_probes/atmega2560.h"
#include "simavr_probes/uart_tx_log.h"
#include "simavr_probes/usart_frame.h"

namespace cosim::test {
namespace {

using namespace simavr_probes::atmega2560;
using simavr_probes::TxByte;

struct Format {
  const char* name;
  std::uint32_t baud;
  int frame_bits;
};
const std::vector<Format> kFormats = {
    {"9600 8N1", 9600, 10},     {"9600 8E2", 9600, 12},     {"115200 8N1", 115200, 10},
    {"115200 8E2", 115200, 12}, {"250000 8N1", 250000, 10}, {"250000 8E2", 250000, 12},
};
constexpr int kBurstBytes = 32;
// A byte is stamped at the instruction boundary after its start bit, at most
// one instruction (5 cycles) late; the lateness does not accumulate.
constexpr std::int64_t kStampJitterCycles = 4;

TEST(SerialFrames, ByteTimeIsFrameBitsOverActualBaud) {
  Avr avr(FixtureElf("serial_frames"));
  simavr_probes::UartTxLog tx(avr.raw());
  avr.RunUntil(Cycles{kFcpuHz / 4});

  for (std::size_t i = 0; i < kFormats.size(); ++i) {
    const Format& f = kFormats[i];
    std::vector<TxByte> burst;
    for (const auto& b : tx.bytes()) {
      if (b.value == 'A' + i && burst.size() < kBurstBytes) burst.push_back(b);
    }
    ASSERT_EQ(burst.size(), std::size_t(kBurstBytes)) << f.name;
    const TxByte& first = burst.front();
    ASSERT_EQ(simavr_probes::FrameBits(first.usart), f.frame_bits) << f.name << ": UCSR0C as the firmware wrote it";
    const std::uint64_t bit_cycles = simavr_probes::BitCycles(first.usart);
    const double actual_baud = double(kFcpuHz) / double(bit_cycles);
    EXPECT_NEAR(actual_baud, f.baud, 0.025 * f.baud) << f.name << ": UBRR0 = " << first.usart.ubrr;
    const std::int64_t frame_cycles = std::int64_t(bit_cycles) * f.frame_bits;

    for (int n = 1; n < kBurstBytes; ++n) {
      const std::int64_t gap = std::int64_t(burst[n].cycle - burst[n - 1].cycle);
      EXPECT_NEAR(double(gap), double(frame_cycles), double(kStampJitterCycles)) << f.name << ", byte " << n;
    }
    const double mean = double(burst.back().cycle - first.cycle) / (kBurstBytes - 1);
    EXPECT_NEAR(mean, double(frame_cycles), double(kStampJitterCycles) / (kBurstBytes - 1))
        << f.name << ": mean byte time in cycles (UBRR0 " << first.usart.ubrr << ", " << f.frame_bits << " bits)";
  }
  EXPECT_TRUE(avr.FidelityErrors().empty()) << avr.FidelityErrors().front();
}

}  // namespace
}  // namespace cosim::test
