#pragma once
// Feeds the wired pins' levels (and UART0's bytes) into a VCD as simavr
// reports them. One notify hook per signal; each hook only formats a line.
#include <string>
#include <vector>

#include "cosim/avr.h"
#include "cosim/scenario.h"
#include "cosim/vcd_writer.h"

namespace cosim {

class PinProbe {
 public:
  struct Signal {
    std::string name;
    PinRef pin;
  };
  // Declares the wires in `vcd` (call before vcd.Begin()).
  PinProbe(Avr& avr, VcdWriter& vcd, const std::vector<Signal>& signals, char uart = '0');
  ~PinProbe();
  PinProbe(const PinProbe&) = delete;
  PinProbe& operator=(const PinProbe&) = delete;

  // The signals' current levels, in declaration order (for VcdWriter::Begin).
  std::vector<std::uint32_t> CurrentValues() const;

 private:
  struct Hook {
    PinProbe* probe;
    avr_irq_t* irq;
    int id;
  };
  static void OnChange(avr_irq_t* irq, std::uint32_t value, void* hook) noexcept;

  avr_t* avr_;
  VcdWriter& vcd_;
  std::vector<Hook> hooks_;  // reserved up front: simavr holds pointers into it
};

}  // namespace cosim
