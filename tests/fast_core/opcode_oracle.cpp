#include "opcode_oracle.h"

#include <array>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <memory>
#include <random>
#include <stdexcept>

#include "cosim/fast_core.h"

extern "C" {
#include <simavr/avr_eeprom.h>
#include <simavr/sim_core.h>
}

namespace cosim::test {
namespace {

// Not cosim::AvrPtr: this file is also built into the mutant test, which
// links simavr and the core's two sources but not the emulator room.
struct AvrFree {
  void operator()(avr_t* avr) const noexcept {
    avr_terminate(avr);
    std::free(avr);
  }
};
using RawAvr = std::unique_ptr<avr_t, AvrFree>;

// Invalid opcodes and refused accesses log an error per case: not wanted here.
void Quiet(avr_t*, int, const char*, va_list) {}

RawAvr MakeMcu() {
  RawAvr avr(avr_make_mcu_by_name("atmega2560"));
  if (!avr || avr_init(avr.get()) != 0) throw std::runtime_error("simavr: no atmega2560");
  avr->frequency = 16'000'000;
  avr->log = 0;
  return avr;
}

constexpr avr_flashaddr_t kPc = 0x1000;  // where each case's instruction is

// One random machine: registers, SREG, SP, RAMPZ, EIND, SRAM and the two
// flash words after the opcode. The I/O space is what a reset leaves.
struct RandomState {
  std::array<std::uint8_t, 32> registers{};
  std::array<std::uint8_t, 8> sreg{};
  std::uint16_t sp = 0;
  std::uint8_t rampz = 0, eind = 0;
  std::size_t sram_offset = 0;  // into the shared random SRAM image
  std::uint16_t word1 = 0, word2 = 0;
};

// Pointers and the SP mostly inside SRAM, sometimes anywhere (the I/O space,
// past RAMEND: the refusals), so every path of an access is taken.
std::uint16_t RandomAddress(std::mt19937_64& rng, std::uint32_t ramend) {
  switch (rng() % 4) {
    case 0:
      return std::uint16_t(rng());
    case 1:
      return std::uint16_t(0x20 + rng() % 0x1e0);
    default:
      return std::uint16_t(0x200 + rng() % (ramend - 0x200 + 1));
  }
}

RandomState MakeState(std::mt19937_64& rng, std::uint32_t ramend, std::size_t sram_image_bytes) {
  RandomState s;
  for (auto& r : s.registers) r = std::uint8_t(rng());
  for (int pair : {26, 28, 30}) {  // X, Y, Z
    const std::uint16_t a = RandomAddress(rng, ramend);
    s.registers[std::size_t(pair)] = std::uint8_t(a);
    s.registers[std::size_t(pair + 1)] = std::uint8_t(a >> 8);
  }
  const std::uint64_t bits = rng();
  for (std::size_t i = 0; i < 8; ++i) s.sreg[i] = (bits >> i) & 1;
  s.sp = RandomAddress(rng, ramend);
  s.rampz = std::uint8_t(rng() % 8 == 0 ? rng() : rng() % 4);
  s.eind = std::uint8_t(rng() % 8 == 0 ? rng() : rng() % 2);
  s.sram_offset = std::size_t(rng() % (sram_image_bytes / 2));
  s.word1 = std::uint16_t(rng());
  s.word2 = std::uint16_t(rng());
  return s;
}

void Apply(avr_t* avr, const RandomState& s, std::uint16_t opcode, const std::vector<std::uint8_t>& sram_image) {
  avr_reset(avr);
  std::memcpy(avr->data, s.registers.data(), 32);
  std::memcpy(avr->data + 0x200, sram_image.data() + s.sram_offset, std::size_t(avr->ramend) + 1 - 0x200);
  for (std::size_t i = 0; i < 8; ++i) avr->sreg[i] = s.sreg[i];
  avr->data[R_SPL] = std::uint8_t(s.sp);
  avr->data[R_SPH] = std::uint8_t(s.sp >> 8);
  avr->data[avr->rampz] = s.rampz;
  avr->data[avr->eind] = s.eind;
  const std::uint16_t words[3] = {opcode, s.word1, s.word2};
  for (std::size_t i = 0; i < 3; ++i) {
    avr->flash[kPc + 2 * i] = std::uint8_t(words[i]);
    avr->flash[kPc + 2 * i + 1] = std::uint8_t(words[i] >> 8);
  }
  avr->pc = kPc;
  avr->cycle = 1000;
  avr->state = cpu_Running;
  avr->interrupt_state = 0;
  avr->run_cycle_count = 1;  // one instruction
}

const std::uint8_t* Eeprom(avr_t* avr) {
  avr_eeprom_desc_t desc{nullptr, 0, std::uint32_t(avr->e2end) + 1};
  avr_ioctl(avr, AVR_IOCTL_EEPROM_GET, &desc);  // its result is not 0 on success
  if (desc.ee == nullptr) throw std::runtime_error("no EEPROM");
  return desc.ee;
}

// What differs after the instruction, or "".
std::string Compare(avr_t* ref, avr_flashaddr_t ref_next, avr_t* fast, avr_flashaddr_t fast_next, bool spm) {
  char line[256];
  auto differs = [&](const char* what, std::uint64_t r, std::uint64_t f) {
    std::snprintf(line, sizeof line, "%s: reference 0x%" PRIx64 ", fast 0x%" PRIx64, what, r, f);
    return std::string(line);
  };
  if (ref_next != fast_next) return differs("next PC", ref_next, fast_next);
  if (ref->pc != fast->pc) return differs("PC", ref->pc, fast->pc);
  if (ref->cycle != fast->cycle) return differs("cycle", ref->cycle, fast->cycle);
  if (ref->state != fast->state) return differs("CPU state", std::uint64_t(ref->state), std::uint64_t(fast->state));
  if (ref->interrupt_state != fast->interrupt_state) {
    return differs("interrupt state", std::uint64_t(ref->interrupt_state), std::uint64_t(fast->interrupt_state));
  }
  if (ref->run_cycle_count != fast->run_cycle_count) {
    return differs("run_cycle_count", ref->run_cycle_count, fast->run_cycle_count);
  }
  for (std::size_t i = 0; i < 8; ++i) {
    if (ref->sreg[i] != fast->sreg[i]) {
      return differs((std::string("SREG.") + "CZNVSHTI"[i]).c_str(), ref->sreg[i], fast->sreg[i]);
    }
  }
  for (std::uint32_t a = 0; a <= ref->ramend; ++a) {
    if (ref->data[a] != fast->data[a]) {
      std::snprintf(line, sizeof line, "data[0x%04x]: reference 0x%02x, fast 0x%02x", a, ref->data[a], fast->data[a]);
      return line;
    }
  }
  const bool ref_fault = ref->fault.what != nullptr, fast_fault = fast->fault.what != nullptr;
  if (ref_fault != fast_fault ||
      (ref_fault && (std::strcmp(ref->fault.what, fast->fault.what) != 0 || ref->fault.pc != fast->fault.pc ||
                     ref->fault.address != fast->fault.address))) {
    return std::string("fault: reference ") + (ref_fault ? ref->fault.what : "none") + ", fast " +
           (fast_fault ? fast->fault.what : "none");
  }
  if (std::memcmp(Eeprom(ref), Eeprom(fast), std::size_t(ref->e2end) + 1) != 0) return "EEPROM differs";
  if (spm && std::memcmp(ref->flash, fast->flash, std::size_t(ref->flashend) + 1) != 0) return "flash differs";
  return {};
}

}  // namespace

OpcodeFuzzReport FuzzEveryOpcode(unsigned states, std::uint64_t seed, std::size_t max_reported) {
  avr_global_logger_set(&Quiet);
  RawAvr ref = MakeMcu();
  RawAvr fast = MakeMcu();
  FastCore core(fast.get());
  if (fast->run_one == avr_run_one) throw std::logic_error("the fast core is not installed");
  std::mt19937_64 rng(seed);
  std::vector<std::uint8_t> sram_image(2 * (std::size_t(ref->ramend) + 1));
  for (auto& b : sram_image) b = std::uint8_t(rng());

  OpcodeFuzzReport report;
  for (std::uint32_t opcode = 0; opcode <= 0xffff; ++opcode) {
    const bool spm = opcode == 0x95e8;
    for (unsigned n = 0; n < states; ++n) {
      const RandomState state = MakeState(rng, ref->ramend, sram_image.size());
      Apply(ref.get(), state, std::uint16_t(opcode), sram_image);
      Apply(fast.get(), state, std::uint16_t(opcode), sram_image);
      if (spm) {
        std::memcpy(fast->flash, ref->flash, std::size_t(ref->flashend) + 1);  // an earlier SPM may have written
        core.Invalidate();
      } else {
        core.Invalidate(kPc, kPc + 5);
      }
      const avr_flashaddr_t ref_next = avr_run_one(ref.get());
      const avr_flashaddr_t fast_next = fast->run_one(fast.get());
      ++report.cases;
      const std::string diff = Compare(ref.get(), ref_next, fast.get(), fast_next, spm);
      if (diff.empty()) continue;
      ++report.mismatching_cases;
      if (report.first_mismatches.size() < max_reported) {
        char head[64];
        std::snprintf(head, sizeof head, "opcode 0x%04x, state %u: ", opcode, n);
        report.first_mismatches.push_back(head + diff);
      }
    }
  }
  return report;
}

namespace {

// Two bare MCUs, one per core, set up alike for one-instruction cases with
// no reset in between (only registers and SREG change).
class AluBench {
 public:
  AluBench() : ref_(MakeMcu()), fast_(MakeMcu()), core_(fast_.get()) {}

  // One instruction `opcode` from r16 = a, r17 = b, r24:r25 = w, SREG = sreg.
  void Case(std::uint16_t opcode, std::uint8_t a, std::uint8_t b, std::uint16_t w, std::uint8_t sreg,
            OpcodeFuzzReport& report, std::size_t max_reported) {
    if (opcode != opcode_) {
      for (avr_t* avr : {ref_.get(), fast_.get()}) {
        avr->flash[kPc] = std::uint8_t(opcode);
        avr->flash[kPc + 1] = std::uint8_t(opcode >> 8);
      }
      core_.Invalidate(kPc, kPc + 1);
      opcode_ = opcode;
    }
    avr_flashaddr_t next[2];
    avr_t* avrs[2] = {ref_.get(), fast_.get()};
    for (int i = 0; i < 2; ++i) {
      avr_t* avr = avrs[i];
      avr->data[16] = a;
      avr->data[17] = b;
      avr->data[24] = std::uint8_t(w);
      avr->data[25] = std::uint8_t(w >> 8);
      for (int bit = 0; bit < 7; ++bit) avr->sreg[bit] = (sreg >> bit) & 1;  // I stays clear
      avr->pc = kPc;
      avr->cycle = 1000;
      avr->run_cycle_count = 1;
      avr->state = cpu_Running;
      next[i] = i == 0 ? avr_run_one(avr) : avr->run_one(avr);
    }
    ++report.cases;
    const avr_t* r = ref_.get();
    const avr_t* f = fast_.get();
    const bool same = next[0] == next[1] && r->cycle == f->cycle && r->pc == f->pc &&
                      std::memcmp(r->data, f->data, 32) == 0 && std::memcmp(r->sreg, f->sreg, 8) == 0;
    if (same) return;
    ++report.mismatching_cases;
    if (report.first_mismatches.size() < max_reported) {
      char line[160];
      std::snprintf(line, sizeof line, "opcode 0x%04x, r16 0x%02x, r17 0x%02x, r25:r24 0x%04x, SREG 0x%02x", opcode, a,
                    b, w, sreg);
      report.first_mismatches.push_back(line);
    }
  }

 private:
  RawAvr ref_, fast_;
  FastCore core_;
  std::uint32_t opcode_ = 0x10000;
};

constexpr std::uint16_t TwoRegisters(std::uint16_t base) {  // Rd = r16, Rr = r17
  return std::uint16_t(base | (1u << 9) | (16u << 4) | 1u);
}
constexpr std::uint16_t Immediate(std::uint16_t base, unsigned k) {  // Rd = r16
  return std::uint16_t(base | ((k & 0xF0) << 4) | (k & 0x0F));
}

}  // namespace

OpcodeFuzzReport ExhaustiveAlu(std::size_t max_reported) {
  avr_global_logger_set(&Quiet);
  AluBench bench;
  OpcodeFuzzReport report;
  // C and Z in, and the other flags in a fixed mix (S, V, N, H, T feed no
  // result but must come out right).
  const std::uint8_t flags_in[4] = {0x00, 0x01, 0x02, 0x5f};
  for (const std::uint16_t base : std::initializer_list<std::uint16_t>{0x0c00, 0x1c00, 0x1800, 0x0800, 0x1400, 0x0400,
                                                                       0x2000, 0x2800, 0x2400, 0x2c00}) {
    const std::uint16_t opcode = TwoRegisters(base);
    for (unsigned a = 0; a < 256; ++a)
      for (unsigned b = 0; b < 256; ++b)
        for (std::uint8_t sreg : flags_in)
          bench.Case(opcode, std::uint8_t(a), std::uint8_t(b), 0, sreg, report, max_reported);
  }
  for (const std::uint16_t base :
       std::initializer_list<std::uint16_t>{0x3000, 0x5000, 0x4000, 0x7000, 0x6000, 0xe000}) {
    for (unsigned k = 0; k < 256; ++k)
      for (unsigned a = 0; a < 256; ++a)
        for (std::uint8_t sreg : flags_in)
          bench.Case(Immediate(base, k), std::uint8_t(a), 0, 0, sreg, report, max_reported);
  }
  // The same with Rd = Rr = r16 (LSL, ROL, CLR, TST...: decoded apart)
  for (const std::uint16_t base : std::initializer_list<std::uint16_t>{0x0c00, 0x1c00, 0x1800, 0x0800, 0x1400, 0x0400,
                                                                       0x2000, 0x2800, 0x2400, 0x2c00}) {
    for (unsigned a = 0; a < 256; ++a)
      for (std::uint8_t sreg : flags_in)
        bench.Case(std::uint16_t(base | 0x0300), std::uint8_t(a), 0, 0, sreg, report, max_reported);
  }
  // COM NEG SWAP INC ASR LSR ROR DEC on r16 (1001 010d dddd 0xxx / 1010)
  for (const std::uint16_t low : std::initializer_list<std::uint16_t>{0x0, 0x1, 0x2, 0x3, 0x5, 0x6, 0x7, 0xa}) {
    const auto opcode = std::uint16_t(0x9400 | (16u << 4) | low);
    for (unsigned a = 0; a < 256; ++a)
      for (std::uint8_t sreg : flags_in) bench.Case(opcode, std::uint8_t(a), 0, 0, sreg, report, max_reported);
  }
  // ADIW / SBIW r24, K
  for (const std::uint16_t base : std::initializer_list<std::uint16_t>{0x9600, 0x9700}) {
    for (unsigned k = 0; k < 64; ++k) {
      const auto opcode = std::uint16_t(base | ((k & 0x30) << 2) | (k & 0x0F));
      for (unsigned w = 0; w < 65536; w += 16)
        for (std::uint8_t sreg : flags_in)
          bench.Case(opcode, 0, 0, std::uint16_t(w | (k & 15)), sreg, report, max_reported);
    }
  }
  // MUL r16, r17; MULS r16, r17; MULSU, FMUL, FMULS, FMULSU r16, r17
  for (std::uint16_t opcode :
       {std::uint16_t(0x9c00 | (1u << 9) | (16u << 4) | 1u), std::uint16_t(0x0201), std::uint16_t(0x0301),
        std::uint16_t(0x0309), std::uint16_t(0x0381), std::uint16_t(0x0389)}) {
    for (unsigned a = 0; a < 256; ++a)
      for (unsigned b = 0; b < 256; ++b)
        bench.Case(opcode, std::uint8_t(a), std::uint8_t(b), 0, 0x5f, report, max_reported);
  }
  return report;
}

}  // namespace cosim::test
