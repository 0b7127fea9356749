#pragma once
// Symbols of an AVR ELF: where the firmware keeps a variable (so the cosim
// can read the firmware's own view from SRAM) and which function a PC is in.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cosim {

struct ElfSymbol {
  std::string name;
  std::uint32_t address;  // flash byte address for code, SRAM address for data
  std::uint32_t size_bytes;
  bool is_function;
  // As C++ spells it, for a mangled name ("_ZL5ticks" -> "ticks",
  // "_Z6OnEdgev" -> "OnEdge"); empty for a C name.
  std::string plain_name = {};
};

class ElfSymbols {
 public:
  ElfSymbols() = default;
  // Reads the symbol table; an ELF without one gives an empty table.
  static ElfSymbols Read(const std::filesystem::path& elf_path);

  // By its ELF name, or else by its plain C++ name (a C++ file static is
  // only in the ELF mangled). Throws InputError naming the candidates when a
  // plain name fits several symbols.
  std::optional<ElfSymbol> Find(const std::string& name) const;
  // The function containing a flash byte address, e.g. "loop+0x1a".
  std::string Describe(std::uint32_t flash_byte_address) const;
  const std::vector<ElfSymbol>& all() const noexcept { return symbols_; }

 private:
  std::vector<ElfSymbol> symbols_;  // sorted by address
  std::uint32_t code_end_ = 0;      // end of the last function, flash byte address
};

// avr-gcc links data at 0x800000 in the ELF's address space.
inline constexpr std::uint32_t kAvrElfDataOffset = 0x800000;

}  // namespace cosim
