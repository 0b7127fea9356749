#include "cosim/sram_variable.h"

#include <stdexcept>

#include "cosim/input_error.h"

namespace cosim {

SramVariable SramVariable::FromSymbol(const ElfSymbols& symbols, const std::string& name) {
  const auto symbol = symbols.Find(name);
  if (!symbol) throw InputError("firmware has no symbol '" + name + "'");
  if (symbol->is_function) {
    throw InputError("symbol '" + name + "' is code, not an SRAM variable");
  }
  if (symbol->size_bytes < 1 || symbol->size_bytes > 8) {
    throw InputError("symbol '" + name + "' is " + std::to_string(symbol->size_bytes) +
                     " bytes; only 1..8-byte integers can be read");
  }
  // ElfSymbols already gives data symbols as SRAM addresses.
  return SramVariable(name, static_cast<std::uint16_t>(symbol->address), static_cast<std::uint8_t>(symbol->size_bytes));
}

SramVariable::SramVariable(std::string name, std::uint16_t sram_address, std::uint8_t size_bytes)
    : name_(std::move(name)), address_(sram_address), size_(size_bytes) {}

std::uint64_t SramVariable::ReadUnsigned(const avr_t* avr) const noexcept {
  std::uint64_t value = 0;
  for (int i = size_ - 1; i >= 0; --i) {
    const unsigned address = address_ + static_cast<unsigned>(i);
    const std::uint8_t byte = address <= avr->ramend ? avr->data[address] : 0;
    value = (value << 8) | byte;
  }
  return value;
}

std::int64_t SramVariable::ReadSigned(const avr_t* avr) const noexcept {
  const std::uint64_t raw = ReadUnsigned(avr);
  const unsigned bits = 8u * size_;
  if (bits == 64) return static_cast<std::int64_t>(raw);
  const std::uint64_t sign = std::uint64_t{1} << (bits - 1);
  return static_cast<std::int64_t>((raw ^ sign) - sign);  // sign-extend
}

}  // namespace cosim
