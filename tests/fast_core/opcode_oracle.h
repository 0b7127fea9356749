#pragma once
// Every 16-bit opcode, one instruction at a time from random CPU state, on
// simavr's interpreter and on the fast core, compared byte for byte after
// it: the next PC, the cycle, the CPU and interrupt state, SREG, all of the
// data space (registers, I/O, SRAM), EEPROM, the fault record, and the
// flash after an SPM.
#include <cstdint>
#include <string>
#include <vector>

namespace cosim::test {

struct OpcodeFuzzReport {
  std::uint64_t cases = 0;
  std::uint64_t mismatching_cases = 0;
  std::vector<std::string> first_mismatches;  // "opcode 0x0801, state 2: ..." (at most max_reported)
};

// `states` random states per opcode (second and third flash words random
// too), from `seed`.
OpcodeFuzzReport FuzzEveryOpcode(unsigned states, std::uint64_t seed, std::size_t max_reported = 8);

// The arithmetic and logic instructions over every operand value: ADD, ADC,
// SUB, SBC, CP, CPC, AND, OR, EOR, MOV (r16, r17) for every pair of values
// and every carry and zero flag in, and with r16 as both operands (LSL, ROL); CPI, SUBI, SBCI, ANDI, ORI, LDI for every
// K and value; COM, NEG, SWAP, INC, DEC, ASR, LSR, ROR for every value and
// carry; ADIW and SBIW for every K and 4096 words; the multiplications for
// every pair. Registers, SREG, cycle and PC compared after each.
OpcodeFuzzReport ExhaustiveAlu(std::size_t max_reported = 8);

}  // namespace cosim::test
