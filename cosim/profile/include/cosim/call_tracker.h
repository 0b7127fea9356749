#pragma once
// Every entry into and return from the firmware's functions, seen after each
// instruction (simavr has no call hook: a cycle timer re-armed for the next
// cycle, as FunctionEntryTimer does, which makes the run slower; it changes
// nothing the firmware sees).
//
// A function is entered when the instruction just executed is the first of
// an ELF function symbol; the SP before it then has the return address on
// top, so the call returns at the first RET or RETI after which SP is back
// above that address (return_sp = SP + PC bytes). Keying returns on SP rather
// than on the callee makes them robust to:
// - recursion: each entry is a frame of its own; the innermost returns first;
// - tail calls (JMP f): f's frame shares the caller's return_sp, both end at
//   the one RET;
// - a jump back to a function's first instruction (a loop there): same
//   function, same return_sp, not a new call;
// - interrupts: an ISR's handler is a function (__vector_N) whose RETI pops
//   to its own return_sp, below the interrupted function's;
// - a stack unwound without returns (longjmp, a reset): frames left above
//   the SP are counted as unfinished, not timed.
// A call's execution time runs from its first instruction to the end of the
// RET that returns from it; ISRs that interrupt it are inside that time, and
// also taken out in a second figure (each ISR from the start of its 5-cycle
// response to the end of its RETI).
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cosim/avr.h"
#include "cosim/cycle_histogram.h"
#include "cosim/elf_symbols.h"

namespace cosim {

// Outermost calls only: a recursive call is inside its outermost call's time.
struct ExecutionTiming {
  CycleStats with_isrs;                 // first instruction -> end of its RET, ISRs inside it included
  CycleStats without_isrs;              // the same less the ISRs that ran inside it
  std::uint64_t interrupted_calls = 0;  // calls an ISR ran inside
  std::uint64_t recursive_entries = 0;  // entries while a call of it was open (timed too)
  std::uint64_t unfinished = 0;         // calls whose frame was unwound without a return, or still open
};

// One function as entered from one call site outside ISRs, or one ISR
// handler (__vector_N) wherever it interrupted.
struct FunctionCalls {
  std::string function;            // demangled, without the parameter list
  std::string called_from;         // "main+0x1a4" (the call instruction)
  bool main_line = true;           // false: an ISR handler
  int depth = 0;                   // open calls below it at entry (1: called by main)
  std::uint64_t entries = 0;       // outermost entries (not recursive)
  CycleHistogram periods{4096};    // between outermost entries
  CycleHistogram execution{4096};  // with ISRs
  CycleHistogram execution_without_isrs{4096};
  ExecutionTiming counts;  // the counters only
  bool has_entry = false;
  Cycles last_entry;
};

class CallTracker {
 public:
  // `timed` (optional): a function's flash byte address whose every call is
  // timed exactly; `track_main_line`: also keep per-call-site statistics of
  // every function entered outside ISRs (loop detection).
  CallTracker(const Avr& avr, const ElfSymbols& symbols, std::optional<std::uint32_t> timed, bool track_main_line);
  ~CallTracker();
  CallTracker(const CallTracker&) = delete;
  CallTracker& operator=(const CallTracker&) = delete;

  // After an MCU reset emptied simavr's cycle timers (and the stack).
  void RearmAfterReset() noexcept;

  // The timed function: entries, periods between its outermost entries, and
  // its execution time.
  std::uint64_t timed_entries() const noexcept { return timed_.entries; }
  CycleStats TimedPeriod() const { return timed_.periods.Summary(); }
  ExecutionTiming TimedExecution() const;
  // Every (function, call site) entered outside ISRs, and every ISR handler, when tracked.
  std::vector<const FunctionCalls*> MainLineCalls() const;
  static ExecutionTiming Execution(const FunctionCalls& calls);

 private:
  struct Frame {
    int function;             // index into functions_
    std::uint16_t return_sp;  // SP once it has returned
    Cycles entered;           // its first instruction began
    Cycles isr_span_start;    // an ISR: where its response began
    std::uint64_t isr_cycles_at_entry;
    int isr_depth;         // ISR frames open below it
    FunctionCalls* calls;  // main-line statistics (null: not kept)
    bool timed;
    bool recursive;
  };
  struct Function {
    std::uint32_t address;
    std::string name;
    bool is_vector;
    int open_calls = 0;  // frames of it open now (recursion)
  };
  struct TimedStats {
    std::uint64_t entries = 0;
    bool have_entry = false;
    Cycles last_entry;
    CycleHistogram periods;
    CycleHistogram execution;
    CycleHistogram execution_without_isrs;
    ExecutionTiming counts;
  };

  static avr_cycle_count_t AfterInstruction(avr_t* avr, avr_cycle_count_t when, void* param) noexcept;
  void OnInstruction(Cycles start, Cycles end) noexcept;
  void Enter(int function, Cycles start) noexcept;
  void CountTimedEntry(const Frame& frame, Cycles start) noexcept;
  void CountMainLineEntry(int function, const Function& f, Frame& frame, Cycles start) noexcept;
  void Return(std::uint16_t sp, Cycles end) noexcept;
  void Close(const Frame& frame, Cycles end, bool returned) noexcept;
  std::uint16_t Sp() const noexcept;
  std::size_t InnerIsrDepth(const Frame& frame, const Function& f) const noexcept;
  std::uint32_t CallSite(std::uint16_t sp_before) const noexcept;

  avr_t* avr_;
  const ElfSymbols& symbols_;
  bool track_main_line_;
  std::vector<Function> functions_;
  std::vector<int> function_at_word_;  // index into functions_ by flash word address; -1: none
  int timed_function_ = -1;
  TimedStats timed_;
  std::map<std::pair<int, std::uint32_t>, FunctionCalls> main_line_;  // by (function, call site)
  std::vector<Frame> frames_;                                         // innermost last
  int open_isr_frames_ = 0;
  // Cycles of ISRs (response to end of RETI) that have returned, by their
  // nesting depth (1: interrupted main-line code).
  std::vector<std::uint64_t> isr_cycles_by_depth_;
  Cycles boundary_;              // where the instruction just executed began
  Cycles previous_start_;        // where the one before it began
  std::uint16_t sp_before_ = 0;  // SP before the instruction just executed
  bool was_sleeping_ = false;
};

}  // namespace cosim
