// The oracle can fail: this executable's fast core is built with
// COSIM_FAST_CORE_MUTANT, which breaks one flag rule (the half carry of
// SBC, SBCI and CPC, fast_core.cpp), and the opcode fuzzer must say so,
// naming those opcodes and that flag.
#include <gtest/gtest.h>

#include <string>

#include "opcode_oracle.h"

namespace cosim::test {
namespace {

TEST(FastCoreMutant, TheOpcodeFuzzerCatchesABrokenHalfCarry) {
  const OpcodeFuzzReport report = FuzzEveryOpcode(2, 7, 64);
  ASSERT_GT(report.mismatching_cases, 0u);
  bool named = false;
  for (const std::string& m : report.first_mismatches) {
    // SBC 0000 10rd dddd rrrr, SBCI 0100 ..., CPC 0000 01rd ...
    const bool sbc_family =
        m.rfind("opcode 0x04", 0) == 0 || m.rfind("opcode 0x05", 0) == 0 || m.rfind("opcode 0x06", 0) == 0 ||
        m.rfind("opcode 0x07", 0) == 0 || m.rfind("opcode 0x08", 0) == 0 || m.rfind("opcode 0x09", 0) == 0 ||
        m.rfind("opcode 0x0a", 0) == 0 || m.rfind("opcode 0x0b", 0) == 0 || m.rfind("opcode 0x4", 0) == 0;
    EXPECT_TRUE(sbc_family) << m;
    if (m.find("SREG.H") != std::string::npos) named = true;
  }
  EXPECT_TRUE(named) << "no mismatch names SREG.H";
}

TEST(FastCoreMutant, TheExhaustiveArithmeticCatchesItToo) {
  const OpcodeFuzzReport report = ExhaustiveAlu(4);
  ASSERT_GT(report.mismatching_cases, 0u);
  // SBC r16, r17 (0x0b01), CPC (0x0701), SBCI r16, K (0x4...) and nothing else
  for (const std::string& m : report.first_mismatches) {
    const bool sbc_family =
        m.rfind("opcode 0x0b01", 0) == 0 || m.rfind("opcode 0x0701", 0) == 0 || m.rfind("opcode 0x4", 0) == 0;
    EXPECT_TRUE(sbc_family) << m;
  }
}

}  // namespace
}  // namespace cosim::test
