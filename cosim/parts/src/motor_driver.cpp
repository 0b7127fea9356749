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

plant::AverageBridge ToPlantInput(const BridgeQuantum& q) noexcept {
  const double net = EffectiveDuty(q);
  if (net > 0.0) return {net, true, false};
  if (net < 0.0) return {-net, false, true};
  const double conducting = q.forward + q.reverse + q.brake;
  return conducting > 0.0 ? plant::AverageBridge{conducting, true, true} : plant::AverageBridge{};
}

void MotorDriver::Attach() {
  in1_irq_ = OutputPinIrq(avr_, config_.in1);
  in2_irq_ = OutputPinIrq(avr_, config_.in2);
  in1_ = in1_irq_->value != 0;
  in2_ = in2_irq_->value != 0;
  avr_irq_register_notify(in1_irq_, &MotorDriver::OnIn1, this);
  avr_irq_register_notify(in2_irq_, &MotorDriver::OnIn2, this);
  if (config_.ena_jumpered) {
    ena_ = true;
  } else if (config_.ena_connected) {
    ena_irq_ = OutputPinIrq(avr_, config_.ena);
    ena_ = ena_irq_->value != 0;
    avr_irq_register_notify(ena_irq_, &MotorDriver::OnEna, this);
  }
  accounted_ = avr_->cycle / quantum_cycles_;
  start_mode_ = Mode();
  booked_ = {};
  mode_since_ = Cycles{avr_->cycle};
}

plant::BridgeMode MotorDriver::Mode() const noexcept { return plant::Decode({ena_, in1_, in2_}); }

BridgeQuantum MotorDriver::FromCycles(const ModeCycles& cycles) const noexcept {
  const double q = double(quantum_cycles_);
  return {double(cycles[0]) / q, double(cycles[1]) / q, double(cycles[2]) / q};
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
    start_mode_ = Mode();
    booked_ = {};
    mode_since_ = Cycles{k * quantum_cycles_};
  }
  booked_[std::size_t(Mode())] += (now - mode_since_).count;
  mode_since_ = now;
  if (!accounted_changed_) {
    accounted_changed_ = true;
    if (listener_ != nullptr) listener_(listener_context_, Cycles{(k + 1) * quantum_cycles_});
  }
}

void MotorDriver::OnEna(avr_irq_t*, std::uint32_t value, void* self) noexcept {
  auto* driver = static_cast<MotorDriver*>(self);
  const bool high = value != 0;
  if (high == driver->ena_) return;
  driver->Changing(Cycles{driver->avr_->cycle});
  if (high) ++driver->ena_rises_;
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
  ModeCycles cycles = booked_;
  if (end > mode_since_) cycles[std::size_t(Mode())] += (end - mode_since_).count;
  return FromCycles(cycles);
}

BridgeQuantum MotorDriver::Uniform(plant::BridgeMode mode) noexcept {
  BridgeQuantum q;
  switch (mode) {
    case plant::BridgeMode::kForward:
      q.forward = 1.0;
      break;
    case plant::BridgeMode::kReverse:
      q.reverse = 1.0;
      break;
    case plant::BridgeMode::kBrake:
      q.brake = 1.0;
      break;
    case plant::BridgeMode::kCoast:
      break;
  }
  return q;
}

BridgeQuantum MotorDriver::Quantum(std::uint64_t k) const noexcept {
  if (k == accounted_) return accounted_changed_ ? Measured() : Held();
  if (k > accounted_) return Held();
  if (have_closed_ && k == closed_index_) return closed_;
  return Uniform(start_mode_);
}

}  // namespace cosim
