#pragma once
// Firmware globals read from SRAM by ELF symbol name, so a recording shows
// the firmware's own view (its encoder counter, its loop statistics).
//
// A name may carry its type: "encoder_count:i32", "gain:f32". Without one,
// a variable is a little-endian signed integer of its symbol's size
// (1, 2, 4 or 8 bytes). Types: i8 u8 i16 u16 i32 u32 i64 u64 f32.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cosim/elf_symbols.h"

namespace cosim {

enum class VariableType { kI8, kU8, kI16, kU16, kI32, kU32, kI64, kU64, kF32 };

struct FirmwareVariable {
  std::string name;  // the symbol, without the type suffix
  std::uint32_t sram_address = 0;
  VariableType type = VariableType::kI32;
};

// Throws std::invalid_argument naming the variable when the ELF has no such
// data symbol or the type does not fit its size.
FirmwareVariable ResolveFirmwareVariable(const ElfSymbols& symbols, const std::string& spec);

// An integer variable by its symbol alone (a counter the profiler follows),
// typed by its size: 1, 2, 4 or 8 bytes as i8..i64. Throws InputError naming
// the symbol when the ELF has no such data symbol or it is another size.
FirmwareVariable ResolveIntegerVariable(const ElfSymbols& symbols, const std::string& name);

// How many bytes the variable's type takes.
std::uint32_t FirmwareVariableBytes(const FirmwareVariable& v) noexcept;

// The value of a variable in an SRAM image (avr->data); nullopt if it lies outside.
std::optional<double> ReadFirmwareVariable(const FirmwareVariable& v, const std::uint8_t* sram,
                                           std::uint32_t sram_size) noexcept;

// The same as an integer, sign- or zero-extended by its type (the bits of
// an f32); nullopt if it lies outside.
std::optional<std::int64_t> ReadFirmwareInteger(const FirmwareVariable& v, const std::uint8_t* sram,
                                                std::uint32_t sram_size) noexcept;

}  // namespace cosim
