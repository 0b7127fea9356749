#include "cosim/loop_timer.h"

extern "C" {
#include <simavr/sim_cycle_timers.h>
}

namespace cosim {

LoopTimer::LoopTimer(const Avr& avr, char port, int bit)
    : avr_(avr.raw()), irq_(avr.PinIrq(port, bit)), port_(port), bit_(bit) {
  avr_irq_register_notify(irq_, &LoopTimer::OnPin, this);
}

LoopTimer::~LoopTimer() { avr_irq_unregister_notify(irq_, &LoopTimer::OnPin, this); }

void LoopTimer::OnPin(avr_irq_t* irq, std::uint32_t value, void* param) noexcept {
  // irq->value is still the old level inside a notify hook.
  if (value == 0 || irq->value != 0) return;
  auto& self = *static_cast<LoopTimer*>(param);
  const Cycles now{self.avr_->cycle};
  if (self.have_edge_) {
    self.periods_.Add((now - self.last_edge_).count);
  }
  self.have_edge_ = true;
  self.last_edge_ = now;
  ++self.edges_;
}

void LoopTimer::Restart() noexcept {
  have_edge_ = false;
  edges_ = 0;
  periods_ = CycleHistogram{};
}

LoopTiming LoopTimer::Summary() const {
  LoopTiming timing;
  timing.port = port_;
  timing.bit = bit_;
  timing.edges = edges_;
  timing.period = periods_.Summary();
  timing.jitter_cycles = timing.period.count ? timing.period.max_cycles - timing.period.min_cycles : 0;
  return timing;
}

FunctionEntryTimer::FunctionEntryTimer(const Avr& avr, std::uint32_t flash_byte_address, std::string name)
    : avr_(avr.raw()), address_(flash_byte_address), name_(std::move(name)) {
  RearmAfterReset();
}

FunctionEntryTimer::~FunctionEntryTimer() { avr_cycle_timer_cancel(avr_, &FunctionEntryTimer::AfterInstruction, this); }

void FunctionEntryTimer::RearmAfterReset() noexcept {
  boundary_ = Cycles{avr_->cycle};
  avr_cycle_timer_register(avr_, 1, &FunctionEntryTimer::AfterInstruction, this);
}

// simavr runs the cycle timers after an instruction and before it moves the
// PC on, so avr->pc is the instruction just executed.
avr_cycle_count_t FunctionEntryTimer::AfterInstruction(avr_t* avr, avr_cycle_count_t, void* param) noexcept {
  auto& self = *static_cast<FunctionEntryTimer*>(param);
  if (avr->pc == self.address_) {
    if (self.have_entry_) self.periods_.Add((self.boundary_ - self.last_entry_).count);
    self.have_entry_ = true;
    self.last_entry_ = self.boundary_;
    ++self.entries_;
  }
  self.boundary_ = Cycles{avr->cycle};
  return avr->cycle + 1;
}

LoopTiming FunctionEntryTimer::Summary() const {
  LoopTiming timing;
  timing.source = "entries into " + name_;
  timing.edges = entries_;
  timing.period = periods_.Summary();
  timing.jitter_cycles = timing.period.count ? timing.period.max_cycles - timing.period.min_cycles : 0;
  return timing;
}

VariableChangeTimer::VariableChangeTimer(const Avr& avr, FirmwareVariable variable)
    : avr_(avr), variable_(std::move(variable)), one_store_cycles_(4u * FirmwareVariableBytes(variable_)) {
  RearmAfterReset();
}

VariableChangeTimer::~VariableChangeTimer() {
  avr_cycle_timer_cancel(avr_.raw(), &VariableChangeTimer::AfterInstruction, this);
}

void VariableChangeTimer::RearmAfterReset() noexcept {
  value_ = avr_.ReadInteger(variable_).value_or(0);
  boundary_ = Cycles{avr_.raw()->cycle};
  avr_cycle_timer_register(avr_.raw(), 1, &VariableChangeTimer::AfterInstruction, this);
}

avr_cycle_count_t VariableChangeTimer::AfterInstruction(avr_t* avr, avr_cycle_count_t, void* param) noexcept {
  auto& self = *static_cast<VariableChangeTimer*>(param);
  const std::int64_t value = self.avr_.ReadInteger(self.variable_).value_or(0);
  // A multi-byte store is one STS per byte: the bytes of one update change
  // a few cycles apart and count as one change, at the first.
  const bool same_store = self.have_change_ && (self.boundary_ - self.last_change_).count <= self.one_store_cycles_;
  if (value != self.value_ && same_store) {
    self.value_ = value;
  } else if (value != self.value_) {
    self.value_ = value;
    if (self.have_change_) self.periods_.Add((self.boundary_ - self.last_change_).count);
    self.have_change_ = true;
    self.last_change_ = self.boundary_;
    ++self.changes_;
  }
  self.boundary_ = Cycles{avr->cycle};
  return avr->cycle + 1;
}

LoopTiming VariableChangeTimer::Summary() const {
  LoopTiming timing;
  timing.source = "changes of " + variable_.name;
  timing.edges = changes_;
  timing.period = periods_.Summary();
  timing.jitter_cycles = timing.period.count ? timing.period.max_cycles - timing.period.min_cycles : 0;
  return timing;
}

}  // namespace cosim
