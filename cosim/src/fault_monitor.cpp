#include "cosim/fault_monitor.h"

extern "C" {
#include <simavr/sim_interrupts.h>
}

namespace cosim {

FaultMonitor::FaultMonitor(avr_t* avr, const FaultMonitorConfig& config) : avr_(avr), config_(config) {}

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
  avr_->stack_floor = config_.static_data_end > config_.sram_start ? config_.static_data_end : config_.sram_start;
}

void FaultMonitor::OnStackFloor(avr_irq_t*, std::uint32_t sp, void* self) noexcept {
  auto* monitor = static_cast<FaultMonitor*>(self);
  monitor->avr_->stack_floor = 0;  // once is enough
  const bool into_data = monitor->config_.static_data_end > monitor->config_.sram_start &&
                         sp >= monitor->config_.sram_start;
  const DetectedFault fault{Outcome::kCrashed,
                            into_data ? "stack overflowed into the static data (.data/.bss)"
                                      : "stack pointer outside SRAM",
                            monitor->avr_->pc, Cycles{monitor->avr_->cycle}};
  if (monitor->alarm_ != nullptr) monitor->alarm_(monitor->alarm_context_, fault);
}

void FaultMonitor::Restart(Cycles now) noexcept {
  if (alarm_ != nullptr) ArmStackFloor(alarm_, alarm_context_);
  window_open_ = false;
  in_isr_ = false;
  window_start_ = now;
}

std::optional<DetectedFault> FaultMonitor::Check(Cycles now) noexcept {
  const std::uint32_t pc = avr_->pc;
  if (config_.code_end_byte != 0 && pc >= config_.code_end_byte) {
    return DetectedFault{Outcome::kCrashed, "program counter outside the firmware's code", pc, now};
  }
  const std::uint16_t sp = std::uint16_t(avr_->data[R_SPL] | (avr_->data[R_SPH] << 8));
  if (sp > avr_->ramend || sp < config_.sram_start) {
    return DetectedFault{Outcome::kCrashed, "stack pointer outside SRAM", pc, now};
  }
  if (config_.static_data_end != 0 && sp < config_.static_data_end) {
    return DetectedFault{Outcome::kCrashed, "stack overflowed into the static data (.data/.bss)", pc, now};
  }

  // The hang window follows the main program; interrupt handlers (a timer
  // tick every millisecond) are not progress, but being stuck in one is a hang.
  if (avr_->interrupts.running_ptr > 0) {
    if (!in_isr_) {
      in_isr_ = true;
      isr_since_ = now;
    } else if ((now - isr_since_).count >= config_.hang_timeout_cycles) {
      return DetectedFault{Outcome::kHung, "stuck inside an interrupt handler", pc, now};
    }
    return std::nullopt;
  }
  in_isr_ = false;
  if (!window_open_) {
    low_pc_ = high_pc_ = pc;
    window_start_ = now;
    window_open_ = true;
    return std::nullopt;
  }
  const std::uint32_t low = pc < low_pc_ ? pc : low_pc_;
  const std::uint32_t high = pc > high_pc_ ? pc : high_pc_;
  if (high - low > config_.loop_window_bytes) {
    low_pc_ = high_pc_ = pc;
    window_start_ = now;
    return std::nullopt;
  }
  low_pc_ = low;
  high_pc_ = high;
  if ((now - window_start_).count >= config_.hang_timeout_cycles) {
    return DetectedFault{Outcome::kHung, "program counter stuck in a small loop", pc, now};
  }
  return std::nullopt;
}

}  // namespace cosim
