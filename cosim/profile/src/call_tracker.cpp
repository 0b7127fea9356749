#include "cosim/call_tracker.h"

#include <cxxabi.h>
#include <cstdlib>

#include "cosim/isr_profiler.h"

extern "C" {
#include <simavr/sim_cycle_timers.h>
}

namespace cosim {
namespace {

constexpr std::uint16_t kRet = 0x9508;
constexpr std::uint16_t kReti = 0x9518;
constexpr std::size_t kMaxFrames = 4096;  // deeper recursion is not tracked (the stack is 8 KB)

bool IsCall32(std::uint16_t opcode) { return (opcode & 0xfe0e) == 0x940e; }

// "fw::Pid::Compute" for "_ZN2fw3Pid7ComputeEv"; names that are not C++ as they are.
std::string ReadableName(const std::string& symbol) {
  int status = 0;
  char* demangled = abi::__cxa_demangle(symbol.c_str(), nullptr, nullptr, &status);
  if (status != 0 || demangled == nullptr) return symbol;
  std::string text(demangled);
  std::free(demangled);
  return text.substr(0, text.find('('));
}

}  // namespace

CallTracker::CallTracker(const Avr& avr, const ElfSymbols& symbols, std::optional<std::uint32_t> timed,
                         bool track_main_line)
    : avr_(avr.raw()), symbols_(symbols), track_main_line_(track_main_line), isr_cycles_by_depth_(8, 0) {
  function_at_word_.assign((avr_->flashend + 1) / 2 + 1, -1);
  for (const ElfSymbol& s : symbols.all()) {
    if (!s.is_function || s.address / 2 >= function_at_word_.size()) continue;
    int& slot = function_at_word_[s.address / 2];
    if (slot >= 0) continue;  // aliases (e.g. a weak and a strong name): the first
    slot = static_cast<int>(functions_.size());
    functions_.push_back({s.address, ReadableName(s.name), s.name.rfind("__vector_", 0) == 0});
    if (timed && s.address == *timed) timed_function_ = slot;
  }
  if (timed && timed_function_ < 0) {
    // Not a symbol's start: still timed from that address.
    function_at_word_[*timed / 2] = timed_function_ = static_cast<int>(functions_.size());
    functions_.push_back({*timed, symbols.Describe(*timed), false});
  }
  frames_.reserve(256);
  RearmAfterReset();
}

CallTracker::~CallTracker() { avr_cycle_timer_cancel(avr_, &CallTracker::AfterInstruction, this); }

void CallTracker::RearmAfterReset() noexcept {
  for (const Frame& frame : frames_) Close(frame, Cycles{avr_->cycle}, false);
  frames_.clear();
  for (Function& f : functions_) f.open_calls = 0;
  open_isr_frames_ = 0;
  boundary_ = previous_start_ = Cycles{avr_->cycle};
  sp_before_ = Sp();
  was_sleeping_ = avr_->state == cpu_Sleeping;
  avr_cycle_timer_cancel(avr_, &CallTracker::AfterInstruction, this);
  avr_cycle_timer_register(avr_, 1, &CallTracker::AfterInstruction, this);
}

std::uint16_t CallTracker::Sp() const noexcept {
  return static_cast<std::uint16_t>(avr_->data[R_SPL] | (avr_->data[R_SPH] << 8));
}

// simavr runs the cycle timers after an instruction and before it moves the
// PC on, so avr->pc is the instruction just executed. A sleeping CPU runs
// the timers every cycle without executing: only the first call after SLEEP
// follows an instruction.
avr_cycle_count_t CallTracker::AfterInstruction(avr_t* avr, avr_cycle_count_t, void* param) noexcept {
  auto& self = *static_cast<CallTracker*>(param);
  const bool sleeping = avr->state == cpu_Sleeping;
  const Cycles now{avr->cycle};
  if (!sleeping || !self.was_sleeping_) self.OnInstruction(self.boundary_, now);
  self.was_sleeping_ = sleeping;
  self.previous_start_ = self.boundary_;
  self.boundary_ = now;
  return avr->cycle + 1;
}

void CallTracker::OnInstruction(Cycles start, Cycles end) noexcept {
  const std::uint32_t pc = avr_->pc;
  if (pc / 2 < function_at_word_.size()) {
    const int function = function_at_word_[pc / 2];
    if (function >= 0) Enter(function, start);
  }
  if (pc + 1 <= avr_->flashend) {
    const std::uint16_t opcode = static_cast<std::uint16_t>(avr_->flash[pc] | (avr_->flash[pc + 1] << 8));
    if (opcode == kRet || opcode == kReti) Return(Sp(), end);
  }
  sp_before_ = Sp();
}

// The return address the call pushed (simavr stores the low byte highest)
// less the call instruction's length: where the call was made.
std::uint32_t CallTracker::CallSite(std::uint16_t sp_before) const noexcept {
  std::uint32_t word = 0;
  for (int i = 1; i <= avr_->address_size; ++i) {
    const std::uint32_t at = std::uint32_t(sp_before) + std::uint32_t(i);
    if (at > avr_->ramend) return 0;
    word = (word << 8) | avr_->data[at];
  }
  const std::uint32_t return_byte = word * 2;
  if (return_byte >= 4 && return_byte + 1 <= avr_->flashend) {
    const auto opcode = static_cast<std::uint16_t>(avr_->flash[return_byte - 4] | (avr_->flash[return_byte - 3] << 8));
    if (IsCall32(opcode)) return return_byte - 4;
  }
  return return_byte >= 2 ? return_byte - 2 : 0;
}

// The depth of the ISRs that interrupt a frame: one more than the ISR
// frames below it, and one more again for an ISR's own frame.
std::size_t CallTracker::InnerIsrDepth(const Frame& frame, const Function& f) const noexcept {
  const std::size_t depth = std::size_t(frame.isr_depth) + 1 + (f.is_vector ? 1 : 0);
  return std::min(depth, isr_cycles_by_depth_.size() - 1);
}

// The timed function entered (--profile-loop FUNCTION): its period.
void CallTracker::CountTimedEntry(const Frame& frame, Cycles start) noexcept {
  if (frame.recursive) {
    ++timed_.counts.recursive_entries;
  } else {
    if (timed_.have_entry) timed_.periods.Add((start - timed_.last_entry).count);
    timed_.have_entry = true;
    timed_.last_entry = start;
    ++timed_.entries;
  }
}

// A main-line function entered at its call site (an ISR handler as a whole).
void CallTracker::CountMainLineEntry(int function, const Function& f, Frame& frame, Cycles start) noexcept {
  FunctionCalls* calls = nullptr;
  try {
    calls = &main_line_[{function, f.is_vector ? 0u : CallSite(sp_before_)}];
  } catch (...) {
    calls = nullptr;  // out of memory: this call site goes unrecorded
  }
  if (calls != nullptr) {
    if (calls->entries == 0 && !calls->has_entry) {
      calls->function = f.name;
      calls->main_line = !f.is_vector;
      if (!f.is_vector) calls->called_from = symbols_.Describe(CallSite(sp_before_));
      calls->depth = static_cast<int>(frames_.size());
    }
    if (frame.recursive) {
      ++calls->counts.recursive_entries;
    } else {
      if (calls->has_entry) calls->periods.Add((start - calls->last_entry).count);
      calls->has_entry = true;
      calls->last_entry = start;
      ++calls->entries;
      frame.calls = calls;
    }
  }
}

void CallTracker::Enter(int function, Cycles start) noexcept {
  Function& f = functions_[std::size_t(function)];
  const std::uint16_t return_sp = static_cast<std::uint16_t>(sp_before_ + avr_->address_size);
  // Frames whose return address lies below the SP now were unwound without a return.
  while (!frames_.empty() && frames_.back().return_sp < return_sp) {
    const Frame frame = frames_.back();
    frames_.pop_back();
    Close(frame, start, false);
  }
  if (!frames_.empty() && frames_.back().return_sp == return_sp && frames_.back().function == function) {
    return;  // a jump back to its first instruction, not a call
  }
  if (frames_.size() >= kMaxFrames) return;
  Frame frame{};
  frame.function = function;
  frame.return_sp = return_sp;
  frame.entered = start;
  frame.isr_depth = open_isr_frames_;
  frame.recursive = f.open_calls > 0;
  // The time an ISR takes from what it interrupts runs from the response
  // (after the interrupted instruction, before the vector's jump) to the
  // end of RETI; its own execution time from its first instruction.
  // The instruction before the handler's first is the vector's jump; the
  // response precedes it (simavr runs the cycle timers once more after it
  // has charged the response, so the jump's start is the response's end).
  frame.isr_span_start = start;
  if (f.is_vector) {
    frame.isr_span_start = Cycles{
        previous_start_.count >= kInterruptResponseCycles ? previous_start_.count - kInterruptResponseCycles : 0};
  }
  frame.isr_cycles_at_entry = isr_cycles_by_depth_[InnerIsrDepth(frame, f)];
  frame.timed = function == timed_function_;
  if (frame.timed) CountTimedEntry(frame, start);
  // Main-line functions by call site; ISR handlers as a whole.
  if (track_main_line_ && (open_isr_frames_ == 0 || f.is_vector)) CountMainLineEntry(function, f, frame, start);
  try {
    frames_.push_back(frame);
  } catch (...) {
    return;
  }
  ++f.open_calls;
  if (f.is_vector) ++open_isr_frames_;
}

void CallTracker::Return(std::uint16_t sp, Cycles end) noexcept {
  while (!frames_.empty() && frames_.back().return_sp < sp) {
    const Frame frame = frames_.back();
    frames_.pop_back();
    Close(frame, end, false);
  }
  while (!frames_.empty() && frames_.back().return_sp == sp) {
    const Frame frame = frames_.back();
    frames_.pop_back();
    Close(frame, end, true);
  }
}

void CallTracker::Close(const Frame& frame, Cycles end, bool returned) noexcept {
  Function& f = functions_[std::size_t(frame.function)];
  if (f.open_calls > 0) --f.open_calls;
  const std::uint64_t inclusive = end > frame.entered ? (end - frame.entered).count : 0;
  if (f.is_vector) {
    if (open_isr_frames_ > 0) --open_isr_frames_;
    const std::size_t depth = std::min<std::size_t>(std::size_t(frame.isr_depth) + 1, isr_cycles_by_depth_.size() - 1);
    isr_cycles_by_depth_[depth] += end > frame.isr_span_start ? (end - frame.isr_span_start).count : 0;
  }
  const std::uint64_t in_isrs = isr_cycles_by_depth_[InnerIsrDepth(frame, f)] - frame.isr_cycles_at_entry;
  const auto record = [&](CycleHistogram& with, CycleHistogram& without, ExecutionTiming& counts) {
    if (!returned) {
      ++counts.unfinished;
      return;
    }
    with.Add(inclusive);
    without.Add(inclusive >= in_isrs ? inclusive - in_isrs : 0);
    if (in_isrs > 0) ++counts.interrupted_calls;
  };
  if (frame.timed && !frame.recursive) record(timed_.execution, timed_.execution_without_isrs, timed_.counts);
  if (frame.calls != nullptr) record(frame.calls->execution, frame.calls->execution_without_isrs, frame.calls->counts);
}

ExecutionTiming CallTracker::TimedExecution() const {
  ExecutionTiming timing = timed_.counts;
  timing.with_isrs = timed_.execution.Summary();
  timing.without_isrs = timed_.execution_without_isrs.Summary();
  // A call still running at the end has no time yet.
  for (const Frame& frame : frames_) timing.unfinished += frame.timed && !frame.recursive;
  return timing;
}

ExecutionTiming CallTracker::Execution(const FunctionCalls& calls) {
  ExecutionTiming timing = calls.counts;
  timing.with_isrs = calls.execution.Summary();
  timing.without_isrs = calls.execution_without_isrs.Summary();
  return timing;
}

std::vector<const FunctionCalls*> CallTracker::MainLineCalls() const {
  std::vector<const FunctionCalls*> out;
  out.reserve(main_line_.size());
  for (const auto& [key, calls] : main_line_) out.push_back(&calls);
  return out;
}

}  // namespace cosim
