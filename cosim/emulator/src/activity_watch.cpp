#include "cosim/activity_watch.h"

#include <cstring>

extern "C" {
#include <simavr/avr_ioport.h>
#include <simavr/avr_uart.h>
#include <simavr/sim_interrupts.h>
#include <simavr/sim_io.h>
}

namespace cosim {
namespace {

constexpr int kMaxPorts = 16;
constexpr char kUarts[] = {'0', '1', '2', '3'};

}  // namespace

ActivityWatch::ActivityWatch(avr_t* avr) : avr_(avr) {
  hooks_.reserve(1 + 2 * kMaxPorts + sizeof kUarts);
  // Raised with the vector at each entry and at each RETI (the outer vector or 0).
  Add(avr_->interrupts.irq + AVR_INT_IRQ_RUNNING, &ActivityWatch::OnInterrupt, 0);
  for (avr_io_t* io = avr_->io_port; io != nullptr && hooks_.size() < 1 + 2 * kMaxPorts; io = io->next) {
    if (io->kind == nullptr || std::strcmp(io->kind, "port") != 0) continue;
    auto* port = reinterpret_cast<avr_ioport_t*>(io);
    Add(port->io.irq + IOPORT_IRQ_REG_PORT, &ActivityWatch::OnPortWrite, port->r_ddr);
    Add(port->io.irq + IOPORT_IRQ_DIRECTION_ALL, &ActivityWatch::OnDirectionWrite, port->r_ddr);
  }
  for (char uart : kUarts) {
    if (avr_irq_t* irq = avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ(uart), UART_IRQ_OUTPUT)) {
      Add(irq, &ActivityWatch::OnUartByte, 0);
    }
  }
}

ActivityWatch::~ActivityWatch() {
  for (Hook& h : hooks_) avr_irq_unregister_notify(h.irq, h.notify, &h);
}

void ActivityWatch::Add(avr_irq_t* irq, avr_irq_notify_t notify, avr_io_addr_t ddr) {
  if (irq == nullptr) return;
  hooks_.push_back(Hook{this, irq, notify, ddr});
  avr_irq_register_notify(irq, notify, &hooks_.back());
}

void ActivityWatch::Restart(Cycles now) noexcept {
  last_ = now.count;
  depth_ = 0;  // the reset empties the interrupt stack without a RETI
}

void ActivityWatch::OnInterrupt(avr_irq_t*, std::uint32_t, void* hook) noexcept {
  ActivityWatch* w = static_cast<Hook*>(hook)->watch;
  const std::uint8_t depth = w->avr_->interrupts.running_ptr;
  if (w->depth_ == 0 && depth > 0) w->isr_entry_ = w->avr_->cycle;
  w->depth_ = depth;
  w->last_ = w->avr_->cycle;
}

// Raised with the new PORT value after it is stored; irq->value still holds
// the one raised before (simavr sets it after the callbacks).
void ActivityWatch::OnPortWrite(avr_irq_t* irq, std::uint32_t value, void* hook) noexcept {
  const Hook* h = static_cast<Hook*>(hook);
  const std::uint8_t changed = std::uint8_t(value ^ irq->value);
  if ((changed & h->watch->avr_->data[h->ddr]) != 0) h->watch->last_ = h->watch->avr_->cycle;
}

// Raised with the new DDR value before it is stored.
void ActivityWatch::OnDirectionWrite(avr_irq_t*, std::uint32_t value, void* hook) noexcept {
  const Hook* h = static_cast<Hook*>(hook);
  if (std::uint8_t(value) != h->watch->avr_->data[h->ddr]) h->watch->last_ = h->watch->avr_->cycle;
}

void ActivityWatch::OnUartByte(avr_irq_t*, std::uint32_t, void* hook) noexcept {
  ActivityWatch* w = static_cast<Hook*>(hook)->watch;
  w->last_ = w->avr_->cycle;
}

}  // namespace cosim
