#include "cosim/pin_probe.h"

extern "C" {
#include <simavr/avr_uart.h>
}

namespace cosim {

PinProbe::PinProbe(Avr& avr, VcdWriter& vcd, const std::vector<Signal>& signals, char uart)
    : avr_(avr.raw()), vcd_(vcd) {
  hooks_.reserve(signals.size() + 1);
  for (const Signal& s : signals) {
    hooks_.push_back({this, avr.PinIrq(s.pin.port, s.pin.bit), vcd.AddWire(s.name)});
  }
  avr_irq_t* tx = avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ(uart), UART_IRQ_OUTPUT);
  if (tx != nullptr) hooks_.push_back({this, tx, vcd.AddWire(std::string("uart") + uart + "_tx_byte", 8)});
  for (Hook& h : hooks_) avr_irq_register_notify(h.irq, &PinProbe::OnChange, &h);
}

PinProbe::~PinProbe() {
  for (Hook& h : hooks_) avr_irq_unregister_notify(h.irq, &PinProbe::OnChange, &h);
}

std::vector<std::uint32_t> PinProbe::CurrentValues() const {
  std::vector<std::uint32_t> values;
  for (const Hook& h : hooks_) values.push_back(h.irq->value);
  return values;
}

void PinProbe::OnChange(avr_irq_t*, std::uint32_t value, void* hook) noexcept {
  auto* h = static_cast<Hook*>(hook);
  h->probe->vcd_.Change(Cycles{h->probe->avr_->cycle}, h->id, value);
}

}  // namespace cosim
