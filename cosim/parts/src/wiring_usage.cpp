#include "cosim/wiring_usage.h"

#include <cstdio>

extern "C" {
#include <simavr/avr_ioport.h>
}

namespace cosim {
namespace {

// ATmega2560 data-space addresses (datasheet register summary).
constexpr std::uint16_t kEimsk = 0x3D;
constexpr std::uint16_t kPcicr = 0x68;
constexpr std::uint16_t kPcmsk[3] = {0x6B, 0x6C, 0x6D};
constexpr int kIcieBit = 5;
struct CaptureTimer {
  char port;
  int bit;
  std::uint16_t timsk;
};
constexpr CaptureTimer kCapturePins[] = {{'D', 4, 0x6F}, {'E', 7, 0x71}, {'L', 0, 0x72}, {'L', 1, 0x73}};
struct ClockPin {
  char port;
  int bit;
  std::uint16_t tccrb;
};
constexpr ClockPin kClockPins[] = {{'D', 7, 0x45}, {'D', 6, 0x81}, {'E', 6, 0x91}, {'H', 7, 0xA1}, {'L', 2, 0x121}};

// INTn or PCINTn of a pin: {register, bit, group bit in PCICR or -1}.
struct InterruptSource {
  std::uint16_t mask_register;
  int bit;
  int pcicr_bit;  // -1: an external interrupt (EIMSK)
};
std::optional<InterruptSource> PinInterrupt(const PinRef& pin) {
  if (pin.port == 'D' && pin.bit <= 3) return InterruptSource{kEimsk, pin.bit, -1};
  if (pin.port == 'E' && pin.bit >= 4) return InterruptSource{kEimsk, pin.bit, -1};
  if (pin.port == 'B') return InterruptSource{kPcmsk[0], pin.bit, 0};
  if (pin.port == 'E' && pin.bit == 0) return InterruptSource{kPcmsk[1], 0, 1};
  if (pin.port == 'J' && pin.bit <= 6) return InterruptSource{kPcmsk[1], pin.bit + 1, 1};
  if (pin.port == 'K') return InterruptSource{kPcmsk[2], pin.bit, 2};
  return std::nullopt;
}

std::string Label(const char* name, const PinRef& pin) {
  return std::string(name) + " (pin " + std::to_string(pin.arduino_pin) + ", P" + pin.port + std::to_string(pin.bit) +
         ")";
}

}  // namespace

WiringUsage::WiringUsage(Avr& avr, const Wiring& wiring) : avr_(avr.raw()), f_cpu_hz_(double(avr.f_cpu_hz())) {
  if (!wiring.rig_attached) return;  // nothing wired, nothing to judge
  signals_ = {{"encoder_a", wiring.encoder_a, true}, {"encoder_b", wiring.encoder_b, true}};
  if (!wiring.ena_jumpered) signals_.push_back({"motor_ena", wiring.motor_ena, false});
  signals_.push_back({"motor_in1", wiring.motor_in1, false});
  signals_.push_back({"motor_in2", wiring.motor_in2, false});
  signals_.push_back({"sonar_trig", wiring.sonar_trig, false});
  signals_.push_back({"sonar_echo", wiring.sonar_echo, true});
  for (const Signal& s : signals_) {
    if (PortOf(s.pin.port) == nullptr) ports_.push_back({s.pin.port});
  }
}

WiringUsage::~WiringUsage() {
  for (Port& p : ports_) {
    if (p.ddr_irq != nullptr) avr_irq_unregister_notify(p.ddr_irq, &WiringUsage::OnDdr, this);
    if (p.read_irq != nullptr) avr_irq_unregister_notify(p.read_irq, &WiringUsage::OnPinRead, this);
  }
  for (Signal& s : signals_) {
    if (s.pin_irq != nullptr) avr_irq_unregister_notify(s.pin_irq, &WiringUsage::OnOutputLevel, this);
  }
}

void WiringUsage::Attach() {
  for (Port& p : ports_) {
    p.ddr_irq = avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ(p.name), IOPORT_IRQ_DIRECTION_ALL);
    p.read_irq = avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ(p.name), IOPORT_IRQ_REG_PIN);
    avr_irq_register_notify(p.ddr_irq, &WiringUsage::OnDdr, this);
    avr_irq_register_notify(p.read_irq, &WiringUsage::OnPinRead, this);
  }
  for (Signal& s : signals_) {
    if (s.input) continue;
    s.pin_irq = avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ(s.pin.port), s.pin.bit);
    avr_irq_register_notify(s.pin_irq, &WiringUsage::OnOutputLevel, this);
  }
}

std::uint8_t WiringUsage::Ddr(char port) const noexcept {
  avr_ioport_state_t state{};
  if (avr_ioctl(avr_, AVR_IOCTL_IOPORT_GETSTATE(port), &state) != 0) return 0;
  return std::uint8_t(state.ddr);
}

WiringUsage::Port* WiringUsage::PortOf(char name) noexcept {
  for (Port& p : ports_) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

const WiringUsage::Port* WiringUsage::PortOf(char name) const noexcept {
  for (const Port& p : ports_) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

void WiringUsage::OnDdr(avr_irq_t* irq, std::uint32_t value, void* self) noexcept {
  auto* usage = static_cast<WiringUsage*>(self);
  for (const Port& p : usage->ports_) {
    if (p.ddr_irq != irq) continue;
    for (Signal& s : usage->signals_) {
      if (s.pin.port != p.name || (value & (1u << s.pin.bit)) == 0) continue;
      if (!s.ddr_ever_set) s.ddr_first_set_cycle = usage->avr_->cycle;
      s.ddr_ever_set = true;
    }
  }
}

void WiringUsage::OnPinRead(avr_irq_t* irq, std::uint32_t, void* self) noexcept {
  for (Port& p : static_cast<WiringUsage*>(self)->ports_) {
    if (p.read_irq == irq) p.read = true;
  }
}

void WiringUsage::OnOutputLevel(avr_irq_t* irq, std::uint32_t value, void* self) noexcept {
  auto* usage = static_cast<WiringUsage*>(self);
  for (Signal& s : usage->signals_) {
    if (s.pin_irq != irq || value == 0 || s.pull_up_seen) continue;
    // High with the DDR bit clear: a PORT write switched the pull-up.
    if ((usage->Ddr(s.pin.port) & (1u << s.pin.bit)) == 0) s.pull_up_seen = true;
  }
}

bool WiringUsage::InterruptEnabled(const PinRef& pin) const noexcept {
  const std::uint8_t* data = avr_->data;
  if (const auto source = PinInterrupt(pin)) {
    const bool group_on = source->pcicr_bit < 0 || (data[kPcicr] & (1u << source->pcicr_bit)) != 0;
    if (group_on && (data[source->mask_register] & (1u << source->bit)) != 0) return true;
  }
  for (const CaptureTimer& t : kCapturePins) {
    if (t.port == pin.port && t.bit == pin.bit && (data[t.timsk] & (1u << kIcieBit)) != 0) return true;
  }
  for (const ClockPin& c : kClockPins) {
    if (c.port == pin.port && c.bit == pin.bit && (data[c.tccrb] & 0x07u) >= 6) return true;  // CSn = 6/7: Tn
  }
  return false;
}

void WiringUsage::Poll() noexcept {
  for (Signal& s : signals_) {
    if (s.input && !s.interrupt_enabled) s.interrupt_enabled = InterruptEnabled(s.pin);
  }
}

std::vector<std::string> WiringUsage::Warnings() const {
  std::vector<std::string> out;
  for (const Signal& s : signals_) {
    const std::string label = "wiring: " + Label(s.name, s.pin);
    const std::string ddr_bit = std::string("DDR") + s.pin.port + " bit " + std::to_string(s.pin.bit);
    if (!s.input) {
      if (!s.ddr_ever_set) {
        out.push_back(label + " is never driven: the firmware never set " + ddr_bit +
                      (s.pull_up_seen ? " (it only switched the pin's pull-up: no pinMode OUTPUT?)"
                                      : ", so the pin floated the whole run"));
      }
      continue;
    }
    if (s.ddr_ever_set) {
      char when[64];
      std::snprintf(when, sizeof when, "%.6f", double(s.ddr_first_set_cycle.value_or(0)) / f_cpu_hz_);
      const bool at_end = (Ddr(s.pin.port) & (1u << s.pin.bit)) != 0;
      out.push_back(label + " is an input the firmware made an output (" + ddr_bit + " set at t = " + when + " s" +
                    (at_end ? ", still at the end" : ", cleared again later") + "): it drives against the sensor");
    }
    const Port* port = PortOf(s.pin.port);
    if (!(port != nullptr && port->read) && !s.interrupt_enabled) {
      out.push_back(label + " is never read: the firmware never read PIN" + s.pin.port +
                    " nor enabled an interrupt, input capture or timer clock on the pin");
    }
  }
  return out;
}

}  // namespace cosim
