#include "cosim/fast_core.h"

#include <algorithm>
#include <stdexcept>

extern "C" {
#include <simavr/avr_flash.h>
#include <simavr/avr_watchdog.h>
#include <simavr/sim_core.h>
#include <simavr/sim_interrupts.h>
}

namespace cosim {

using fast_core::Decoded;
using fast_core::Op;

FastCore::FastCore(avr_t* avr) : avr_(avr) {
  if (avr->address_size != 3 || avr->eind == 0 || avr->rampz == 0) {
    throw std::invalid_argument(std::string("the fast core runs the ATmega2560 family, not ") + avr->mmcu);
  }
  decoded_.resize((std::size_t(avr->flashend) + 1) / 2 + kGuardEntries);
  Invalidate();
  avr->run_one = &FastCore::RunThunk;
  avr->run_one_param = this;
}

FastCore::~FastCore() {
  avr_->run_one = avr_run_one;
  avr_->run_one_param = nullptr;
}

void FastCore::Invalidate() noexcept {
  std::fill(decoded_.begin(), decoded_.end() - kGuardEntries, Decoded{});
  // Past the flash: the interpreter's fetch fault.
  std::fill(decoded_.end() - kGuardEntries, decoded_.end(), Decoded{Op::kDelegate, 0, 0, 2, 0});
}

void FastCore::Invalidate(avr_flashaddr_t first, avr_flashaddr_t last) noexcept {
  const std::size_t words = decoded_.size() - kGuardEntries;
  const std::size_t from = first >= 4 ? (first - 4) / 2 : 0;
  const std::size_t to = std::min<std::size_t>(last / 2 + 1, words);
  for (std::size_t i = from; i < to; ++i) decoded_[i] = Decoded{};
}

avr_flashaddr_t FastCore::RunThunk(avr_t* avr) noexcept { return static_cast<FastCore*>(avr->run_one_param)->Run(); }

namespace {

// simavr's avr_io_addr: the data addresses below this are registers and I/O
// (MAX_IOs + 31); SRAM starts here.
constexpr std::uint32_t kFirstDirectAddress = MAX_IOs + 31;

// LD/ST through X, Y, Z: Decoded::k (the opcode's low two bits).
constexpr std::uint32_t kPostIncrement = 1, kPreDecrement = 2;

// The flag rules of sim_core.c. The carry, borrow and overflow terms are
// the interpreter's, factored ((a & b) | (b & ~r) | (~r & a) is
// (a & b) | ((a | b) & ~r); its overflow term is (a ^ r) & (b ^ r) in bit 7),
// and S comes from the N and V just computed, not read back.
struct Flags {
  std::uint8_t* s;
  std::uint8_t& c_flag;  // SREG.C and SREG.Z: the executor's registers (FastCore::Run)
  std::uint8_t& z_flag;

  void Zns(std::uint8_t res) const noexcept {
    const auto n = std::uint8_t(res >> 7);
    z_flag = res == 0;
    s[S_N] = n;
    s[S_S] = n ^ s[S_V];
  }
  void Zns16(std::uint16_t res) const noexcept {
    const auto n = std::uint8_t(res >> 15);
    z_flag = res == 0;
    s[S_N] = n;
    s[S_S] = n ^ s[S_V];
  }
  void Nzvs(std::uint8_t res, std::uint8_t v) const noexcept {
    const auto n = std::uint8_t(res >> 7);
    s[S_V] = v;
    z_flag = res == 0;
    s[S_N] = n;
    s[S_S] = n ^ v;
  }
  void AddZns(std::uint8_t res, std::uint8_t rd, std::uint8_t rr) const noexcept {
    const unsigned carry = (rd & rr) | ((rd | rr) & ~unsigned(res));
    s[S_H] = (carry >> 3) & 1;
    c_flag = (carry >> 7) & 1;
    Nzvs(res, std::uint8_t((((rd ^ res) & (rr ^ res)) >> 7) & 1));
  }
  // H and C; the overflow.
  std::uint8_t SubHc(std::uint8_t res, std::uint8_t rd, std::uint8_t rr) const noexcept {
    const unsigned borrow = (~unsigned(rd) & rr) | (res & (~unsigned(rd) | rr));
    s[S_H] = (borrow >> 3) & 1;
    c_flag = (borrow >> 7) & 1;
    return std::uint8_t((((rd ^ rr) & (rd ^ res)) >> 7) & 1);
  }
  void SubZns(std::uint8_t res, std::uint8_t rd, std::uint8_t rr) const noexcept { Nzvs(res, SubHc(res, rd, rr)); }
  // With carry in: Z only ever cleared (a multi-byte compare).
  void SubRzns(std::uint8_t res, std::uint8_t rd, std::uint8_t rr) const noexcept {
#ifdef COSIM_FAST_CORE_MUTANT
    // The deliberately broken handler of the oracle's own test: the half
    // carry of SBC/SBCI/CPC taken from bit 4 instead of bit 3.
    const unsigned borrow = (~unsigned(rd) & rr) | (res & (~unsigned(rd) | rr));
    s[S_H] = (borrow >> 4) & 1;
    c_flag = (borrow >> 7) & 1;
    const auto v = std::uint8_t((((rd ^ rr) & (rd ^ res)) >> 7) & 1);
#else
    const std::uint8_t v = SubHc(res, rd, rr);
#endif
    const auto n = std::uint8_t(res >> 7);
    if (res) z_flag = 0;
    s[S_V] = v;
    s[S_N] = n;
    s[S_S] = n ^ v;
  }
  void Zcvs(std::uint8_t res, std::uint8_t vr) const noexcept {
    const auto c = std::uint8_t(vr & 1);
    const auto v = std::uint8_t(s[S_N] ^ c);
    z_flag = res == 0;
    c_flag = c;
    s[S_V] = v;
    s[S_S] = s[S_N] ^ v;
  }
  void Zcnvs(std::uint8_t res, std::uint8_t vr) const noexcept {
    const auto c = std::uint8_t(vr & 1);
    const auto n = std::uint8_t(res >> 7);
    const auto v = std::uint8_t(n ^ c);
    z_flag = res == 0;
    c_flag = c;
    s[S_N] = n;
    s[S_V] = v;
    s[S_S] = n ^ v;
  }
  void Znv0s(std::uint8_t res) const noexcept { Nzvs(res, 0); }
};

}  // namespace

// One batch, as avr_run_one runs it: instructions from avr->pc while the CPU
// runs, run_cycle_count lasts and no interrupt is to be looked at.
//
// The PC, the cycle and the count live in locals and are written back
// (sync) before anything outside is called and read again after it
// (reload), so every callback an instruction triggers sees what it would
// see in the interpreter: the instruction's own PC, its first cycle, the
// count left. Only an instruction that called out can change the CPU state
// or the interrupt state, so only those check them; a batch that starts
// with an interrupt to look at is the interpreter's (it is one instruction
// long unless that instruction clears it).
//
// Dispatch is one switch that every handler goes back to. Threaded dispatch
// (labels as values, each handler jumping on by itself) measured slower
// here: its edges are abnormal to GCC, which then keeps the entry and the
// count in memory at every handler instead of in registers.
//
// The helpers below must inline, or the PC, cycle and count they touch live
// on the stack instead of in registers.
#define COSIM_ALWAYS_INLINE __attribute__((always_inline))
avr_flashaddr_t FastCore::Run() noexcept {
  avr_t* const avr = avr_;
  if ((avr->pc & 1) != 0 || avr->pc >= avr->flashend || avr->interrupt_state != 0) return avr_run_one(avr);
  std::uint8_t* const data = avr->data;
  std::uint8_t* const sreg = avr->sreg;
  // C and Z live in registers through the batch (ADC, SBC, CPC and the
  // branches read them instruction after instruction) and are in
  // avr->sreg whenever anything outside can look: sync() writes them back.
  std::uint8_t c_flag = sreg[S_C];
  std::uint8_t z_flag = sreg[S_Z];
  const Flags f{sreg, c_flag, z_flag};
  Decoded* const table = decoded_.data();
  const std::uint32_t ramend = avr->ramend;
  const std::uint32_t flashend = avr->flashend;
  // GDB's run never calls us, but a stub may be attached without running.
  const bool direct = avr->gdb == nullptr;

  // The instruction executing and the one after it, as entries of the table:
  // the PC is where d is (here()), so it is not one more register to keep.
  Decoded* d = table + (avr->pc >> 1);
  Decoded* next_d = d;
  // The cycle an instruction starts at is cycle_base + (count_base - count):
  // one counter to keep per instruction, not two.
  avr_cycle_count_t cycle_base = avr->cycle;
  avr_cycle_count_t count_base = avr->run_cycle_count;
  avr_cycle_count_t count = count_base;
  int last_cycles = 0;  // the cycles of the instruction that ended the batch

  auto here = [&]() COSIM_ALWAYS_INLINE { return avr_flashaddr_t(d - table) * 2; };
  auto sync = [&]() COSIM_ALWAYS_INLINE {
    sreg[S_C] = c_flag;
    sreg[S_Z] = z_flag;
    avr->pc = here();
    avr->cycle = cycle_base + (count_base - count);
    avr->run_cycle_count = count;
  };
  auto reload = [&]() COSIM_ALWAYS_INLINE {
    c_flag = sreg[S_C];
    z_flag = sreg[S_Z];
    cycle_base = avr->cycle;
    count_base = count = avr->run_cycle_count;
  };
  // An SREG bit by number, where it lives now (by value: a reference to
  // c_flag or z_flag would keep them in memory).
  auto flag = [&](unsigned bit) COSIM_ALWAYS_INLINE -> std::uint8_t {
    return bit == S_C ? c_flag : bit == S_Z ? z_flag : sreg[bit];
  };
  auto set_flag = [&](unsigned bit, std::uint8_t v) COSIM_ALWAYS_INLINE {
    if (bit == S_C) {
      c_flag = v;
    } else if (bit == S_Z) {
      z_flag = v;
    } else {
      sreg[bit] = v;
    }
  };
  auto word_at = [data](unsigned r) COSIM_ALWAYS_INLINE { return std::uint16_t(data[r] | (data[r + 1] << 8)); };
  auto sram = [&](std::uint32_t first, std::uint32_t last)
                  COSIM_ALWAYS_INLINE { return first >= kFirstDirectAddress && last <= ramend && direct; };
  auto get_ram = [&](std::uint16_t address) COSIM_ALWAYS_INLINE -> std::uint8_t {
    sync();
    const std::uint8_t v = avr_core_get_ram(avr, address);
    reload();
    return v;
  };
  auto set_ram = [&](std::uint16_t address, std::uint8_t v) COSIM_ALWAYS_INLINE {
    sync();
    avr_core_set_ram(avr, address, v);
    reload();
  };
  auto load = [&](std::uint16_t address) COSIM_ALWAYS_INLINE -> std::uint8_t {
    return sram(address, address) ? data[address] : get_ram(address);
  };
  auto store = [&](std::uint16_t address, std::uint8_t v) COSIM_ALWAYS_INLINE {
    if (sram(address, address)) {
      data[address] = v;
    } else {
      set_ram(address, v);
    }
  };
  // The stack pointer directly unless a callback or an IRQ watches SPL/SPH
  // (then _avr_sp_set, which writes them through the I/O space).
  auto set_sp = [&](std::uint16_t sp) COSIM_ALWAYS_INLINE {
    const auto& lo = avr->io[AVR_DATA_TO_IO(R_SPL)];
    const auto& hi = avr->io[AVR_DATA_TO_IO(R_SPH)];
    if (lo.w.c || lo.irq || hi.w.c || hi.irq || sp < avr->stack_floor) {
      sync();
      _avr_sp_set(avr, sp);
      reload();
      return;
    }
    data[R_SPL] = std::uint8_t(sp);
    data[R_SPH] = std::uint8_t(sp >> 8);
  };
  auto push8 = [&](std::uint8_t v) COSIM_ALWAYS_INLINE {
    const std::uint16_t sp = word_at(R_SPL);
    if (sram(sp, sp)) {
      data[sp] = v;
      set_sp(std::uint16_t(sp - 1));
    } else {
      sync();
      avr_core_push8(avr, v);
      reload();
    }
  };
  auto pop8 = [&]() COSIM_ALWAYS_INLINE -> std::uint8_t {
    const auto sp = std::uint16_t(word_at(R_SPL) + 1);
    if (sram(sp, sp)) {
      const std::uint8_t v = data[sp];
      set_sp(sp);
      return v;
    }
    sync();
    const std::uint8_t v = avr_core_pop8(avr);
    reload();
    return v;
  };
  // _avr_push_addr and _avr_pop_addr for a 3-byte PC, directly when all
  // three bytes are SRAM.
  auto push_pc = [&](avr_flashaddr_t return_pc) COSIM_ALWAYS_INLINE {
    const std::uint16_t sp = word_at(R_SPL);
    if (sram(std::uint32_t(sp) - 2, sp) && sp >= 2) {
      const avr_flashaddr_t word = return_pc >> 1;
      data[sp] = std::uint8_t(word);
      data[sp - 1] = std::uint8_t(word >> 8);
      data[sp - 2] = std::uint8_t(word >> 16);
      set_sp(std::uint16_t(sp - 3));
    } else {
      sync();
      _avr_push_addr(avr, return_pc);
      reload();
    }
  };
  auto pop_pc = [&]() COSIM_ALWAYS_INLINE -> avr_flashaddr_t {
    const std::uint16_t sp = word_at(R_SPL);
    if (sram(std::uint32_t(sp) + 1, std::uint32_t(sp) + 3)) {
      const avr_flashaddr_t word =
          (avr_flashaddr_t(data[sp + 1]) << 16) | avr_flashaddr_t(data[sp + 2] << 8) | data[sp + 3];
      set_sp(std::uint16_t(sp + 3));
      return word << 1;
    }
    sync();
    const avr_flashaddr_t target = _avr_pop_addr(avr);
    reload();
    return target;
  };
  auto jump_target = [&](const char* what, avr_flashaddr_t target) COSIM_ALWAYS_INLINE {
    if (target < avr->codeend && target <= flashend) return target;
    sync();
    const avr_flashaddr_t checked = avr_core_jump_target(avr, what, target);
    reload();
    return checked;
  };
  auto skip = [&](bool taken) COSIM_ALWAYS_INLINE {
    next_d = d + 1;
    if (taken) next_d += d->k / 2;
    return taken ? 1 + int(d->k / 2) : 1;
  };

  // No bounds check: past the flash the table's guard entries delegate, and
  // every jump target is inside it (fast_core_decode.h).
#define DISPATCH() goto dispatch
  // The ends take the entry of the next instruction. The end of an
  // instruction that called nothing: only the count can end the batch.
#define END_AT(cycles, target)                \
  do {                                        \
    next_d = (target);                        \
    if (count <= avr_cycle_count_t(cycles)) { \
      last_cycles = (cycles);                 \
      goto done;                              \
    }                                         \
    count -= avr_cycle_count_t(cycles);       \
    d = next_d;                               \
    DISPATCH();                               \
  } while (0)
#define END(cycles) END_AT(cycles, d + 1)
  // The end of an instruction that may have called out: the CPU state and
  // the interrupt state may end the batch too. (`target` is evaluated once:
  // it may be a checked jump.)
#define END_CHECKED_AT(cycles, target)                            \
  do {                                                            \
    next_d = (target);                                            \
    if (avr->state != cpu_Running || avr->interrupt_state != 0) { \
      last_cycles = (cycles);                                     \
      goto done;                                                  \
    }                                                             \
    END_AT(cycles, next_d);                                       \
  } while (0)
#define END_CHECKED(cycles) END_CHECKED_AT(cycles, d + 1)
  // The entry of a byte address in the flash; of a jump's target once checked
  // (a refused one is the jumping instruction itself).
#define AT(address) (table + ((address) >> 1))
#define AT_CHECKED(what, target) AT(jump_target(what, target))
#define VD data[d->a]
#define VR data[d->b]

  DISPATCH();

dispatch:
  switch (d->op) {
#define COSIM_FAST_CORE_OP_CASE(name) \
  case Op::name:                      \
    goto L_##name;
    COSIM_FAST_CORE_OPS(COSIM_FAST_CORE_OP_CASE)
#undef COSIM_FAST_CORE_OP_CASE
    case Op::kCount:
      goto L_kDelegate;
  }

L_kUndecoded:
  *d = fast_core::Decode({avr->flash, flashend}, here());
  goto dispatch;
L_kDelegate:
  sync();
  return avr_run_one(avr);  // the fetch fault and the rare forms, as it reports them
L_kNop:
  END(1);
L_kAdd : {
  const std::uint8_t vd = VD, vr = VR;
  const auto res = std::uint8_t(vd + vr);
  VD = res;
  f.AddZns(res, vd, vr);
  END(1);
}
L_kAdc : {
  const std::uint8_t vd = VD, vr = VR;
  const auto res = std::uint8_t(vd + vr + c_flag);
  VD = res;
  f.AddZns(res, vd, vr);
  END(1);
}
// ADD/ADC Rd, Rd: the carry terms of AddZns with rd == rr reduce to rd
// itself (H = bit 3, C = bit 7), the overflow to (rd ^ res) in bit 7.
L_kLsl:
L_kRol : {
  const std::uint8_t vd = VD;
  const auto res = std::uint8_t((vd << 1) | (d->op == Op::kRol ? c_flag : 0));
  VD = res;
  sreg[S_H] = (vd >> 3) & 1;
  c_flag = vd >> 7;
  f.Nzvs(res, std::uint8_t((vd ^ res) >> 7));
  END(1);
}
L_kSub : {
  const std::uint8_t vd = VD, vr = VR;
  const auto res = std::uint8_t(vd - vr);
  VD = res;
  f.SubZns(res, vd, vr);
  END(1);
}
L_kSbc : {
  const std::uint8_t vd = VD, vr = VR;
  const auto res = std::uint8_t(vd - vr - c_flag);
  VD = res;
  f.SubRzns(res, vd, vr);
  END(1);
}
L_kCp : {
  const std::uint8_t vd = VD, vr = VR;
  f.SubZns(std::uint8_t(vd - vr), vd, vr);
  END(1);
}
L_kCpc : {
  const std::uint8_t vd = VD, vr = VR;
  f.SubRzns(std::uint8_t(vd - vr - c_flag), vd, vr);
  END(1);
}
L_kAnd : {
  const auto res = std::uint8_t(VD & VR);
  VD = res;
  f.Znv0s(res);
  END(1);
}
L_kEor : {
  const auto res = std::uint8_t(VD ^ VR);
  VD = res;
  f.Znv0s(res);
  END(1);
}
L_kOr : {
  const auto res = std::uint8_t(VD | VR);
  VD = res;
  f.Znv0s(res);
  END(1);
}
L_kMov:
  VD = VR;
  END(1);
L_kMovw:
  data[d->a] = data[d->b];
  data[d->a + 1] = data[d->b + 1];
  END(1);
L_kMuls:
L_kMulsu:
L_kFmul:
L_kFmuls:
L_kFmulsu:
L_kMul : {
  const std::uint8_t vd = VD, vr = VR;
  std::int16_t res = 0;
  switch (d->op) {
    case Op::kMuls:
    case Op::kFmuls:
      res = std::int16_t(std::int8_t(vr) * std::int8_t(vd));
      break;
    case Op::kMulsu:
    case Op::kFmulsu:
      res = std::int16_t(vr * std::int8_t(vd));
      break;
    default:
      res = std::int16_t(std::uint16_t(vr * vd));
      break;
  }
  const auto c = std::uint8_t((std::uint16_t(res) >> 15) & 1);
  if (d->op == Op::kFmul || d->op == Op::kFmuls || d->op == Op::kFmulsu) {
    res = std::int16_t(std::uint16_t(std::uint16_t(res) << 1));
  }
  data[0] = std::uint8_t(res);
  data[1] = std::uint8_t(std::uint16_t(res) >> 8);
  c_flag = c;
  z_flag = res == 0;
  END(2);
}
L_kCpse : {
  const int cycles = skip(VD == VR);
  END_AT(cycles, next_d);
}
L_kCpi : {
  const std::uint8_t vd = VD;
  f.SubZns(std::uint8_t(vd - d->b), vd, d->b);
  END(1);
}
L_kSbci : {
  const std::uint8_t vd = VD;
  const auto res = std::uint8_t(vd - d->b - c_flag);
  VD = res;
  f.SubRzns(res, vd, d->b);
  END(1);
}
L_kSubi : {
  const std::uint8_t vd = VD;
  const auto res = std::uint8_t(vd - d->b);
  VD = res;
  f.SubZns(res, vd, d->b);
  END(1);
}
L_kOri : {
  const auto res = std::uint8_t(VD | d->b);
  VD = res;
  f.Znv0s(res);
  END(1);
}
L_kAndi : {
  const auto res = std::uint8_t(VD & d->b);
  VD = res;
  f.Znv0s(res);
  END(1);
}
L_kLdi:
  VD = d->b;
  END(1);
L_kCom : {
  const auto res = std::uint8_t(0xff - VD);
  VD = res;
  f.Znv0s(res);
  c_flag = 1;
  END(1);
}
L_kNeg : {
  const std::uint8_t vd = VD;
  const auto res = std::uint8_t(0x00 - vd);
  VD = res;
  sreg[S_H] = ((res >> 3) | (vd >> 3)) & 1;
  sreg[S_V] = res == 0x80;
  c_flag = res != 0;
  f.Zns(res);
  END(1);
}
L_kSwap : {
  const std::uint8_t vd = VD;
  VD = std::uint8_t((vd >> 4) | (vd << 4));
  END(1);
}
L_kInc : {
  const auto res = std::uint8_t(VD + 1);
  VD = res;
  f.Nzvs(res, res == 0x80);
  END(1);
}
L_kDec : {
  const auto res = std::uint8_t(VD - 1);
  VD = res;
  f.Nzvs(res, res == 0x7f);
  END(1);
}
L_kAsr : {
  const std::uint8_t vd = VD;
  const auto res = std::uint8_t((vd >> 1) | (vd & 0x80));
  VD = res;
  f.Zcnvs(res, vd);
  END(1);
}
L_kLsr : {
  const std::uint8_t vd = VD;
  const auto res = std::uint8_t(vd >> 1);
  VD = res;
  sreg[S_N] = 0;
  f.Zcvs(res, vd);
  END(1);
}
L_kRor : {
  const std::uint8_t vd = VD;
  const auto res = std::uint8_t((c_flag ? 0x80 : 0) | vd >> 1);
  VD = res;
  f.Zcnvs(res, vd);
  END(1);
}
L_kPush:
  push8(VD);
  END_CHECKED(2);
L_kPop : {
  const std::uint8_t v = pop8();
  VD = v;
  END_CHECKED(2);
}
L_kAdiw:
L_kSbiw : {
  const std::uint16_t vp = word_at(d->a);
  const bool add = d->op == Op::kAdiw;
  const std::uint16_t res = add ? std::uint16_t(vp + d->b) : std::uint16_t(vp - d->b);
  data[d->a + 1] = std::uint8_t(res >> 8);
  data[d->a] = std::uint8_t(res);
  if (add) {
    sreg[S_V] = ((~vp & res) >> 15) & 1;
    c_flag = ((~res & vp) >> 15) & 1;
  } else {
    sreg[S_V] = ((vp & ~res) >> 15) & 1;
    c_flag = ((res & ~vp) >> 15) & 1;
  }
  f.Zns16(res);
  END(2);
}
L_kLddY:
L_kLddZ : {
  const std::uint16_t base = word_at(d->op == Op::kLddY ? R_YL : R_ZL);
  const std::uint8_t v = load(std::uint16_t(base + d->b));
  VD = v;
  END_CHECKED(2);
}
L_kStdY:
L_kStdZ : {
  const std::uint16_t base = word_at(d->op == Op::kStdY ? R_YL : R_ZL);
  store(std::uint16_t(base + d->b), VD);
  END_CHECKED(2);
}
L_kLdX:
L_kLdXInc:
L_kLdXDec:
L_kLdYInc:
L_kLdYDec:
L_kLdZInc:
L_kLdZDec : {
  std::uint16_t p = word_at(d->b);
  if (d->k == kPreDecrement) --p;
  const std::uint8_t v = load(p);
  if (d->k == kPostIncrement) ++p;
  data[d->b + 1] = std::uint8_t(p >> 8);
  data[d->b] = std::uint8_t(p);
  VD = v;
  END_CHECKED(2);
}
L_kStX:
L_kStXInc:
L_kStXDec:
L_kStYInc:
L_kStYDec:
L_kStZInc:
L_kStZDec : {
  const std::uint8_t vd = VD;
  std::uint16_t p = word_at(d->b);
  if (d->k == kPreDecrement) --p;
  store(p, vd);
  if (d->k == kPostIncrement) ++p;
  data[d->b + 1] = std::uint8_t(p >> 8);
  data[d->b] = std::uint8_t(p);
  END_CHECKED(2);
}
L_kLds : {
  const std::uint8_t v = load(std::uint16_t(d->k));
  VD = v;
  END_CHECKED_AT(2, d + 2);
}
L_kSts:
  store(std::uint16_t(d->k), VD);
  END_CHECKED_AT(2, d + 2);
L_kLpmR0:
L_kLpm:
L_kLpmInc:
L_kElpmR0:
L_kElpm:
L_kElpmInc : {
  const Op op = d->op;
  const bool extended = op >= Op::kElpmR0;
  std::uint32_t z = word_at(R_ZL);
  if (extended) z |= std::uint32_t(data[avr->rampz]) << 16;
  std::uint8_t v = 0;
  if (z <= flashend) {
    v = avr->flash[z];
  } else {
    sync();
    v = avr_core_flash_read8(avr, z);  // refused: the fault, and 0
    reload();
  }
  data[(op == Op::kLpmR0 || op == Op::kElpmR0) ? 0 : d->a] = v;
  if (op == Op::kLpmInc || op == Op::kElpmInc) {
    ++z;
    if (extended) set_ram(avr->rampz, std::uint8_t(z >> 16));
    data[R_ZH] = std::uint8_t(z >> 8);
    data[R_ZL] = std::uint8_t(z);
  }
  END_CHECKED(3);
}
L_kIn : {
  if (d->k == R_SREG) {
    // _avr_get_ram's SREG: the byte rebuilt from the bits (no I/O callback
    // or IRQ is ever called for it), kept in data[R_SREG] too.
    std::uint8_t v = std::uint8_t(c_flag | (z_flag << 1));
    for (unsigned bit = S_N; bit <= S_I; ++bit) v = std::uint8_t(v | (sreg[bit] << bit));
    data[R_SREG] = v;
    VD = v;
    END(1);
  }
  const std::uint8_t v = get_ram(std::uint16_t(d->k));
  VD = v;
  END_CHECKED(1);
}
L_kOut : {
  const auto& sreg_io = avr->io[AVR_DATA_TO_IO(R_SREG)];
  if (d->k == R_SREG && sreg_io.w.c == nullptr && sreg_io.irq == nullptr) {
    // _avr_set_r's SREG: every bit set as avr_sreg_set sets it; only a
    // change of I is seen outside (its IRQ), so only that calls out.
    const std::uint8_t v = VD;
    data[R_SREG] = v;
    c_flag = v & 1;
    z_flag = (v >> 1) & 1;
    for (unsigned bit = S_N; bit < S_I; ++bit) sreg[bit] = (v >> bit) & 1;
    const auto i = std::uint8_t(v >> 7);
    if (i == sreg[S_I]) {
      if (i == 0) avr->interrupt_state = 0;
      END_CHECKED(1);
    }
    sync();
    avr_sreg_set(avr, S_I, i);
    reload();
    END_CHECKED(1);
  }
  set_ram(std::uint16_t(d->k), VD);
  END_CHECKED(1);
}
L_kCbi:
L_kSbi : {
  const std::uint8_t v = get_ram(d->a);
  set_ram(d->a, d->op == Op::kSbi ? std::uint8_t(v | d->b) : std::uint8_t(v & ~d->b));
  END_CHECKED(2);
}
L_kSbic:
L_kSbis : {
  const bool set = (get_ram(d->a) & d->b) != 0;
  const int cycles = skip(set == (d->op == Op::kSbis));
  END_CHECKED_AT(cycles, next_d);
}
L_kBld:
  VD = std::uint8_t((VD & ~d->b) | (sreg[S_T] ? d->b : 0));
  END(1);
L_kBst:
  sreg[S_T] = (VD >> d->b) & 1;
  END(1);
L_kSbrc:
L_kSbrs : {
  const int cycles = skip(((VD & d->b) != 0) == (d->op == Op::kSbrs));
  END_AT(cycles, next_d);
}
L_kBset:
  if (d->a != S_I) {
    set_flag(d->a, d->b);
    END(1);
  }
  if (sreg[S_I] == d->b) {  // avr_sreg_set with no change of I: no IRQ, only CLI's interrupt state
    if (d->b == 0) avr->interrupt_state = 0;
    END_CHECKED(1);
  }
  sync();
  avr_sreg_set(avr, S_I, d->b);
  reload();
  END_CHECKED(1);
L_kBrbs:
  if (flag(d->a) != 0) END_AT(2, AT(d->k));
  END(1);
L_kBrbc:
  if (flag(d->a) == 0) END_AT(2, AT(d->k));
  END(1);
L_kRjmp:
  END_AT(2, AT(d->k));
L_kRcall:
  push_pc(here() + 2);
  END_CHECKED_AT(4, AT(d->k));
L_kJmp:
  END_CHECKED_AT(3, AT_CHECKED("jmp", d->k));
L_kCall:
  push_pc(here() + 4);
  END_CHECKED_AT(5, AT_CHECKED("call", d->k));
L_kIjmp:
  END_CHECKED_AT(2, AT_CHECKED("ijmp", avr_flashaddr_t(word_at(R_ZL)) << 1));
L_kEijmp:
  END_CHECKED_AT(2,
                 AT_CHECKED("eijmp", (avr_flashaddr_t(word_at(R_ZL)) | (avr_flashaddr_t(data[avr->eind]) << 16)) << 1));
L_kIcall : {
  const avr_flashaddr_t z = word_at(R_ZL);
  push_pc(here() + 2);
  END_CHECKED_AT(4, AT_CHECKED("icall", z << 1));
}
L_kEicall : {
  const avr_flashaddr_t z = word_at(R_ZL) | (avr_flashaddr_t(data[avr->eind]) << 16);
  push_pc(here() + 2);
  END_CHECKED_AT(4, AT_CHECKED("eicall", z << 1));
}
L_kRet:
  END_CHECKED_AT(5, AT_CHECKED("ret", pop_pc()));
L_kReti:
  sync();
  avr_sreg_set(avr, S_I, 1);
  avr_interrupt_reti(avr);
  reload();
  END_CHECKED_AT(5, AT_CHECKED("reti", pop_pc()));
L_kSleep:
  sync();
  if (!avr_has_pending_interrupts(avr) || !sreg[S_I]) avr->state = cpu_Sleeping;
  END_CHECKED(1);
L_kWdr:
  sync();
  avr_ioctl(avr, AVR_IOCTL_WATCHDOG_RESET, 0);
  reload();
  END_CHECKED(1);
L_kSpm:
  sync();
  avr_ioctl(avr, AVR_IOCTL_FLASH_SPM, 0);
  reload();
  Invalidate();  // a page erase or write: any decode may be stale
  END_CHECKED(1);

done:
  sreg[S_C] = c_flag;
  sreg[S_Z] = z_flag;
  avr->pc = here();
  avr->cycle = cycle_base + (count_base - count) + avr_cycle_count_t(last_cycles);
  avr->run_cycle_count = count;
  return avr_flashaddr_t(next_d - table) * 2;
#undef DISPATCH
#undef AT
#undef AT_CHECKED
#undef END_AT
#undef END
#undef END_CHECKED_AT
#undef END_CHECKED
#undef VD
#undef VR
}
#undef COSIM_ALWAYS_INLINE

}  // namespace cosim
