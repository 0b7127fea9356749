#pragma once
// Whether the firmware used the rig signals its scenario wired, judged from
// what simavr shows of the ports, for warnings after a run (never a verdict):
//
// - an output (motor_ena unless jumpered, motor_in1/in2, sonar_trig) the
//   firmware never drove: its DDR bit was never set during the run (the pin
//   floated; the message says if PORT writes switched its pull-up, a missing
//   pinMode). An output held at one level is not warned about: a short or
//   held run leaves a healthy firmware's bridge pins low;
// - an input (encoder_a/b, sonar_echo) the firmware drove against the sensor:
//   its DDR bit was set at some time (first time and whether still at the end);
// - an input the firmware never read: the port's PINx register was never
//   read (simavr raises the port's "pin" IRQ on each read; one port read
//   counts for all its pins) and no interrupt on that pin was ever enabled:
//   INTn in EIMSK, its PCINT in PCMSKn with the PCICR group, the timer input
//   capture (ICIEn) for an ICPn pin, or a timer clocked from its Tn pin. The
//   interrupt and timer registers are looked at every yield of the engine and
//   at the end; a firmware that only polls a flag (ICFn) or reads the pin
//   through the ADC is not seen, and gets the warning.
//
// Only IRQ notifications are used (no IO read/write handler is replaced).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cosim/avr.h"
#include "cosim/cycles.h"
#include "cosim/scenario.h"

namespace cosim {

class WiringUsage {
 public:
  WiringUsage(Avr& avr, const Wiring& wiring);
  ~WiringUsage();
  WiringUsage(const WiringUsage&) = delete;
  WiringUsage& operator=(const WiringUsage&) = delete;

  // Before the firmware's first instruction.
  void Attach();
  // Looks at the interrupt-enable and timer registers now.
  void Poll() noexcept;
  // One line per signal the firmware did not use as wired, in signal order.
  std::vector<std::string> Warnings() const;

 private:
  struct Signal {
    const char* name;
    PinRef pin;
    bool input;  // the rig drives it (encoder, echo)
    // What the run showed.
    bool ddr_ever_set = false;
    std::optional<std::uint64_t> ddr_first_set_cycle = std::nullopt;
    bool pull_up_seen = false;  // the pin went high with its DDR bit clear
    bool interrupt_enabled = false;
    avr_irq_t* pin_irq = nullptr;
  };
  struct Port {
    char name = 0;
    avr_irq_t* ddr_irq = nullptr;
    avr_irq_t* read_irq = nullptr;
    bool read = false;
  };

  static void OnDdr(avr_irq_t* irq, std::uint32_t value, void* self) noexcept;
  static void OnPinRead(avr_irq_t* irq, std::uint32_t value, void* self) noexcept;
  static void OnOutputLevel(avr_irq_t* irq, std::uint32_t value, void* self) noexcept;
  std::uint8_t Ddr(char port) const noexcept;
  Port* PortOf(char name) noexcept;
  const Port* PortOf(char name) const noexcept;
  bool InterruptEnabled(const PinRef& pin) const noexcept;

  avr_t* avr_;
  double f_cpu_hz_;
  std::vector<Signal> signals_;
  std::vector<Port> ports_;
};

}  // namespace cosim
