// TIFRn (16.11, 17.11, 20.10): a flag is cleared by writing a logic one to
// its bit; flags written as zero stay set. Fixture timer_flags sets TOV1 and
// OCF1A/B/C, clears TOV1, then OCF1A, and reports TIFR1 after each step.
#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>
#include <string>

#include "cosim/avr.h"
#include "cosim/uart_capture.h"
#include "fixture_path.h"

namespace cosim::fidelity {
namespace {

// TIFR1 bit positions (datasheet 17.11 register description)
constexpr unsigned kTov1 = 1u << 0;
constexpr unsigned kOcf1a = 1u << 1;
constexpr unsigned kOcf1b = 1u << 2;
constexpr unsigned kOcf1c = 1u << 3;

TEST(TimerFlags, WritingOneClearsThatFlagOnly) {
  Avr avr(test::FixtureElf("timer_flags"));
  UartCapture uart(avr);
  avr.RunUntil(Cycles{20 * 16'000});

  std::smatch m;
  const std::string text = uart.text();
  ASSERT_TRUE(std::regex_search(text, m, std::regex("TIFR1 ([0-9A-F]{2}) ([0-9A-F]{2}) ([0-9A-F]{2})\r\n"))) << text;
  const unsigned before = unsigned(std::stoul(m[1].str(), nullptr, 16));
  const unsigned after_tov1 = unsigned(std::stoul(m[2].str(), nullptr, 16));
  const unsigned after_ocf1a = unsigned(std::stoul(m[3].str(), nullptr, 16));

  // a full count from 0 to MAX passes all three compare values
  EXPECT_EQ(before & (kTov1 | kOcf1a | kOcf1b | kOcf1c), kTov1 | kOcf1a | kOcf1b | kOcf1c);
  EXPECT_EQ(after_tov1, before & ~kTov1);
  EXPECT_EQ(after_ocf1a, after_tov1 & ~kOcf1a);
  EXPECT_TRUE(avr.FidelityErrors().empty()) << avr.FidelityErrors().front();
}

}  // namespace
}  // namespace cosim::fidelity
