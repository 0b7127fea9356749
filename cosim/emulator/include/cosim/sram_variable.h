#pragma once
// A firmware variable in the MCU's SRAM, found by its ELF symbol, read the
// way the firmware itself would (little-endian, 1..8 bytes).
#include <cstdint>
#include <string>

#include "cosim/elf_symbols.h"

extern "C" {
#include <simavr/sim_avr.h>
}

namespace cosim {

class SramVariable {
 public:
  // Throws InputError naming the symbol when the ELF has no data
  // symbol of that name, or its size is not 1..8 bytes.
  static SramVariable FromSymbol(const ElfSymbols& symbols, const std::string& name);
  SramVariable(std::string name, std::uint16_t sram_address, std::uint8_t size_bytes);

  std::int64_t ReadSigned(const avr_t* avr) const noexcept;
  std::uint64_t ReadUnsigned(const avr_t* avr) const noexcept;

  const std::string& name() const noexcept { return name_; }
  std::uint16_t sram_address() const noexcept { return address_; }
  std::uint8_t size_bytes() const noexcept { return size_; }

 private:
  std::string name_;
  std::uint16_t address_;
  std::uint8_t size_;
};

}  // namespace cosim
