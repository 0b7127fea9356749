#pragma once
// The fast core's decoded form of one flash word: what simavr's avr_run_one
// would do with the opcode there, worked out once. The decoder follows the
// interpreter's own switch (sim_core.c), so an opcode it treats oddly (the
// 0x0001-0x00ff "invalid" block, a BLD with bit 3 set, LDD with q = 0 as
// LD) decodes to the same behaviour; anything rare or odd decodes to
// kDelegate and runs on the interpreter itself.
#include <cstdint>

namespace cosim::fast_core {

// Every operation, in the order of Op (the executor's dispatch table is built
// from the same list).
#define COSIM_FAST_CORE_OPS(X)                                                     \
  X(kUndecoded) /* not decoded yet (lazily, on first execution) */                 \
  X(kDelegate)  /* executed by avr_run_one: invalid opcodes, BREAK, odd forms */   \
  X(kNop)                                                                          \
  /* two registers: a = d, b = r */                                                \
  X(kAdd)                                                                          \
  X(kAdc)                                                                          \
  X(kLsl) /* ADD Rd, Rd: a = d */                                                  \
  X(kRol) /* ADC Rd, Rd: a = d */                                                  \
  X(kSub)                                                                          \
  X(kSbc)                                                                          \
  X(kCp)                                                                           \
  X(kCpc)                                                                          \
  X(kAnd)                                                                          \
  X(kEor)                                                                          \
  X(kOr)                                                                           \
  X(kMov)                                                                          \
  X(kMovw)                                                                         \
  X(kMuls)                                                                         \
  X(kMulsu)                                                                        \
  X(kFmul)                                                                         \
  X(kFmuls)                                                                        \
  X(kFmulsu)                                                                       \
  X(kMul)                                                                          \
  X(kCpse) /* k = bytes skipped when equal (2 or 4) */                             \
  /* register and immediate: a = d (16..31), b = K */                              \
  X(kCpi)                                                                          \
  X(kSbci)                                                                         \
  X(kSubi)                                                                         \
  X(kOri)                                                                          \
  X(kAndi)                                                                         \
  X(kLdi)                                                                          \
  /* one register: a = d */                                                        \
  X(kCom)                                                                          \
  X(kNeg)                                                                          \
  X(kSwap)                                                                         \
  X(kInc)                                                                          \
  X(kDec)                                                                          \
  X(kAsr)                                                                          \
  X(kLsr)                                                                          \
  X(kRor)                                                                          \
  X(kPush)                                                                         \
  X(kPop)                                                                          \
  /* register pairs with K: a = p (24, 26, 28, 30), b = K */                       \
  X(kAdiw)                                                                         \
  X(kSbiw)                                                                         \
  /* loads and stores: a = d; b = q (LDD/STD), or the pointer's low register */    \
  /* (LD/ST through X, Y, Z) with k = 1 post-increment, 2 pre-decrement */         \
  X(kLddY)                                                                         \
  X(kStdY)                                                                         \
  X(kLddZ)                                                                         \
  X(kStdZ)                                                                         \
  X(kLdX)                                                                          \
  X(kLdXInc)                                                                       \
  X(kLdXDec)                                                                       \
  X(kStX)                                                                          \
  X(kStXInc)                                                                       \
  X(kStXDec)                                                                       \
  X(kLdYInc)                                                                       \
  X(kLdYDec)                                                                       \
  X(kStYInc)                                                                       \
  X(kStYDec)                                                                       \
  X(kLdZInc)                                                                       \
  X(kLdZDec)                                                                       \
  X(kStZInc)                                                                       \
  X(kStZDec)                                                                       \
  X(kLds) /* k = address */                                                        \
  X(kSts) /* k = address */                                                        \
  X(kLpmR0)                                                                        \
  X(kLpm)                                                                          \
  X(kLpmInc)                                                                       \
  X(kElpmR0)                                                                       \
  X(kElpm)                                                                         \
  X(kElpmInc)                                                                      \
  /* I/O: a = I/O data address, b = bit mask */                                    \
  X(kIn)  /* a = d, k = I/O data address */                                        \
  X(kOut) /* a = d, k = I/O data address */                                        \
  X(kCbi)                                                                          \
  X(kSbi)                                                                          \
  X(kSbic) /* k = bytes skipped */                                                 \
  X(kSbis) /* k = bytes skipped */                                                 \
  /* bits of a register: a = d, b = mask (BST: b = bit number) */                  \
  X(kBld)                                                                          \
  X(kBst)                                                                          \
  X(kSbrc) /* k = bytes skipped */                                                 \
  X(kSbrs) /* k = bytes skipped */                                                 \
  /* SREG: a = bit, b = value */                                                   \
  X(kBset)                                                                         \
  X(kBrbs) /* a = bit, k = target byte address */                                  \
  X(kBrbc) /* a = bit, k = target byte address */                                  \
  /* flow: k = target byte address (JMP, CALL: unchecked; RJMP, RCALL: wrapped) */ \
  X(kRjmp)                                                                         \
  X(kRcall)                                                                        \
  X(kJmp)                                                                          \
  X(kCall)                                                                         \
  X(kIjmp)                                                                         \
  X(kEijmp)                                                                        \
  X(kIcall)                                                                        \
  X(kEicall)                                                                       \
  X(kRet)                                                                          \
  X(kReti)                                                                         \
  /* the rest */                                                                   \
  X(kSleep)                                                                        \
  X(kWdr)                                                                          \
  X(kSpm)

enum class Op : std::uint8_t {
#define COSIM_FAST_CORE_OP_ENUM(name) name,
  COSIM_FAST_CORE_OPS(COSIM_FAST_CORE_OP_ENUM)
#undef COSIM_FAST_CORE_OP_ENUM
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
  const std::uint8_t* flash;  // avr->flash: flashend + 1 bytes plus simavr's 2-byte guard
  std::uint32_t flashend;     // last byte address
};

// Decodes the instruction at byte address `pc` (even, < flashend).
Decoded Decode(const FlashView& flash, std::uint32_t pc) noexcept;

}  // namespace cosim::fast_core
