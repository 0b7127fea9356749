#include "cosim/isr_profiler.h"

#include <algorithm>

#include "cosim/atmega2560_vectors.h"

extern "C" {
#include <simavr/sim_cycle_timers.h>
#include <simavr/sim_interrupts.h>
#include <simavr/sim_regbit.h>
}

namespace cosim {

double IsrProfile::isr_share() const noexcept {
  const std::uint64_t window = window_cycles();
  return window == 0 ? 0.0 : static_cast<double>(isr_cycles) / static_cast<double>(window);
}

IsrProfiler::IsrProfiler(const Avr& avr, const ElfSymbols* symbols) : avr_(avr.raw()) {
  frames_.reserve(64);
  avr_int_table_t& table = avr_->interrupts;
  for (int i = 0; i < table.vector_count; ++i) {
    avr_int_vector_t* vector = table.vector[i];
    if (vector == nullptr || vector->vector >= states_.size()) continue;
    VectorState& state = states_[vector->vector];
    if (state.owner != nullptr) continue;  // simavr registers some vectors twice? keep the first
    state.owner = this;
    state.vector = vector;
    state.number = vector->vector;
    state.jump_cycles = JumpCyclesAt(static_cast<std::uint32_t>(vector->vector) * avr_->vector_size);
    avr_irq_register_notify(vector->irq + AVR_INT_IRQ_PENDING, &IsrProfiler::OnPending, &state);
    avr_irq_register_notify(vector->irq + AVR_INT_IRQ_RUNNING, &IsrProfiler::OnRunning, &state);
    attached_.push_back(&state);
    const std::string handler = AvrGccVectorSymbol(state.number);
    if (symbols != nullptr && symbols->Find(handler)) handler_names_[state.number] = handler;
  }
  avr_irq_register_notify(&avr_->sreg_i_irq, &IsrProfiler::OnIBit, this);
  window_start_ = Cycles{avr_->cycle};
  if (!avr_->sreg[S_I]) {
    irq_off_open_ = true;
    open_stretch_ = {IrqOffStretch::Cause::kReset, Cycles{avr_->cycle}, 0, -1, avr_->pc};
  }
}

IsrProfiler::~IsrProfiler() {
  avr_cycle_timer_cancel(avr_, &IsrProfiler::AfterVectorJump, this);
  avr_cycle_timer_cancel(avr_, &IsrProfiler::AfterReti, this);
  avr_irq_unregister_notify(&avr_->sreg_i_irq, &IsrProfiler::OnIBit, this);
  for (VectorState* state : attached_) {
    avr_irq_unregister_notify(state->vector->irq + AVR_INT_IRQ_PENDING, &IsrProfiler::OnPending, state);
    avr_irq_unregister_notify(state->vector->irq + AVR_INT_IRQ_RUNNING, &IsrProfiler::OnRunning, state);
  }
}

// The vector slot normally holds a JMP (3 cycles); a small image may use RJMP (2).
std::uint64_t IsrProfiler::JumpCyclesAt(std::uint32_t flash_byte_address) const noexcept {
  if (flash_byte_address + 1 > avr_->flashend) return 3;
  const std::uint16_t opcode =
      static_cast<std::uint16_t>(avr_->flash[flash_byte_address] | (avr_->flash[flash_byte_address + 1] << 8));
  if ((opcode & 0xfe0e) == 0x940c) return 3;  // JMP k
  if ((opcode & 0xf000) == 0xc000) return 2;  // RJMP k
  return 3;
}

void IsrProfiler::Restart() {
  const Cycles now{avr_->cycle};
  window_start_ = now;
  for (VectorState* state : attached_) {
    state->raised_count = 0;
    state->latency = CycleHistogram{};
    state->duration = CycleHistogram{};
    state->self_cycles = 0;
    state->nested_count = 0;
    state->preempting_count = 0;
  }
  isr_cycles_ = 0;
  max_depth_ = 0;
  // An ISR running now counts from the window start.
  if (!frames_.empty()) outermost_accepted_ = now;
  longest_ = {};
  longest_outside_isr_ = {};
  irq_off_cycles_ = 0;
}

bool IsrProfiler::busy(int vector) const noexcept {
  if (vector < 0 || vector >= static_cast<int>(states_.size())) return false;
  const VectorState& state = states_[static_cast<std::size_t>(vector)];
  return state.raise_pending || state.running > 0;
}

avr_irq_t* IsrProfiler::RunningIrq(int vector) const noexcept {
  if (vector < 0 || vector >= static_cast<int>(states_.size())) return nullptr;
  const VectorState& state = states_[static_cast<std::size_t>(vector)];
  return state.vector ? state.vector->irq + AVR_INT_IRQ_RUNNING : nullptr;
}

// --- hooks ---------------------------------------------------------------

void IsrProfiler::OnPending(avr_irq_t*, std::uint32_t value, void* param) noexcept {
  auto& state = *static_cast<VectorState*>(param);
  avr_t* avr = state.owner->avr_;
  if (value == 0) {
    // Cleared by software, or by the entry about to raise "running" at this
    // very cycle: keep the raise time for Entered() to tell which.
    if (state.raise_pending) {
      state.raise_cleared = true;
      state.cleared_at = Cycles{avr->cycle};
    }
    state.raise_pending = false;
    return;
  }
  // simavr raises "pending" for masked flags too; only an enabled one is
  // queued, and only then does a latency begin.
  if (!state.raise_pending && avr_regbit_get(avr, state.vector->enable)) {
    state.raise_pending = true;
    state.raise_cleared = false;
    state.raised = Cycles{avr->cycle};
    ++state.raised_count;
  }
}

void IsrProfiler::OnRunning(avr_irq_t*, std::uint32_t value, void* param) noexcept {
  auto& state = *static_cast<VectorState*>(param);
  if (value) {
    state.owner->Entered(state);
  } else {
    state.owner->Returning(state);
  }
}

void IsrProfiler::Entered(VectorState& state) noexcept {
  const Cycles now{avr_->cycle};
  Frame frame{};
  frame.state = &state;
  frame.event.vector = state.number;
  const bool serviced_raise = state.raise_pending || (state.raise_cleared && state.cleared_at == now);
  frame.event.raise_seen = serviced_raise;
  frame.event.raised = serviced_raise ? state.raised : now;
  state.raise_cleared = false;
  frame.event.depth = static_cast<int>(frames_.size()) + 1;
  frame.started = false;
  state.raise_pending = false;
  ++state.running;
  if (!frames_.empty()) {
    ++state.nested_count;
    ++frames_.back().state->preempting_count;
  }
  if (frames_.size() < frames_.capacity()) frames_.push_back(frame);
  max_depth_ = std::max(max_depth_, frame.event.depth);
  // Entry always clears I (it is set, or there would be no entry), so the
  // stretch now open is this entry's; its start is fixed once known.
  if (irq_off_open_ && open_stretch_.cause == IrqOffStretch::Cause::kInstruction) {
    open_stretch_.cause = IrqOffStretch::Cause::kIsrEntry;
    open_stretch_.vector = state.number;
  }
  avr_cycle_timer_register(avr_, 1, &IsrProfiler::AfterVectorJump, this);
}

avr_cycle_count_t IsrProfiler::AfterVectorJump(avr_t* avr, avr_cycle_count_t, void* param) noexcept {
  auto& self = *static_cast<IsrProfiler*>(param);
  if (self.frames_.empty()) return 0;
  Frame& frame = self.frames_.back();
  if (frame.started) return 0;
  frame.started = true;
  const Cycles handler_start{avr->cycle};
  frame.event.handler_start = handler_start;
  const std::uint64_t response = frame.state->jump_cycles + kInterruptResponseCycles;
  frame.event.accepted = Cycles{handler_start.count >= response ? handler_start.count - response : 0};
  // A simavr that charges less than the datasheet's response shows up as a
  // latency below JMP + 5; the response cannot start before the raise.
  if (frame.event.raise_seen && frame.event.raised > frame.event.accepted) frame.event.accepted = frame.event.raised;
  if (!frame.event.raise_seen) frame.event.raised = frame.event.accepted;
  frame.state->latency.Add((handler_start - frame.event.raised).count);
  if (self.frames_.size() == 1) self.outermost_accepted_ = frame.event.accepted;
  if (self.irq_off_open_ && self.open_stretch_.cause == IrqOffStretch::Cause::kIsrEntry &&
      self.open_stretch_.vector == frame.state->number) {
    self.open_stretch_.start = frame.event.accepted;
  }
  if (self.observer_) self.observer_->OnIsrEntered(frame.event);
  return 0;
}

void IsrProfiler::Returning(VectorState& state) noexcept {
  if (state.running > 0) --state.running;
  // simavr pops its own stack in the same order; search only to survive a
  // reset that emptied it without RETIs.
  auto it = std::find_if(frames_.rbegin(), frames_.rend(), [&](const Frame& f) { return f.state == &state; });
  if (it == frames_.rend()) return;
  returning_ = *it;
  returning_valid_ = true;
  frames_.erase(std::next(it).base());
  avr_cycle_timer_register(avr_, 1, &IsrProfiler::AfterReti, this);
}

avr_cycle_count_t IsrProfiler::AfterReti(avr_t* avr, avr_cycle_count_t, void* param) noexcept {
  auto& self = *static_cast<IsrProfiler*>(param);
  if (!self.returning_valid_) return 0;
  self.returning_valid_ = false;
  Frame& frame = self.returning_;
  if (!frame.started) return 0;  // RETI before the handler began: nothing sound to record
  frame.event.reti_end = Cycles{avr->cycle};
  VectorState& state = *frame.state;
  state.duration.Add((frame.event.reti_end - frame.event.handler_start).count);
  const std::uint64_t inclusive = (frame.event.reti_end - frame.event.accepted).count;
  state.self_cycles += inclusive >= frame.child_cycles ? inclusive - frame.child_cycles : 0;
  if (!self.frames_.empty()) {
    self.frames_.back().child_cycles += inclusive;
  } else {
    const Cycles from = std::max(self.outermost_accepted_, self.window_start_);
    if (frame.event.reti_end > from) self.isr_cycles_ += (frame.event.reti_end - from).count;
  }
  if (self.observer_) self.observer_->OnIsrReturned(frame.event);
  return 0;
}

void IsrProfiler::OnIBit(avr_irq_t*, std::uint32_t value, void* param) noexcept {
  auto& self = *static_cast<IsrProfiler*>(param);
  avr_t* avr = self.avr_;
  const Cycles now{avr->cycle};
  if (value) {
    self.CloseIrqOff(now);
    return;
  }
  self.CloseIrqOff(now);  // cannot be open (I was set), but keeps the books straight
  self.irq_off_open_ = true;
  // avr_reset() sets the PC to the reset vector before clearing SREG; no
  // instruction at address 0 clears I, so this is a (watchdog) reset.
  const bool reset = avr->pc == avr->reset_pc && avr->cycle > 0;
  self.open_stretch_ = {reset ? IrqOffStretch::Cause::kReset : IrqOffStretch::Cause::kInstruction, now, 0, -1, avr->pc};
  if (reset) self.ResetStacks();
}

void IsrProfiler::CloseIrqOff(Cycles now) noexcept {
  if (!irq_off_open_) return;
  irq_off_open_ = false;
  IrqOffStretch stretch = open_stretch_;
  stretch.length_cycles = now > stretch.start ? (now - stretch.start).count : 0;
  if (stretch.cause == IrqOffStretch::Cause::kReset) {
    boot_irq_off_cycles_ = stretch.length_cycles;
    return;
  }
  irq_off_cycles_ += stretch.length_cycles;
  if (stretch.length_cycles > longest_.length_cycles) longest_ = stretch;
  if (stretch.cause == IrqOffStretch::Cause::kInstruction &&
      stretch.length_cycles > longest_outside_isr_.length_cycles) {
    longest_outside_isr_ = stretch;
  }
}

void IsrProfiler::ResetStacks() noexcept {
  frames_.clear();
  returning_valid_ = false;
  for (VectorState* state : attached_) {
    state->running = 0;
    state->raise_pending = false;
    state->raise_cleared = false;
  }
  avr_cycle_timer_cancel(avr_, &IsrProfiler::AfterVectorJump, this);
  avr_cycle_timer_cancel(avr_, &IsrProfiler::AfterReti, this);
}

// --- report --------------------------------------------------------------

IsrProfile IsrProfiler::Snapshot() const {
  IsrProfile profile;
  profile.f_cpu_hz = avr_->frequency;
  profile.window_start = window_start_;
  profile.window_end = Cycles{avr_->cycle};
  for (const VectorState* state : attached_) {
    if (state->raised_count == 0 && state->duration.count() == 0 && state->running == 0) continue;
    VectorTiming timing;
    timing.vector = state->number;
    timing.name = Atmega2560VectorNameOrNumber(state->number);
    timing.handler = handler_names_[static_cast<std::size_t>(state->number)];
    timing.raised_count = state->raised_count;
    timing.latency = state->latency.Summary();
    timing.duration = state->duration.Summary();
    timing.self_cycles = state->self_cycles;
    timing.nested_count = state->nested_count;
    timing.preempting_count = state->preempting_count;
    profile.vectors.push_back(std::move(timing));
  }
  std::sort(profile.vectors.begin(), profile.vectors.end(),
            [](const VectorTiming& a, const VectorTiming& b) { return a.vector < b.vector; });
  profile.isr_cycles = isr_cycles_;
  // An ISR still running at the snapshot counts up to now.
  if (!frames_.empty() && frames_.front().started) {
    const Cycles from = std::max(outermost_accepted_, window_start_);
    if (profile.window_end > from) profile.isr_cycles += (profile.window_end - from).count;
  }
  profile.max_depth = max_depth_;
  profile.irq_off_cycles = irq_off_cycles_;
  profile.longest_irq_off = longest_;
  profile.longest_irq_off_outside_isr = longest_outside_isr_;
  profile.boot_irq_off_cycles = boot_irq_off_cycles_;
  // A stretch still open counts as far as it has got.
  if (irq_off_open_ && open_stretch_.cause != IrqOffStretch::Cause::kReset) {
    IrqOffStretch open = open_stretch_;
    open.length_cycles = profile.window_end > open.start ? (profile.window_end - open.start).count : 0;
    profile.irq_off_cycles += open.length_cycles;
    if (open.length_cycles > profile.longest_irq_off.length_cycles) profile.longest_irq_off = open;
    if (open.cause == IrqOffStretch::Cause::kInstruction &&
        open.length_cycles > profile.longest_irq_off_outside_isr.length_cycles) {
      profile.longest_irq_off_outside_isr = open;
    }
  }
  return profile;
}

}  // namespace cosim
