// Code that rewrites itself with SPM: a function is called, its flash page
// is filled, erased and written with new code by SPM (as a bootloader does),
// and it is called again. The fast core must run the new code (its decoded
// flash is dropped on SPM), exactly as the interpreter does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

#include "cosim/avr.h"
#include "cosim/fast_core.h"
#include "cosim/instruction_batch.h"

extern "C" {
#include <simavr/sim_core.h>
}

namespace cosim {
namespace {

// Hand-assembled AVR words.
constexpr std::uint16_t Ldi(int d, int k) {
  return std::uint16_t(0xE000 | ((k & 0xF0) << 4) | ((d - 16) << 4) | (k & 0x0F));
}
constexpr std::uint16_t Mov(int d, int r) { return std::uint16_t(0x2C00 | ((r & 0x10) << 5) | (d << 4) | (r & 0x0F)); }
constexpr std::uint16_t Out(int io, int r) {
  return std::uint16_t(0xB800 | ((io & 0x30) << 5) | (r << 4) | (io & 0x0F));
}
constexpr std::uint16_t kSpm = 0x95E8, kRet = 0x9508, kCall = 0x940E, kLoopHere = 0xCFFF;
constexpr int kSpmcsr = 0x37;                   // I/O address
constexpr std::uint16_t kFunctionWord = 0x200;  // byte 0x400: the first word of flash page 4

// Loads r0:r1 with `word` and fills the page buffer at Z with it.
void Fill(std::vector<std::uint16_t>& p, int z_low, std::uint16_t word) {
  p.insert(p.end(), {Ldi(30, z_low), Ldi(16, word & 0xFF), Mov(0, 16), Ldi(16, word >> 8), Mov(1, 16), Ldi(17, 0x01),
                     Out(kSpmcsr, 17), kSpm});
}

std::vector<std::uint16_t> Program() {
  std::vector<std::uint16_t> p = {kCall, kFunctionWord, Mov(2, 24), Ldi(31, 0x04)};  // r2 = the old code's answer
  Fill(p, 0x00, Ldi(24, 0x22));  // the new function: ldi r24, 0x22; ret
  Fill(p, 0x02, kRet);
  p.insert(p.end(), {Ldi(30, 0x00), Ldi(17, 0x03), Out(kSpmcsr, 17), kSpm,  // page erase
                     Ldi(17, 0x05), Out(kSpmcsr, 17), kSpm,                 // page write
                     kCall, kFunctionWord, Mov(3, 24), kLoopHere});         // r3 = the new code's answer
  return p;
}

struct Machine {
  AvrPtr avr;
  std::unique_ptr<FastCore> fast;
};

Machine RunSelfWritingProgram(bool fast) {
  Machine m;
  m.avr.reset(avr_make_mcu_by_name("atmega2560"));
  avr_t* avr = m.avr.get();
  avr_init(avr);
  avr->frequency = 16'000'000;
  const std::vector<std::uint16_t> program = Program();
  for (std::size_t i = 0; i < program.size(); ++i) {
    avr->flash[2 * i] = std::uint8_t(program[i]);
    avr->flash[2 * i + 1] = std::uint8_t(program[i] >> 8);
  }
  const std::uint16_t old_function[] = {Ldi(24, 0x11), kRet};
  for (std::size_t i = 0; i < 2; ++i) {
    avr->flash[2 * kFunctionWord + 2 * i] = std::uint8_t(old_function[i]);
    avr->flash[2 * kFunctionWord + 2 * i + 1] = std::uint8_t(old_function[i] >> 8);
  }
  if (fast) m.fast = std::make_unique<FastCore>(avr);
  while (avr->cycle < 2000 && avr->state == cpu_Running) RunBatch(avr, 2000 - avr->cycle);
  return m;
}

TEST(FastCoreSpm, RewrittenCodeRunsNewOnBothCores) {
  const Machine reference = RunSelfWritingProgram(false);
  const Machine fast = RunSelfWritingProgram(true);
  const avr_t* r = reference.avr.get();
  const avr_t* f = fast.avr.get();
  EXPECT_EQ(r->data[2], 0x11) << "the old function";
  EXPECT_EQ(r->data[3], 0x22) << "the interpreter ran the rewritten function";
  EXPECT_EQ(f->data[2], 0x11);
  EXPECT_EQ(f->data[3], 0x22) << "the fast core ran stale decoded code";
  EXPECT_EQ(r->cycle, f->cycle);
  EXPECT_EQ(r->pc, f->pc);
  EXPECT_TRUE(std::equal(r->data, r->data + r->ramend + 1, f->data)) << "the data space differs";
  EXPECT_TRUE(std::equal(r->flash, r->flash + r->flashend + 1, f->flash)) << "the flash differs";
}

}  // namespace
}  // namespace cosim
