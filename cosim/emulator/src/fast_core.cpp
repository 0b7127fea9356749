#include "cosim/fast_core.h"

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
  decoded_.resize((std::size_t(avr->flashend) + 1) / 2);
  avr->run_one = &FastCore::RunThunk;
  avr->run_one_param = this;
}

FastCore::~FastCore() {
  avr_->run_one = avr_run_one;
  avr_->run_one_param = nullptr;
}

void FastCore::Invalidate() noexcept { std::fill(decoded_.begin(), decoded_.end(), Decoded{}); }

avr_flashaddr_t FastCore::RunThunk(avr_t* avr) noexcept { return static_cast<FastCore*>(avr->run_one_param)->Run(); }

const Decoded& FastCore::At(avr_flashaddr_t pc) noexcept {
  Decoded& d = decoded_[pc >> 1];
  if (d.op == Op::kUndecoded) d = fast_core::Decode({avr_->flash, avr_->flashend}, pc);
  return d;
}

namespace {

// simavr's avr_io_addr: the data addresses below this are registers and I/O
// (MAX_IOs + 31); SRAM starts here.
constexpr std::uint32_t kFirstDirectAddress = MAX_IOs + 31;

// The flag rules of sim_core.c, one for one.
struct Flags {
  std::uint8_t* s;

  void Zns(std::uint8_t res) const noexcept {
    s[S_Z] = res == 0;
    s[S_N] = (res >> 7) & 1;
    s[S_S] = s[S_N] ^ s[S_V];
  }
  void Zns16(std::uint16_t res) const noexcept {
    s[S_Z] = res == 0;
    s[S_N] = std::uint8_t((res >> 15) & 1);
    s[S_S] = s[S_N] ^ s[S_V];
  }
  void AddZns(std::uint8_t res, std::uint8_t rd, std::uint8_t rr) const noexcept {
    const std::uint8_t carry = std::uint8_t((rd & rr) | (rr & ~res) | (~res & rd));
    s[S_H] = (carry >> 3) & 1;
    s[S_C] = (carry >> 7) & 1;
    s[S_V] = (((rd & rr & ~res) | (~rd & ~rr & res)) >> 7) & 1;
    Zns(res);
  }
  void SubHcv(std::uint8_t res, std::uint8_t rd, std::uint8_t rr) const noexcept {
    const std::uint8_t borrow = std::uint8_t((~rd & rr) | (rr & res) | (res & ~rd));
    s[S_H] = (borrow >> 3) & 1;
    s[S_C] = (borrow >> 7) & 1;
    s[S_V] = (((rd & ~rr & ~res) | (~rd & rr & res)) >> 7) & 1;
  }
  void SubZns(std::uint8_t res, std::uint8_t rd, std::uint8_t rr) const noexcept {
    SubHcv(res, rd, rr);
    Zns(res);
  }
  // With carry in: Z only ever cleared (a multi-byte compare).
  void SubRzns(std::uint8_t res, std::uint8_t rd, std::uint8_t rr) const noexcept {
#ifdef COSIM_FAST_CORE_MUTANT
    // The deliberately broken handler of the oracle's own test: the half
    // carry of SBC/SBCI/CPC taken from bit 4 instead of bit 3.
    const std::uint8_t borrow = std::uint8_t((~rd & rr) | (rr & res) | (res & ~rd));
    s[S_H] = (borrow >> 4) & 1;
    s[S_C] = (borrow >> 7) & 1;
    s[S_V] = (((rd & ~rr & ~res) | (~rd & rr & res)) >> 7) & 1;
#else
    SubHcv(res, rd, rr);
#endif
    if (res) s[S_Z] = 0;
    s[S_N] = (res >> 7) & 1;
    s[S_S] = s[S_N] ^ s[S_V];
  }
  void Zcvs(std::uint8_t res, std::uint8_t vr) const noexcept {
    s[S_Z] = res == 0;
    s[S_C] = vr & 1;
    s[S_V] = s[S_N] ^ s[S_C];
    s[S_S] = s[S_N] ^ s[S_V];
  }
  void Zcnvs(std::uint8_t res, std::uint8_t vr) const noexcept {
    s[S_Z] = res == 0;
    s[S_C] = vr & 1;
    s[S_N] = res >> 7;
    s[S_V] = s[S_N] ^ s[S_C];
    s[S_S] = s[S_N] ^ s[S_V];
  }
  void Znv0s(std::uint8_t res) const noexcept {
    s[S_V] = 0;
    Zns(res);
  }
};

}  // namespace

// One batch, as avr_run_one runs it: instructions from avr->pc while the CPU
// runs, run_cycle_count lasts and no interrupt is to be looked at. avr->pc,
// avr->cycle and run_cycle_count are kept in memory exactly as the
// interpreter keeps them, so every callback an instruction triggers sees
// what it would see there: the instruction's own PC and its first cycle.
avr_flashaddr_t FastCore::Run() noexcept {
  avr_t* const avr = avr_;
  std::uint8_t* const data = avr->data;
  const Flags f{avr->sreg};
  std::uint8_t* const sreg = avr->sreg;
  const std::uint32_t ramend = avr->ramend;
  // GDB's run never calls us, but a stub may be attached without running.
  const bool direct = avr->gdb == nullptr;

  auto word_at = [data](unsigned r) { return std::uint16_t(data[r] | (data[r + 1] << 8)); };
  auto load = [&](std::uint16_t address) -> std::uint8_t {
    if (address >= kFirstDirectAddress && address <= ramend && direct) return data[address];
    return avr_core_get_ram(avr, address);
  };
  auto store = [&](std::uint16_t address, std::uint8_t v) {
    if (address >= kFirstDirectAddress && address <= ramend && direct) {
      data[address] = v;
    } else {
      avr_core_set_ram(avr, address, v);
    }
  };
  // The stack pointer directly unless a callback or an IRQ watches SPL/SPH
  // (then _avr_sp_set, which writes them through the I/O space).
  auto set_sp = [&](std::uint16_t sp) {
    const auto& lo = avr->io[AVR_DATA_TO_IO(R_SPL)];
    const auto& hi = avr->io[AVR_DATA_TO_IO(R_SPH)];
    if (lo.w.c || lo.irq || hi.w.c || hi.irq) {
      _avr_sp_set(avr, sp);
      return;
    }
    data[R_SPL] = std::uint8_t(sp);
    data[R_SPH] = std::uint8_t(sp >> 8);
    if (sp < avr->stack_floor) avr_raise_irq(&avr->stack_floor_irq, sp);
  };
  auto push8 = [&](std::uint8_t v) {
    const std::uint16_t sp = word_at(R_SPL);
    if (sp <= ramend && sp >= kFirstDirectAddress && direct) {
      data[sp] = v;
      set_sp(std::uint16_t(sp - 1));
    } else {
      avr_core_push8(avr, v);
    }
  };
  auto pop8 = [&]() -> std::uint8_t {
    const std::uint16_t sp = std::uint16_t(word_at(R_SPL) + 1);
    if (sp <= ramend && sp >= kFirstDirectAddress && direct) {
      const std::uint8_t v = data[sp];
      set_sp(sp);
      return v;
    }
    return avr_core_pop8(avr);
  };
  // _avr_push_addr for a 3-byte PC, directly when all three bytes are SRAM.
  auto push_pc = [&](avr_flashaddr_t next) {
    const std::uint16_t sp = word_at(R_SPL);
    if (sp <= ramend && sp >= kFirstDirectAddress + 2 && direct) {
      const avr_flashaddr_t word = next >> 1;
      data[sp] = std::uint8_t(word);
      data[sp - 1] = std::uint8_t(word >> 8);
      data[sp - 2] = std::uint8_t(word >> 16);
      set_sp(std::uint16_t(sp - 3));
    } else {
      _avr_push_addr(avr, next);
    }
  };
  auto pop_pc = [&]() -> avr_flashaddr_t {
    const std::uint16_t sp = word_at(R_SPL);
    if (std::uint32_t(sp) + 3 <= ramend && std::uint32_t(sp) + 1 >= kFirstDirectAddress && direct) {
      const avr_flashaddr_t word = (avr_flashaddr_t(data[sp + 1]) << 16) | (data[sp + 2] << 8) | data[sp + 3];
      set_sp(std::uint16_t(sp + 3));
      return word << 1;
    }
    return _avr_pop_addr(avr);
  };
  auto jump_target = [&](const char* what, avr_flashaddr_t target) {
    if (target >= avr->codeend || target > avr->flashend) return avr_core_jump_target(avr, what, target);
    return target;
  };

  for (;;) {
    const avr_flashaddr_t pc = avr->pc;
    if (pc >= avr->flashend || (pc & 1)) return avr_run_one(avr);  // the fetch fault, as it reports it
    const Decoded& d = At(pc);
    avr_flashaddr_t next = pc + 2;
    int cycle = 1;
    bool impure = false;  // called out: the CPU state or an interrupt may have changed
    const std::uint8_t vd = data[d.a];
    const std::uint8_t vr = data[d.b & 31];
    switch (d.op) {
      case Op::kUndecoded:
      case Op::kCount:
      case Op::kDelegate: return avr_run_one(avr);
      case Op::kNop: break;
      case Op::kAdd: {
        const std::uint8_t res = vd + vr;
        data[d.a] = res;
        f.AddZns(res, vd, vr);
      } break;
      case Op::kAdc: {
        const auto res = std::uint8_t(vd + vr + sreg[S_C]);
        data[d.a] = res;
        f.AddZns(res, vd, vr);
      } break;
      case Op::kSub: {
        const std::uint8_t res = vd - vr;
        data[d.a] = res;
        f.SubZns(res, vd, vr);
      } break;
      case Op::kSbc: {
        const auto res = std::uint8_t(vd - vr - sreg[S_C]);
        data[d.a] = res;
        f.SubRzns(res, vd, vr);
      } break;
      case Op::kCp: f.SubZns(std::uint8_t(vd - vr), vd, vr); break;
      case Op::kCpc: f.SubRzns(std::uint8_t(vd - vr - sreg[S_C]), vd, vr); break;
      case Op::kAnd: {
        const std::uint8_t res = vd & vr;
        data[d.a] = res;
        f.Znv0s(res);
      } break;
      case Op::kEor: {
        const std::uint8_t res = vd ^ vr;
        data[d.a] = res;
        f.Znv0s(res);
      } break;
      case Op::kOr: {
        const std::uint8_t res = vd | vr;
        data[d.a] = res;
        f.Znv0s(res);
      } break;
      case Op::kMov: data[d.a] = vr; break;
      case Op::kMovw:
        data[d.a] = data[d.b];
        data[d.a + 1] = data[d.b + 1];
        break;
      case Op::kMuls:
      case Op::kMulsu:
      case Op::kFmul:
      case Op::kFmuls:
      case Op::kFmulsu:
      case Op::kMul: {
        std::int16_t res = 0;
        std::uint8_t c = 0;
        switch (d.op) {
          case Op::kMuls: res = std::int16_t(std::int8_t(vr) * std::int8_t(vd)); break;
          case Op::kMulsu: res = std::int16_t(vr * std::int8_t(vd)); break;
          case Op::kFmul: res = std::int16_t(vr * vd); break;
          case Op::kFmuls: res = std::int16_t(std::int8_t(vr) * std::int8_t(vd)); break;
          case Op::kFmulsu: res = std::int16_t(vr * std::int8_t(vd)); break;
          default: res = std::int16_t(std::uint16_t(vd * vr)); break;
        }
        c = std::uint8_t((std::uint16_t(res) >> 15) & 1);
        if (d.op == Op::kFmul || d.op == Op::kFmuls || d.op == Op::kFmulsu) {
          res = std::int16_t(std::uint16_t(std::uint16_t(res) << 1));
        }
        data[0] = std::uint8_t(res);
        data[1] = std::uint8_t(std::uint16_t(res) >> 8);
        sreg[S_C] = c;
        sreg[S_Z] = res == 0;
        cycle = 2;
      } break;
      case Op::kCpse:
        if (vd == vr) {
          next += d.k;
          cycle += int(d.k / 2);
        }
        break;
      case Op::kCpi: f.SubZns(std::uint8_t(vd - d.b), vd, d.b); break;
      case Op::kSbci: {
        const auto res = std::uint8_t(vd - d.b - sreg[S_C]);
        data[d.a] = res;
        f.SubRzns(res, vd, d.b);
      } break;
      case Op::kSubi: {
        const std::uint8_t res = vd - d.b;
        data[d.a] = res;
        f.SubZns(res, vd, d.b);
      } break;
      case Op::kOri: {
        const std::uint8_t res = vd | d.b;
        data[d.a] = res;
        f.Znv0s(res);
      } break;
      case Op::kAndi: {
        const std::uint8_t res = vd & d.b;
        data[d.a] = res;
        f.Znv0s(res);
      } break;
      case Op::kLdi: data[d.a] = d.b; break;
      case Op::kCom: {
        const std::uint8_t res = 0xff - vd;
        data[d.a] = res;
        f.Znv0s(res);
        sreg[S_C] = 1;
      } break;
      case Op::kNeg: {
        const std::uint8_t res = 0x00 - vd;
        data[d.a] = res;
        sreg[S_H] = ((res >> 3) | (vd >> 3)) & 1;
        sreg[S_V] = res == 0x80;
        sreg[S_C] = res != 0;
        f.Zns(res);
      } break;
      case Op::kSwap: data[d.a] = std::uint8_t((vd >> 4) | (vd << 4)); break;
      case Op::kInc: {
        const std::uint8_t res = vd + 1;
        data[d.a] = res;
        sreg[S_V] = res == 0x80;
        f.Zns(res);
      } break;
      case Op::kDec: {
        const std::uint8_t res = vd - 1;
        data[d.a] = res;
        sreg[S_V] = res == 0x7f;
        f.Zns(res);
      } break;
      case Op::kAsr: {
        const std::uint8_t res = (vd >> 1) | (vd & 0x80);
        data[d.a] = res;
        f.Zcnvs(res, vd);
      } break;
      case Op::kLsr: {
        const std::uint8_t res = vd >> 1;
        data[d.a] = res;
        sreg[S_N] = 0;
        f.Zcvs(res, vd);
      } break;
      case Op::kRor: {
        const std::uint8_t res = (sreg[S_C] ? 0x80 : 0) | vd >> 1;
        data[d.a] = res;
        f.Zcnvs(res, vd);
      } break;
      case Op::kPush:
        push8(vd);
        cycle = 2;
        impure = true;
        break;
      case Op::kPop: {
        const std::uint8_t v = pop8();
        data[d.a] = v;
        cycle = 2;
        impure = true;
      } break;
      case Op::kAdiw:
      case Op::kSbiw: {
        const std::uint16_t vp = word_at(d.a);
        const bool add = d.op == Op::kAdiw;
        const std::uint16_t res = add ? std::uint16_t(vp + d.b) : std::uint16_t(vp - d.b);
        data[d.a + 1] = std::uint8_t(res >> 8);
        data[d.a] = std::uint8_t(res);
        if (add) {
          sreg[S_V] = ((~vp & res) >> 15) & 1;
          sreg[S_C] = ((~res & vp) >> 15) & 1;
        } else {
          sreg[S_V] = ((vp & ~res) >> 15) & 1;
          sreg[S_C] = ((res & ~vp) >> 15) & 1;
        }
        f.Zns16(res);
        cycle = 2;
      } break;
      case Op::kLddY:
      case Op::kLddZ: {
        const std::uint16_t base = word_at(d.op == Op::kLddY ? R_YL : R_ZL);
        const std::uint8_t v = load(std::uint16_t(base + d.b));
        data[d.a] = v;
        cycle = 2;
        impure = true;
      } break;
      case Op::kStdY:
      case Op::kStdZ: {
        const std::uint16_t base = word_at(d.op == Op::kStdY ? R_YL : R_ZL);
        store(std::uint16_t(base + d.b), vd);
        cycle = 2;
        impure = true;
      } break;
      case Op::kLdX:
      case Op::kLdXInc:
      case Op::kLdXDec:
      case Op::kLdYInc:
      case Op::kLdYDec:
      case Op::kLdZInc:
      case Op::kLdZDec: {
        const unsigned pointer = (d.op <= Op::kLdXDec) ? R_XL : (d.op <= Op::kLdYDec ? R_YL : R_ZL);
        const bool inc = d.op == Op::kLdXInc || d.op == Op::kLdYInc || d.op == Op::kLdZInc;
        const bool dec = d.op == Op::kLdXDec || d.op == Op::kLdYDec || d.op == Op::kLdZDec;
        std::uint16_t p = word_at(pointer);
        if (dec) --p;
        const std::uint8_t v = load(p);
        if (inc) ++p;
        data[pointer + 1] = std::uint8_t(p >> 8);
        data[pointer] = std::uint8_t(p);
        data[d.a] = v;
        cycle = 2;
        impure = true;
      } break;
      case Op::kStX:
      case Op::kStXInc:
      case Op::kStXDec:
      case Op::kStYInc:
      case Op::kStYDec:
      case Op::kStZInc:
      case Op::kStZDec: {
        const unsigned pointer = (d.op <= Op::kStXDec) ? R_XL : (d.op <= Op::kStYDec ? R_YL : R_ZL);
        const bool inc = d.op == Op::kStXInc || d.op == Op::kStYInc || d.op == Op::kStZInc;
        const bool dec = d.op == Op::kStXDec || d.op == Op::kStYDec || d.op == Op::kStZDec;
        std::uint16_t p = word_at(pointer);
        if (dec) --p;
        store(p, vd);
        if (inc) ++p;
        data[pointer + 1] = std::uint8_t(p >> 8);
        data[pointer] = std::uint8_t(p);
        cycle = 2;
        impure = true;
      } break;
      case Op::kLds: {
        const std::uint8_t v = load(std::uint16_t(d.k));
        data[d.a] = v;
        next = pc + 4;
        cycle = 2;
        impure = true;
      } break;
      case Op::kSts:
        store(std::uint16_t(d.k), vd);
        next = pc + 4;
        cycle = 2;
        impure = true;
        break;
      case Op::kLpmR0:
      case Op::kLpm:
      case Op::kLpmInc:
      case Op::kElpmR0:
      case Op::kElpm:
      case Op::kElpmInc: {
        const bool extended = d.op >= Op::kElpmR0;
        std::uint32_t z = word_at(R_ZL);
        if (extended) z |= std::uint32_t(data[avr->rampz]) << 16;
        const std::uint8_t v = avr_core_flash_read8(avr, z);
        data[(d.op == Op::kLpmR0 || d.op == Op::kElpmR0) ? 0 : d.a] = v;
        if (d.op == Op::kLpmInc || d.op == Op::kElpmInc) {
          ++z;
          if (extended) avr_core_set_ram(avr, avr->rampz, std::uint8_t(z >> 16));
          data[R_ZH] = std::uint8_t(z >> 8);
          data[R_ZL] = std::uint8_t(z);
        }
        cycle = 3;
        impure = true;
      } break;
      case Op::kIn: {
        const std::uint8_t v = avr_core_get_ram(avr, std::uint16_t(d.k));
        data[d.a] = v;
        impure = true;
      } break;
      case Op::kOut:
        avr_core_set_ram(avr, std::uint16_t(d.k), vd);
        impure = true;
        break;
      case Op::kCbi:
      case Op::kSbi: {
        const std::uint8_t v = avr_core_get_ram(avr, d.a);
        avr_core_set_ram(avr, d.a, d.op == Op::kSbi ? std::uint8_t(v | d.b) : std::uint8_t(v & ~d.b));
        cycle = 2;
        impure = true;
      } break;
      case Op::kSbic:
      case Op::kSbis: {
        const bool set = (avr_core_get_ram(avr, d.a) & d.b) != 0;
        if (set == (d.op == Op::kSbis)) {
          next += d.k;
          cycle += int(d.k / 2);
        }
        impure = true;
      } break;
      case Op::kBld: data[d.a] = std::uint8_t((vd & ~d.b) | (sreg[S_T] ? d.b : 0)); break;
      case Op::kBst: sreg[S_T] = (vd >> d.b) & 1; break;
      case Op::kSbrc:
      case Op::kSbrs:
        if (((vd & d.b) != 0) == (d.op == Op::kSbrs)) {
          next += d.k;
          cycle += int(d.k / 2);
        }
        break;
      case Op::kBset:
        if (d.a == S_I) {
          avr_sreg_set(avr, S_I, d.b);
          impure = true;
        } else {
          sreg[d.a] = d.b;
        }
        break;
      case Op::kBrbs:
      case Op::kBrbc:
        if ((sreg[d.a] != 0) == (d.op == Op::kBrbs)) {
          cycle = 2;
          next = d.k;
        }
        break;
      case Op::kRjmp:
        next = d.k;
        cycle = 2;
        break;
      case Op::kRcall:
        push_pc(next);
        next = d.k;
        cycle = 4;
        impure = true;
        break;
      case Op::kJmp:
        next = jump_target("jmp", d.k);
        cycle = 3;
        impure = true;
        break;
      case Op::kCall:
        push_pc(pc + 4);
        next = jump_target("call", d.k);
        cycle = 5;
        impure = true;
        break;
      case Op::kIjmp:
      case Op::kEijmp:
      case Op::kIcall:
      case Op::kEicall: {
        const bool extended = d.op == Op::kEijmp || d.op == Op::kEicall;
        const bool call = d.op == Op::kIcall || d.op == Op::kEicall;
        std::uint32_t z = word_at(R_ZL);
        if (extended) z |= std::uint32_t(data[avr->eind]) << 16;
        if (call) push_pc(next);
        next = jump_target(extended ? (call ? "eicall" : "eijmp") : (call ? "icall" : "ijmp"), z << 1);
        cycle = call ? 4 : 2;
        impure = true;
      } break;
      case Op::kReti:
        avr_sreg_set(avr, S_I, 1);
        avr_interrupt_reti(avr);
        next = jump_target("reti", pop_pc());
        cycle = 5;
        impure = true;
        break;
      case Op::kRet:
        next = jump_target("ret", pop_pc());
        cycle = 5;
        impure = true;
        break;
      case Op::kSleep:
        if (!avr_has_pending_interrupts(avr) || !sreg[S_I]) avr->state = cpu_Sleeping;
        impure = true;
        break;
      case Op::kWdr:
        avr_ioctl(avr, AVR_IOCTL_WATCHDOG_RESET, 0);
        impure = true;
        break;
      case Op::kSpm:
        avr_ioctl(avr, AVR_IOCTL_FLASH_SPM, 0);
        Invalidate();  // a page erase or write: every decode may be stale
        impure = true;
        break;
    }
    avr->cycle += avr_cycle_count_t(cycle);
    // The interpreter's own condition to go on; state changes only when an
    // instruction called out.
    if ((impure && avr->state != cpu_Running) || avr->run_cycle_count <= avr_cycle_count_t(cycle) ||
        avr->interrupt_state != 0) {
      return next;
    }
    avr->run_cycle_count -= avr_cycle_count_t(cycle);
    avr->pc = next;
  }
}

}  // namespace cosim
