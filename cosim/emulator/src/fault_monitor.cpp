#include "cosim/fault_monitor.h"

#include <cstring>

extern "C" {
#include <simavr/avr_watchdog.h>
#include <simavr/sim_interrupts.h>
#include <simavr/sim_io.h>
#include <simavr/sim_regbit.h>
}

namespace cosim {

FaultMonitor::FaultMonitor(avr_t* avr, const FaultMonitorConfig& config) : avr_(avr), config_(config), activity_(avr) {
  for (avr_io_t* io = avr_->io_port; io != nullptr; io = io->next) {
    if (io->kind != nullptr && std::strcmp(io->kind, "watchdog") == 0) {
      watchdog_ = reinterpret_cast<const avr_watchdog_t*>(io);
    }
  }
}

FaultMonitor::~FaultMonitor() {
  if (alarm_ != nullptr) {
    avr_->stack_floor = 0;
    avr_irq_unregister_notify(&avr_->stack_floor_irq, &FaultMonitor::OnStackFloor, this);
  }
}

void FaultMonitor::ArmStackFloor(StackAlarm alarm, void* context) noexcept {
  if (alarm_ == nullptr) avr_irq_register_notify(&avr_->stack_floor_irq, &FaultMonitor::OnStackFloor, this);
  alarm_ = alarm;
  alarm_context_ = context;
  // SP points at the next free byte: a stack that fills SRAM down to the
  // floor's byte leaves SP one below it, and only the push after that writes
  // outside (a real Mega's full stack, not an overflow).
  const std::uint32_t floor =
      config_.static_data_end > config_.sram_start ? config_.static_data_end : config_.sram_start;
  avr_->stack_floor = std::uint16_t(floor - 1);
}

void FaultMonitor::OnStackFloor(avr_irq_t*, std::uint32_t sp, void* self) noexcept {
  auto* monitor = static_cast<FaultMonitor*>(self);
  monitor->avr_->stack_floor = 0;  // once is enough
  const bool into_data =
      monitor->config_.static_data_end > monitor->config_.sram_start && sp + 1u >= monitor->config_.sram_start;
  const DetectedFault fault{
      Outcome::kCrashed,
      into_data ? "stack overflowed into the static data (.data/.bss)" : "stack pointer outside SRAM",
      monitor->avr_->pc, Cycles{monitor->avr_->cycle}};
  if (monitor->alarm_ != nullptr) monitor->alarm_(monitor->alarm_context_, fault);
}

void FaultMonitor::Restart(Cycles now) noexcept {
  if (alarm_ != nullptr) ArmStackFloor(alarm_, alarm_context_);
  activity_.Restart(now);
}

std::optional<DetectedFault> FaultMonitor::Check(Cycles now) noexcept {
  const std::uint32_t pc = avr_->pc;
  if (config_.code_end_byte != 0 && pc >= config_.code_end_byte) {
    return DetectedFault{Outcome::kCrashed, "program counter outside the firmware's code", pc, now};
  }
  const std::uint16_t sp = std::uint16_t(avr_->data[R_SPL] | (avr_->data[R_SPH] << 8));
  // As for the floor: SP one below SRAM (or the static data) is a full stack.
  if (sp > avr_->ramend || sp + 1u < config_.sram_start) {
    return DetectedFault{Outcome::kCrashed, "stack pointer outside SRAM", pc, now};
  }
  if (config_.static_data_end != 0 && sp + 1u < config_.static_data_end) {
    return DetectedFault{Outcome::kCrashed, "stack overflowed into the static data (.data/.bss)", pc, now};
  }
  return CheckHang(now);
}

bool FaultMonitor::AnySourceEnabled() const noexcept {
  const avr_int_table_t& table = avr_->interrupts;
  for (int i = 0; i < table.vector_count; ++i) {
    if (table.vector[i] != nullptr && avr_regbit_get(avr_, table.vector[i]->enable)) return true;
  }
  return false;
}

std::optional<DetectedFault> FaultMonitor::CheckHang(Cycles now) const noexcept {
  const std::uint64_t timeout = config_.hang_timeout_cycles;
  const auto since = [now](Cycles then) { return now > then ? (now - then).count : 0; };
  const std::uint32_t pc = avr_->pc;
  if (avr_->interrupts.running_ptr > 0 && since(activity_.outermost_isr_entry()) >= timeout) {
    return DetectedFault{Outcome::kHung, "stuck inside an interrupt handler", pc, now};
  }
  const bool interrupts_on = avr_->sreg[S_I] != 0;
  const bool watchdog_resets = watchdog_ != nullptr && avr_regbit_get(avr_, watchdog_->wde);
  if (avr_->state == cpu_Sleeping && interrupts_on && !watchdog_resets && !AnySourceEnabled()) {
    return DetectedFault{Outcome::kHung, "asleep with no interrupt source enabled to wake it", pc, now};
  }
  if (since(activity_.last()) < timeout) return std::nullopt;
  const char* what = !interrupts_on ? "no activity for hang_timeout, interrupts disabled"
                     : !AnySourceEnabled()
                         ? "no activity for hang_timeout, no interrupt source enabled"
                         : "no activity for hang_timeout (no interrupt, output pin change or UART byte)";
  return DetectedFault{Outcome::kHung, what, pc, now};
}

}  // namespace cosim
