// The fast core against simavr's interpreter on every 16-bit opcode
// (opcode_oracle.h): no instruction may differ in anything the rest of
// simavr or the firmware can see.
#include <gtest/gtest.h>

#include "opcode_oracle.h"

namespace cosim::test {
namespace {

TEST(FastCoreOpcodes, EveryOpcodeFromRandomStatesMatchesTheInterpreter) {
  const OpcodeFuzzReport report = FuzzEveryOpcode(4, 20261225);
  EXPECT_EQ(report.cases, 4u * 65536u);
  EXPECT_EQ(report.mismatching_cases, 0u);
  for (const std::string& m : report.first_mismatches) ADD_FAILURE() << m;
}

TEST(FastCoreOpcodes, ArithmeticOverEveryOperandMatchesTheInterpreter) {
  const OpcodeFuzzReport report = ExhaustiveAlu();
  EXPECT_GT(report.cases, 4'000'000u);
  EXPECT_EQ(report.mismatching_cases, 0u);
  for (const std::string& m : report.first_mismatches) ADD_FAILURE() << m;
}

}  // namespace
}  // namespace cosim::test
