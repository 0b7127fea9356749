// Firmware that reaches outside the MCU's memories: each access is refused
// by the patched simavr (patch 0044), never made in host memory, and the run
// ends `crashed` naming the address, the instruction's PC and its symbol.
// Run under the asan preset these tests also show the host memory untouched.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "cosim/engine.h"
#include "engine_test_util.h"
#include "fixture_path.h"

namespace cosim {
namespace {

constexpr double kMisbehavingRun_s = 0.05;
constexpr std::uint16_t kPortB = 0x25;  // data address of PORTB

struct Crash {
  RunResult result;
  std::uint32_t codeend = 0;
  std::uint16_t word_at_pc = 0;
  std::uint16_t next_word = 0;
  std::uint8_t portb = 0;
  std::vector<AvrLogLine> log;
};

Crash RunFixture(const std::string& name) {
  Engine engine(test::FirmwareScenario(test::FixtureElf(name), kMisbehavingRun_s));
  Crash crash;
  crash.result = engine.Run();
  const avr_t* avr = engine.avr().raw();
  crash.codeend = avr->codeend;
  crash.portb = avr->data[kPortB];
  crash.log = engine.avr().log();
  if (crash.result.site && crash.result.site->pc_byte_address + 3 <= avr->flashend) {
    const std::uint32_t pc = crash.result.site->pc_byte_address;
    crash.word_at_pc = std::uint16_t(avr->flash[pc] | (avr->flash[pc + 1] << 8));
    crash.next_word = std::uint16_t(avr->flash[pc + 2] | (avr->flash[pc + 3] << 8));
  }
  return crash;
}

std::string CodeRange(std::uint32_t codeend) {
  char text[32];
  std::snprintf(text, sizeof text, "(0x00000-0x%05X)", codeend - 1);
  return text;
}

// A crash of the fixture at its start (the fault comes within microseconds).
void ExpectEarlyCrash(const Crash& crash) {
  ASSERT_EQ(crash.result.outcome, Outcome::kCrashed) << crash.result.detail;
  ASSERT_TRUE(crash.result.site);
  EXPECT_LT(ToSeconds(crash.result.site->cycle, test::kFcpuHz), 0.001);
  for (const auto& line : crash.log) EXPECT_EQ(line.text.find('\x1b'), std::string::npos) << line.text;
}

TEST(MisbehavingFirmware, StorePastRamendIsRefusedAtTheSts) {
  const Crash c = RunFixture("oob_store");
  ExpectEarlyCrash(c);
  EXPECT_EQ(c.result.detail, "data write to 0xF000 outside the data memory (0x0000-0x21FF)");
  EXPECT_EQ(c.result.site->symbol.rfind("store_far+0x", 0), 0u) << c.result.site->symbol;
  EXPECT_EQ(c.word_at_pc & 0xFE0F, 0x9200) << "the PC names the STS";
  EXPECT_EQ(c.next_word, 0xF000);
  EXPECT_EQ(c.portb, 0x01) << "the CPU stopped at the store";
}

TEST(MisbehavingFirmware, LoadPastRamendIsRefusedAtTheLds) {
  const Crash c = RunFixture("oob_load");
  ExpectEarlyCrash(c);
  EXPECT_EQ(c.result.detail, "data read from 0xF000 outside the data memory (0x0000-0x21FF)");
  EXPECT_EQ(c.result.site->symbol.rfind("load_far+0x", 0), 0u) << c.result.site->symbol;
  EXPECT_EQ(c.word_at_pc & 0xFE0F, 0x9000) << "the PC names the LDS";
  EXPECT_EQ(c.next_word, 0xF000);
}

TEST(MisbehavingFirmware, PushThroughAGarbageStackPointerIsRefused) {
  const Crash c = RunFixture("sp_garbage_push");
  ExpectEarlyCrash(c);
  EXPECT_EQ(c.result.detail, "stack push to 0xF234 outside the data memory (0x0000-0x21FF)");
  EXPECT_EQ(c.result.site->symbol, "garbage_push+0x0");
}

// SP one below SRAM is a full stack, not an overflow: only the push after
// it writes outside (found by a stranger's firmware, which was stopped one
// push early).
TEST(MisbehavingFirmware, AStackFullToTheFirstSramByteRunsOnAndThePushPastItCrashes) {
  const Crash c = RunFixture("stack_to_the_floor");
  ExpectEarlyCrash(c);
  EXPECT_EQ(c.result.detail, "stack pointer outside SRAM");
  EXPECT_EQ(c.result.site->symbol, "push_past_floor+0x0");
  EXPECT_EQ(c.portb & 0x01, 0x01) << "the CPU ran past the push that filled the stack";
}

TEST(MisbehavingFirmware, CallThroughAGarbageStackPointerIsRefusedAtTheCall) {
  const Crash c = RunFixture("sp_garbage_call");
  ExpectEarlyCrash(c);
  EXPECT_EQ(c.result.detail, "return address push to 0xF234 outside the data memory (0x0000-0x21FF)");
  EXPECT_EQ(c.result.site->symbol.rfind("main+0x", 0), 0u) << c.result.site->symbol;
  const bool call = (c.word_at_pc & 0xFE0E) == 0x940E, rcall = (c.word_at_pc & 0xF000) == 0xD000;
  EXPECT_TRUE(call || rcall) << "the PC names the call, opcode " << std::hex << c.word_at_pc;
}

TEST(MisbehavingFirmware, EijmpIntoErasedFlashNamesTheJumpAndItsTarget) {
  const Crash c = RunFixture("wild_eijmp");
  ExpectEarlyCrash(c);
  EXPECT_EQ(c.result.detail, "eijmp to 0x3E000 outside the code " + CodeRange(c.codeend));
  EXPECT_EQ(c.result.site->symbol, "wild_jump+0x0");
  EXPECT_EQ(c.word_at_pc, 0x9419) << "the PC names the EIJMP";
}

TEST(MisbehavingFirmware, ReturnToASmashedAddressNamesTheRetAndItsTarget) {
  const Crash c = RunFixture("wild_ret");
  ExpectEarlyCrash(c);
  EXPECT_EQ(c.result.detail, "ret to 0x17DDE outside the code " + CodeRange(c.codeend));
  EXPECT_EQ(c.result.site->symbol, "smashed_return+0x0");
  EXPECT_EQ(c.word_at_pc, 0x9508) << "the PC names the RET";
}

TEST(MisbehavingFirmware, ElpmPastTheEndOfTheFlashIsRefused) {
  const Crash c = RunFixture("flash_past_end");
  ExpectEarlyCrash(c);
  EXPECT_EQ(c.result.detail, "flash read from 0x40000 outside the flash (0x00000-0x3FFFF)");
  EXPECT_EQ(c.result.site->symbol, "table_read+0x0");
  EXPECT_EQ(c.portb, 0x00) << "nothing was read into PORTB";
}

// simavr colours its invalid-opcode message for a terminal; no escape byte may
// reach the detail, the kept log or the messages that go to JSON and JUnit.
TEST(MisbehavingFirmware, SimavrMessagesKeepNoTerminalColour) {
  Scenario s = test::FirmwareScenario(test::FixtureElf("faults"), 0.5);
  s.steps.push_back(test::At(0.2, SerialWriteStep{"o"}));
  Engine engine(s);
  const RunResult r = engine.Run();
  ASSERT_EQ(r.outcome, Outcome::kCrashed) << r.detail;
  bool saw_opcode_line = false;
  for (const auto& line : engine.avr().log()) {
    EXPECT_EQ(line.text.find('\x1b'), std::string::npos) << line.text;
    if (line.text.find("Invalid Opcode") != std::string::npos) {
      saw_opcode_line = true;
      EXPECT_EQ(line.text.rfind("CORE: *** ", 0), 0u) << line.text;
    }
  }
  EXPECT_TRUE(saw_opcode_line);
  EXPECT_EQ(r.detail.find('\x1b'), std::string::npos) << r.detail;
  for (const auto& m : r.emulator_messages) EXPECT_EQ(m.find('\x1b'), std::string::npos) << m;
}

}  // namespace
}  // namespace cosim
