#include "cosim/motor_driver.h"

#include <algorithm>

extern "C" {
#include <simavr/avr_ioport.h>
}

namespace cosim {
namespace {

avr_irq_t* OutputPinIrq(avr_t* avr, const PinRef& pin) {
  return avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ(pin.port), pin.bit);
}

}  // namespace

MotorDriver::MotorDriver(Avr& avr, const MotorDriverConfig& config, Cycles quantum)
    : avr_(avr.raw()), config_(config), quantum_cycles_(std::max<std::uint64_t>(1, quantum.count)) {}

MotorDriver::~MotorDriver() {
  if (ena_irq_ != nullptr) avr_irq_unregister_notify(ena_irq_, &MotorDriver::OnEna, this);
  if (in1_irq_ != nullptr) avr_irq_unregister_notify(in1_irq_, &MotorDriver::OnIn1, this);
  if (in2_irq_ != nullptr) avr_irq_unregister_notify(in2_irq_, &MotorDriver::OnIn2, this);
}

void MotorDriver::Attach() {
  in1_irq_ = OutputPinIrq(avr_, config_.in1);
  in2_irq_ = OutputPinIrq(avr_, config_.in2);
  in1_ = in1_irq_->value != 0;
  in2_ = in2_irq_->value != 0;
  avr_irq_register_notify(in1_irq_, &MotorDriver::OnIn1, this);
  avr_irq_register_notify(in2_irq_, &MotorDriver::OnIn2, this);
  if (config_.ena_connected) {
    ena_irq_ = OutputPinIrq(avr_, config_.ena);
    ena_ = ena_irq_->value != 0;
    avr_irq_register_notify(ena_irq_, &MotorDriver::OnEna, this);
  }
  accounted_ = avr_->cycle / quantum_cycles_;
  start_ena_ = ena_;
  start_in1_ = in1_;
  start_in2_ = in2_;
}

void MotorDriver::Changing(Cycles now) noexcept {
  predictor_.Record(now);
  const std::uint64_t k = now.count / quantum_cycles_;
  if (k != accounted_) {
    if (accounted_changed_) {
      closed_ = Measured();
      closed_index_ = accounted_;
      have_closed_ = true;
    }
    accounted_ = k;
    accounted_changed_ = false;
    start_ena_ = ena_;
    start_in1_ = in1_;
    start_in2_ = in2_;
    high_cycles_ = 0;
    high_since_ = Cycles{k * quantum_cycles_};
  }
  if (!accounted_changed_) {
    accounted_changed_ = true;
    if (listener_ != nullptr) listener_(listener_context_, Cycles{(k + 1) * quantum_cycles_});
  }
}

void MotorDriver::OnEna(avr_irq_t*, std::uint32_t value, void* self) noexcept {
  auto* driver = static_cast<MotorDriver*>(self);
  const bool high = value != 0;
  if (high == driver->ena_) return;
  const Cycles now{driver->avr_->cycle};
  driver->Changing(now);
  if (high) {
    driver->high_since_ = now;
    ++driver->ena_rises_;
  } else {
    driver->high_cycles_ += (now - driver->high_since_).count;
  }
  driver->ena_ = high;
}

void MotorDriver::OnIn1(avr_irq_t*, std::uint32_t value, void* self) noexcept {
  auto* driver = static_cast<MotorDriver*>(self);
  if ((value != 0) == driver->in1_) return;
  driver->Changing(Cycles{driver->avr_->cycle});
  driver->in1_ = value != 0;
}

void MotorDriver::OnIn2(avr_irq_t*, std::uint32_t value, void* self) noexcept {
  auto* driver = static_cast<MotorDriver*>(self);
  if ((value != 0) == driver->in2_) return;
  driver->Changing(Cycles{driver->avr_->cycle});
  driver->in2_ = value != 0;
}

BridgeQuantum MotorDriver::Measured() const noexcept {
  const Cycles end{(accounted_ + 1) * quantum_cycles_};
  std::uint64_t high = high_cycles_;
  if (ena_ && end > high_since_) high += (end - high_since_).count;
  BridgeQuantum q;
  q.ena_duty = std::min(1.0, double(high) / double(quantum_cycles_));
  q.in1 = in1_;
  q.in2 = in2_;
  return q;
}

BridgeQuantum MotorDriver::Uniform(bool ena, bool in1, bool in2) const noexcept {
  return BridgeQuantum{ena ? 1.0 : 0.0, in1, in2};
}

BridgeQuantum MotorDriver::Quantum(std::uint64_t k) const noexcept {
  if (k == accounted_) return accounted_changed_ ? Measured() : Held();
  if (k > accounted_) return Held();
  if (have_closed_ && k == closed_index_) return closed_;
  return Uniform(start_ena_, start_in1_, start_in2_);
}

}  // namespace cosim
