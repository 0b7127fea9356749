#include "cosim/fast_core_decode.h"

namespace cosim::fast_core {

namespace {

std::uint16_t Word(const FlashView& flash, std::uint32_t address) noexcept {
  return std::uint16_t(flash.flash[address] | (flash.flash[address + 1] << 8));
}

// simavr's _avr_is_instruction_32_bits, mask and all: with 0xfc0f it also
// takes ADIW/SBIW with K's low nibble 0xc..0xf for a 2-word instruction, and
// a skip then skips 4 bytes. The reference does; so must we.
bool SkipsTwoWords(const FlashView& flash, std::uint32_t next_pc) noexcept {
  const std::uint16_t o = Word(flash, next_pc) & 0xfc0f;
  return o == 0x9200 || o == 0x9000 || o == 0x940c || o == 0x940d || o == 0x940e || o == 0x940f;
}

std::uint8_t D5(std::uint32_t o) noexcept { return std::uint8_t((o >> 4) & 0x1f); }
std::uint8_t R5(std::uint32_t o) noexcept { return std::uint8_t(((o >> 5) & 0x10) | (o & 0xf)); }
std::uint8_t H4(std::uint32_t o) noexcept { return std::uint8_t(16 + ((o >> 4) & 0xf)); }
std::uint8_t K8(std::uint32_t o) noexcept { return std::uint8_t(((o & 0x0f00) >> 4) | (o & 0xf)); }
std::uint8_t Q6(std::uint32_t o) noexcept {
  return std::uint8_t(((o & 0x2000) >> 8) | ((o & 0x0c00) >> 7) | (o & 0x7));
}
std::uint8_t Io5(std::uint32_t o) noexcept { return std::uint8_t(((o >> 3) & 0x1f) + 32); }

Decoded Make(Op op, std::uint8_t a = 0, std::uint8_t b = 0, std::uint32_t k = 0, std::uint8_t length = 2) noexcept {
  return Decoded{op, a, b, length, k};
}

Decoded Skip(Op op, std::uint8_t a, std::uint8_t b, const FlashView& flash, std::uint32_t pc) noexcept {
  return Make(op, a, b, SkipsTwoWords(flash, pc + 2) ? 4u : 2u);
}

Decoded Decode0(std::uint32_t o) noexcept {
  if (o == 0x0000) return Make(Op::kNop);
  switch (o & 0xfc00) {
    case 0x0400:
      return Make(Op::kCpc, D5(o), R5(o));
    case 0x0c00:
      // LSL is ADD Rd, Rd: its flags are far simpler (the shift ROL/LSL chains of division loops)
      return Make(D5(o) == R5(o) ? Op::kLsl : Op::kAdd, D5(o), R5(o));
    case 0x0800:
      return Make(Op::kSbc, D5(o), R5(o));
    default:
      break;
  }
  switch (o & 0xff00) {
    case 0x0100:
      return Make(Op::kMovw, std::uint8_t(((o >> 4) & 0xf) << 1), std::uint8_t((o & 0xf) << 1));
    case 0x0200:
      return Make(Op::kMuls, std::uint8_t(16 + ((o >> 4) & 0xf)), std::uint8_t(16 + (o & 0xf)));
    case 0x0300: {
      const auto d = std::uint8_t(16 + ((o >> 4) & 0x7)), r = std::uint8_t(16 + (o & 0x7));
      switch (o & 0x88) {
        case 0x00:
          return Make(Op::kMulsu, d, r);
        case 0x08:
          return Make(Op::kFmul, d, r);
        case 0x80:
          return Make(Op::kFmuls, d, r);
        default:
          return Make(Op::kFmulsu, d, r);
      }
    }
    default:
      return Make(Op::kDelegate);
  }
}

Decoded Decode1(std::uint32_t o, const FlashView& flash, std::uint32_t pc) noexcept {
  switch (o & 0xfc00) {
    case 0x1800:
      return Make(Op::kSub, D5(o), R5(o));
    case 0x1000:
      return Skip(Op::kCpse, D5(o), R5(o), flash, pc);
    case 0x1400:
      return Make(Op::kCp, D5(o), R5(o));
    default:
      return Make(D5(o) == R5(o) ? Op::kRol : Op::kAdc, D5(o), R5(o));
  }
}

Decoded Decode2(std::uint32_t o) noexcept {
  switch (o & 0xfc00) {
    case 0x2000:
      return Make(Op::kAnd, D5(o), R5(o));
    case 0x2400:
      return Make(Op::kEor, D5(o), R5(o));
    case 0x2800:
      return Make(Op::kOr, D5(o), R5(o));
    default:
      return Make(Op::kMov, D5(o), R5(o));
  }
}

Decoded DecodeLdd(std::uint32_t o) noexcept {
  const bool store = (o & 0x0200) != 0;
  if (o & 0x0008) return Make(store ? Op::kStdY : Op::kLddY, D5(o), Q6(o));
  return Make(store ? Op::kStdZ : Op::kLddZ, D5(o), Q6(o));
}

// 1001 0xxx with the low nibble naming the form (the interpreter's 0xfe0f switch).
Decoded Decode9LoadStore(std::uint32_t o, const FlashView& flash, std::uint32_t pc) noexcept {
  const std::uint8_t d = D5(o);
  switch (o & 0xfe0f) {
    case 0x9000:
      return Make(Op::kLds, d, 0, Word(flash, pc + 2), 4);
    case 0x9004:
      return Make(Op::kLpm, d);
    case 0x9005:
      return Make(Op::kLpmInc, d);
    case 0x9006:
      return Make(Op::kElpm, d);
    case 0x9007:
      return Make(Op::kElpmInc, d);
    case 0x900c:
      return Make(Op::kLdX, d, 26, o & 3);
    case 0x900d:
      return Make(Op::kLdXInc, d, 26, o & 3);
    case 0x900e:
      return Make(Op::kLdXDec, d, 26, o & 3);
    case 0x920c:
      return Make(Op::kStX, d, 26, o & 3);
    case 0x920d:
      return Make(Op::kStXInc, d, 26, o & 3);
    case 0x920e:
      return Make(Op::kStXDec, d, 26, o & 3);
    case 0x9009:
      return Make(Op::kLdYInc, d, 28, o & 3);
    case 0x900a:
      return Make(Op::kLdYDec, d, 28, o & 3);
    case 0x9209:
      return Make(Op::kStYInc, d, 28, o & 3);
    case 0x920a:
      return Make(Op::kStYDec, d, 28, o & 3);
    case 0x9200:
      return Make(Op::kSts, d, 0, Word(flash, pc + 2), 4);
    case 0x9001:
      return Make(Op::kLdZInc, d, 30, o & 3);
    case 0x9002:
      return Make(Op::kLdZDec, d, 30, o & 3);
    case 0x9201:
      return Make(Op::kStZInc, d, 30, o & 3);
    case 0x9202:
      return Make(Op::kStZDec, d, 30, o & 3);
    case 0x900f:
      return Make(Op::kPop, d);
    case 0x920f:
      return Make(Op::kPush, d);
    case 0x9400:
      return Make(Op::kCom, d);
    case 0x9401:
      return Make(Op::kNeg, d);
    case 0x9402:
      return Make(Op::kSwap, d);
    case 0x9403:
      return Make(Op::kInc, d);
    case 0x9405:
      return Make(Op::kAsr, d);
    case 0x9406:
      return Make(Op::kLsr, d);
    case 0x9407:
      return Make(Op::kRor, d);
    case 0x940a:
      return Make(Op::kDec, d);
    case 0x940c:
    case 0x940d:
    case 0x940e:
    case 0x940f: {
      const std::uint32_t high = ((o & 0x01f0) >> 3) | (o & 1);
      const std::uint32_t target = ((high << 16) | Word(flash, pc + 2)) << 1;
      return Make((o & 0x2) ? Op::kCall : Op::kJmp, 0, 0, target, 4);
    }
    default:
      return Make(Op::kUndecoded);  // not this group
  }
}

Decoded Decode9(std::uint32_t o, const FlashView& flash, std::uint32_t pc) noexcept {
  if ((o & 0xff0f) == 0x9408) return Make(Op::kBset, std::uint8_t((o >> 4) & 7), (o & 0x0080) == 0);
  switch (o) {
    case 0x9588:
      return Make(Op::kSleep);
    case 0x95a8:
      return Make(Op::kWdr);
    case 0x95e8:
      return Make(Op::kSpm);
    case 0x9409:
      return Make(Op::kIjmp);
    case 0x9419:
      return Make(Op::kEijmp);
    case 0x9509:
      return Make(Op::kIcall);
    case 0x9519:
      return Make(Op::kEicall);
    case 0x9518:
      return Make(Op::kReti);
    case 0x9508:
      return Make(Op::kRet);
    case 0x95c8:
      return Make(Op::kLpmR0);
    case 0x95d8:
      return Make(Op::kElpmR0);
    case 0x9598:
      return Make(Op::kDelegate);  // BREAK: the debugger's, never the fast core's
    default:
      break;
  }
  if (const Decoded d = Decode9LoadStore(o, flash, pc); d.op != Op::kUndecoded) return d;
  switch (o & 0xff00) {
    case 0x9600:
    case 0x9700: {
      const auto p = std::uint8_t(24 + ((o >> 3) & 0x6));
      const auto k = std::uint8_t(((o & 0x00c0) >> 2) | (o & 0xf));
      return Make((o & 0x0100) ? Op::kSbiw : Op::kAdiw, p, k);
    }
    case 0x9800:
      return Make(Op::kCbi, Io5(o), std::uint8_t(1u << (o & 7)));
    case 0x9900:
      return Skip(Op::kSbic, Io5(o), std::uint8_t(1u << (o & 7)), flash, pc);
    case 0x9a00:
      return Make(Op::kSbi, Io5(o), std::uint8_t(1u << (o & 7)));
    case 0x9b00:
      return Skip(Op::kSbis, Io5(o), std::uint8_t(1u << (o & 7)), flash, pc);
    default:
      break;
  }
  if ((o & 0xfc00) == 0x9c00) return Make(Op::kMul, D5(o), R5(o));
  return Make(Op::kDelegate);
}

Decoded DecodeF(std::uint32_t o, const FlashView& flash, std::uint32_t pc) noexcept {
  switch (o & 0xfe00) {
    case 0xf000:
    case 0xf200:
    case 0xf400:
    case 0xf600: {
      const int offset = std::int16_t(std::uint16_t(o << 6)) >> 9;
      // unsigned, as the interpreter's new_pc + o * 2: a branch below 0 wraps
      const std::uint32_t target = pc + 2 + std::uint32_t(offset * 2);
      // A branch out of the flash (below 0, or past the end) is the
      // interpreter's: the fast core's dispatch has no bounds check.
      if (target >= flash.flashend) return Make(Op::kDelegate);
      return Make((o & 0x0400) == 0 ? Op::kBrbs : Op::kBrbc, std::uint8_t(o & 7), 0, target);
    }
    case 0xf800:
      return Make(Op::kBld, D5(o), std::uint8_t(1u << (o & 7)));
    case 0xfa00:
      return Make(Op::kBst, D5(o), std::uint8_t(o & 7));
    case 0xfc00:
      return Skip(Op::kSbrc, D5(o), std::uint8_t(1u << (o & 7)), flash, pc);
    default:
      return Skip(Op::kSbrs, D5(o), std::uint8_t(1u << (o & 7)), flash, pc);
  }
}

}  // namespace

Decoded Decode(const FlashView& flash, std::uint32_t pc) noexcept {
  const std::uint32_t o = Word(flash, pc);
  const std::uint32_t next = pc + 2;
  switch (o & 0xf000) {
    case 0x0000:
      return Decode0(o);
    case 0x1000:
      return Decode1(o, flash, pc);
    case 0x2000:
      return Decode2(o);
    case 0x3000:
      return Make(Op::kCpi, H4(o), K8(o));
    case 0x4000:
      return Make(Op::kSbci, H4(o), K8(o));
    case 0x5000:
      return Make(Op::kSubi, H4(o), K8(o));
    case 0x6000:
      return Make(Op::kOri, H4(o), K8(o));
    case 0x7000:
      return Make(Op::kAndi, H4(o), K8(o));
    case 0x8000:
    case 0xa000:
      return DecodeLdd(o);
    case 0x9000:
      return Decode9(o, flash, pc);
    case 0xb000: {
      const auto a = std::uint8_t(((((o >> 9) & 3) << 4) | (o & 0xf)) + 32);
      return Make((o & 0x0800) ? Op::kOut : Op::kIn, D5(o), 0, a);
    }
    case 0xc000:
    case 0xd000: {
      const int offset = std::int16_t(std::uint16_t((o << 4) & 0xffff)) >> 3;
      const std::uint32_t target = (next + std::uint32_t(offset)) % (flash.flashend + 1);
      return Make((o & 0x1000) ? Op::kRcall : Op::kRjmp, 0, 0, target);
    }
    case 0xe000:
      return Make(Op::kLdi, H4(o), K8(o));
    default:
      return DecodeF(o, flash, pc);
  }
}

}  // namespace cosim::fast_core
