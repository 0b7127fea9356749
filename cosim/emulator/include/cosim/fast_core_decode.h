#pragma once
// The fast core's decoded form of one flash word: what simavr's avr_run_one
// would do with the opcode there, worked out once. The decoder follows the
// interpreter's own switch (sim_core.c), so an opcode it treats oddly (the
// 0x0001-0x00ff "invalid" block, a BLD with bit 3 set, LDD with q = 0 as
// LD) decodes to the same behaviour; anything rare or odd decodes to
// kDelegate and runs on the interpreter itself.
#include <cstdint>

namespace cosim::fast_core {

enum class Op : std::uint8_t {
  kUndecoded = 0,  // not decoded yet (lazily, on first execution)
  kDelegate,       // executed by avr_run_one: invalid opcodes, BREAK, odd forms
  kNop,
  // two registers: a = d, b = r
  kAdd,
  kAdc,
  kSub,
  kSbc,
  kCp,
  kCpc,
  kAnd,
  kEor,
  kOr,
  kMov,
  kMovw,
  kMuls,
  kMulsu,
  kFmul,
  kFmuls,
  kFmulsu,
  kMul,
  kCpse,  // k = bytes skipped when equal (2 or 4)
  // register and immediate: a = d (16..31), b = K
  kCpi,
  kSbci,
  kSubi,
  kOri,
  kAndi,
  kLdi,
  // one register: a = d
  kCom,
  kNeg,
  kSwap,
  kInc,
  kDec,
  kAsr,
  kLsr,
  kRor,
  kPush,
  kPop,
  // register pairs with K: a = p (24, 26, 28, 30), b = K
  kAdiw,
  kSbiw,
  // loads and stores: a = d, b = q (LDD/STD)
  kLddY,
  kStdY,
  kLddZ,
  kStdZ,
  kLdX,
  kLdXInc,
  kLdXDec,
  kStX,
  kStXInc,
  kStXDec,
  kLdYInc,
  kLdYDec,
  kStYInc,
  kStYDec,
  kLdZInc,
  kLdZDec,
  kStZInc,
  kStZDec,
  kLds,  // k = address
  kSts,  // k = address
  kLpmR0,
  kLpm,
  kLpmInc,
  kElpmR0,
  kElpm,
  kElpmInc,
  // I/O: a = I/O data address, b = bit mask
  kIn,   // a = d, k = I/O data address
  kOut,  // a = d, k = I/O data address
  kCbi,
  kSbi,
  kSbic,  // k = bytes skipped
  kSbis,  // k = bytes skipped
  // bits of a register: a = d, b = mask (BST: b = bit number)
  kBld,
  kBst,
  kSbrc,  // k = bytes skipped
  kSbrs,  // k = bytes skipped
  // SREG: a = bit, b = value
  kBset,
  kBrbs,  // a = bit, k = target byte address
  kBrbc,  // a = bit, k = target byte address
  // flow: k = target byte address (JMP, CALL: unchecked; RJMP, RCALL: wrapped)
  kRjmp,
  kRcall,
  kJmp,
  kCall,
  kIjmp,
  kEijmp,
  kIcall,
  kEicall,
  kRet,
  kReti,
  // the rest
  kSleep,
  kWdr,
  kSpm,
  kCount
};

struct Decoded {
  Op op = Op::kUndecoded;
  std::uint8_t a = 0;
  std::uint8_t b = 0;
  std::uint8_t length = 2;  // bytes: 2, or 4 for LDS, STS, JMP, CALL
  std::uint32_t k = 0;
};
static_assert(sizeof(Decoded) == 8);

// The flash geometry a decode depends on: the instruction's own words, the
// next one's (a skip over a 2-word instruction) and RJMP's wrap.
struct FlashView {
  const std::uint8_t* flash;   // avr->flash: flashend + 1 bytes plus simavr's 2-byte guard
  std::uint32_t flashend;      // last byte address
};

// Decodes the instruction at byte address `pc` (even, < flashend).
Decoded Decode(const FlashView& flash, std::uint32_t pc) noexcept;

}  // namespace cosim::fast_core
