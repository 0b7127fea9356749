#pragma once
// Exact interrupt timing of the emulated MCU, from simavr's per-vector
// "pending" and "running" IRQs and the SREG I-bit IRQ of our patch 0040.
// Nothing runs per instruction: every measurement is taken in a hook that
// simavr calls anyway, or in a one-cycle timer armed at entry and at RETI.
//
// Where simavr raises the IRQs, and how that is corrected:
// - "pending" rises inside avr_raise_interrupt(), at the instruction boundary
//   at which the flag is set: `raised` is avr->cycle there (only when the
//   interrupt is enabled; a flag raised while masked starts no latency).
//   It falls when the flag is cleared: by software, or by the entry itself,
//   which clears it at the entry's cycle just before "running" rises.
// - "running" rises inside avr_service_interrupts(), before the CPU executes
//   anything at the vector, and possibly before simavr has charged the
//   entry cycles. So the first handler instruction is taken from a timer
//   armed there for the next cycle: it fires after exactly one instruction,
//   the vector's JMP, when avr->cycle is the handler's first cycle.
// - "running" falls inside RETI, at RETI's first cycle; a second one-cycle
//   timer fires once RETI has completed.
// - The start of the response is handler_start - JMP - 5 (the ATmega2560's
//   interrupt response, datasheet 7.8.1), not simavr's internal order; the
//   fixture test checks that simavr charges exactly that.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "cosim/avr.h"
#include "cosim/cycle_histogram.h"
#include "cosim/elf_symbols.h"

namespace cosim {

// ATmega2560 (3-byte PC): cycles from the end of the current instruction to
// the first instruction at the vector (datasheet 7.8.1 "Interrupt Response Time").
inline constexpr std::uint64_t kInterruptResponseCycles = 5;

// One serviced interrupt, in CPU cycles.
struct IsrEvent {
  int vector = 0;          // avr-gcc number: 5 = INT4 (__vector_5)
  Cycles raised;           // flag set while enabled (== accepted - wait when unknown)
  Cycles accepted;         // the CPU began the response (I cleared, PC pushed)
  Cycles handler_start;    // first instruction of the handler (after the vector's jump)
  Cycles reti_end;         // RETI completed
  int depth = 1;           // 1: not nested in another ISR
  bool raise_seen = true;  // false: entered without a raise the profiler saw
};

// For a VCD writer or a trace: called from simavr's hooks, so noexcept.
// Times may lie a few cycles before the call (accepted is computed).
class IsrObserver {
 public:
  virtual ~IsrObserver() = default;
  // At the handler's first instruction; reti_end is not yet known.
  virtual void OnIsrEntered(const IsrEvent& event) noexcept = 0;
  // Once RETI has completed.
  virtual void OnIsrReturned(const IsrEvent& event) noexcept = 0;
};

struct VectorTiming {
  int vector = 0;
  std::string name;     // "INT4"
  std::string handler;  // "__vector_5"; "" when the ELF has no such symbol
  std::uint64_t raised_count = 0;
  CycleStats latency;                  // raised -> handler_start
  CycleStats duration;                 // handler_start -> reti_end, nested ISRs included
  std::uint64_t self_cycles = 0;       // accepted -> reti_end summed, nested ISRs excluded
  std::uint64_t nested_count = 0;      // times it ran inside another ISR
  std::uint64_t preempting_count = 0;  // times another ISR ran inside it
};

// A stretch of time with SREG's I bit clear.
struct IrqOffStretch {
  enum class Cause { kNone, kInstruction, kIsrEntry, kReset };
  Cause cause = Cause::kNone;
  Cycles start;
  std::uint64_t length_cycles = 0;
  int vector = -1;       // kIsrEntry: the ISR whose entry cleared I
  std::uint32_t pc = 0;  // kInstruction: flash byte address of the instruction
};

struct IsrProfile {
  std::uint32_t f_cpu_hz = kMegaCpuHz;
  Cycles window_start;
  Cycles window_end;
  std::vector<VectorTiming> vectors;          // every vector raised or run in the window, by number
  std::uint64_t isr_cycles = 0;               // cycles with at least one ISR active (accepted..reti_end)
  int max_depth = 0;                          // deepest nesting seen (1: none)
  std::uint64_t irq_off_cycles = 0;           // cycles with I clear, ISRs included, boot excluded
  IrqOffStretch longest_irq_off;              // anywhere, ISRs included (boot excluded)
  IrqOffStretch longest_irq_off_outside_isr;  // begun by an instruction (CLI, OUT SREG)
  std::uint64_t boot_irq_off_cycles = 0;      // reset -> first SEI

  std::uint64_t window_cycles() const noexcept { return (window_end - window_start).count; }
  double isr_share() const noexcept;  // isr_cycles / window
};

class IsrProfiler {
 public:
  // Attaches to every vector simavr registered for the MCU. `symbols`, when
  // given, names the handlers (the ELF's __vector_N). Attach right after the
  // Avr is made to see the boot stretch; attaching later starts there.
  explicit IsrProfiler(const Avr& avr, const ElfSymbols* symbols = nullptr);
  ~IsrProfiler();
  IsrProfiler(const IsrProfiler&) = delete;
  IsrProfiler& operator=(const IsrProfiler&) = delete;

  void SetObserver(IsrObserver* observer) noexcept { observer_ = observer; }
  // Begins a new measurement window at the current cycle.
  void Restart();
  // Raised (while enabled) and not yet serviced, or running.
  bool busy(int vector) const noexcept;
  IsrProfile Snapshot() const;
  // simavr's raw per-vector running IRQ (high from simavr's entry to RETI's
  // first cycle), for a VCD writer that records IRQs directly.
  avr_irq_t* RunningIrq(int vector) const noexcept;

 private:
  struct VectorState {
    IsrProfiler* owner = nullptr;
    avr_int_vector_t* vector = nullptr;
    int number = 0;
    std::uint64_t jump_cycles = 3;
    bool raise_pending = false;
    Cycles raised;
    // simavr lowers "pending" just before it raises "running", at the same
    // cycle: a raise cleared at the entry's cycle is the one being serviced.
    bool raise_cleared = false;
    Cycles cleared_at;
    int running = 0;
    std::uint64_t raised_count = 0;
    CycleHistogram latency;
    CycleHistogram duration;
    std::uint64_t self_cycles = 0;
    std::uint64_t nested_count = 0;
    std::uint64_t preempting_count = 0;
  };
  struct Frame {
    VectorState* state;
    IsrEvent event;
    bool started;  // handler_start known
    std::uint64_t child_cycles;
  };

  static void OnPending(avr_irq_t* irq, std::uint32_t value, void* param) noexcept;
  static void OnRunning(avr_irq_t* irq, std::uint32_t value, void* param) noexcept;
  static void OnIBit(avr_irq_t* irq, std::uint32_t value, void* param) noexcept;
  static avr_cycle_count_t AfterVectorJump(avr_t* avr, avr_cycle_count_t when, void* param) noexcept;
  static avr_cycle_count_t AfterReti(avr_t* avr, avr_cycle_count_t when, void* param) noexcept;

  void Entered(VectorState& state) noexcept;
  void Returning(VectorState& state) noexcept;
  void CloseIrqOff(Cycles now) noexcept;
  void ResetStacks() noexcept;
  std::uint64_t JumpCyclesAt(std::uint32_t flash_byte_address) const noexcept;

  avr_t* avr_;
  IsrObserver* observer_ = nullptr;
  std::array<VectorState, 64> states_{};
  std::array<std::string, 64> handler_names_{};
  std::vector<VectorState*> attached_;
  std::vector<Frame> frames_;  // innermost last
  Frame returning_{};          // between RETI's first cycle and its end
  bool returning_valid_ = false;
  Cycles outermost_accepted_;
  Cycles window_start_;
  std::uint64_t isr_cycles_ = 0;
  int max_depth_ = 0;

  bool irq_off_open_ = false;
  IrqOffStretch open_stretch_;
  IrqOffStretch longest_;
  IrqOffStretch longest_outside_isr_;
  std::uint64_t irq_off_cycles_ = 0;
  std::uint64_t boot_irq_off_cycles_ = 0;
};

}  // namespace cosim
