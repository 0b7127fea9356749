#include "cosim/firmware_variables.h"

#include <cstring>
#include <stdexcept>

#include "cosim/input_error.h"

namespace cosim {
namespace {

// The suffixes of `name:type` (sizes: SizeOf).
struct TypeInfo {
  const char* name;
  VariableType type;
};
constexpr TypeInfo kTypes[] = {
    {"i8", VariableType::kI8},   {"u8", VariableType::kU8},   {"i16", VariableType::kI16},
    {"u16", VariableType::kU16}, {"i32", VariableType::kI32}, {"u32", VariableType::kU32},
    {"i64", VariableType::kI64}, {"u64", VariableType::kU64}, {"f32", VariableType::kF32},
};

// A switch, not a search of kTypes: the profiler reads a variable after every instruction.
std::uint32_t SizeOf(VariableType t) noexcept {
  switch (t) {
    case VariableType::kI8:
    case VariableType::kU8:
      return 1;
    case VariableType::kI16:
    case VariableType::kU16:
      return 2;
    case VariableType::kI32:
    case VariableType::kU32:
    case VariableType::kF32:
      return 4;
    case VariableType::kI64:
    case VariableType::kU64:
      return 8;
  }
  return 0;
}

// The variable's bytes, little-endian as avr-gcc stores them.
std::optional<std::uint64_t> RawBits(const FirmwareVariable& v, const std::uint8_t* sram,
                                     std::uint32_t sram_size) noexcept {
  const std::uint32_t size = SizeOf(v.type);
  if (v.sram_address + size > sram_size) return std::nullopt;
  std::uint64_t raw = 0;
  for (std::uint32_t i = 0; i < size; ++i) raw |= std::uint64_t(sram[v.sram_address + i]) << (8 * i);
  return raw;
}

}  // namespace

FirmwareVariable ResolveFirmwareVariable(const ElfSymbols& symbols, const std::string& spec) {
  FirmwareVariable v;
  const auto colon = spec.find(':');
  v.name = spec.substr(0, colon);
  const auto symbol = symbols.Find(v.name);
  if (!symbol || symbol->is_function) {
    throw std::invalid_argument("firmware variable '" + v.name + "': the ELF has no data symbol of that name");
  }
  v.sram_address = symbol->address;
  if (colon != std::string::npos) {
    const std::string type = spec.substr(colon + 1);
    bool found = false;
    for (const auto& info : kTypes) {
      if (type == info.name) {
        v.type = info.type;
        found = true;
      }
    }
    if (!found) throw std::invalid_argument("firmware variable '" + spec + "': unknown type '" + type + "'");
    if (symbol->size_bytes != 0 && SizeOf(v.type) > symbol->size_bytes) {
      throw std::invalid_argument("firmware variable '" + spec + "': " + type + " is larger than the symbol's " +
                                  std::to_string(symbol->size_bytes) + " bytes");
    }
    return v;
  }
  switch (symbol->size_bytes) {
    case 1:
      v.type = VariableType::kI8;
      break;
    case 2:
      v.type = VariableType::kI16;
      break;
    case 4:
      v.type = VariableType::kI32;
      break;
    case 8:
      v.type = VariableType::kI64;
      break;
    default:
      throw std::invalid_argument("firmware variable '" + v.name + "' has " + std::to_string(symbol->size_bytes) +
                                  " bytes: name its type, e.g. " + v.name + ":u8");
  }
  return v;
}

FirmwareVariable ResolveIntegerVariable(const ElfSymbols& symbols, const std::string& name) {
  const auto symbol = symbols.Find(name);
  if (!symbol) throw InputError("firmware has no symbol '" + name + "'");
  if (symbol->is_function) throw InputError("symbol '" + name + "' is code, not an SRAM variable");
  const std::uint32_t bytes = symbol->size_bytes;
  if (bytes != 1 && bytes != 2 && bytes != 4 && bytes != 8) {
    throw InputError("symbol '" + name + "' is " + std::to_string(bytes) +
                     " bytes; only 1-, 2-, 4- and 8-byte integers can be read");
  }
  return ResolveFirmwareVariable(symbols, name);
}

std::uint32_t FirmwareVariableBytes(const FirmwareVariable& v) noexcept { return SizeOf(v.type); }

std::optional<std::int64_t> ReadFirmwareInteger(const FirmwareVariable& v, const std::uint8_t* sram,
                                                std::uint32_t sram_size) noexcept {
  const std::optional<std::uint64_t> raw = RawBits(v, sram, sram_size);
  if (!raw) return std::nullopt;
  switch (v.type) {
    case VariableType::kI8:
      return std::int8_t(*raw);
    case VariableType::kI16:
      return std::int16_t(*raw);
    case VariableType::kI32:
      return std::int32_t(*raw);
    default:
      return std::int64_t(*raw);  // unsigned types and f32: their bits, zero-extended
  }
}

std::optional<double> ReadFirmwareVariable(const FirmwareVariable& v, const std::uint8_t* sram,
                                           std::uint32_t sram_size) noexcept {
  const std::optional<std::uint64_t> read = RawBits(v, sram, sram_size);
  if (!read) return std::nullopt;
  const std::uint64_t raw = *read;
  switch (v.type) {
    case VariableType::kI8:
      return double(std::int8_t(raw));
    case VariableType::kU8:
      return double(std::uint8_t(raw));
    case VariableType::kI16:
      return double(std::int16_t(raw));
    case VariableType::kU16:
      return double(std::uint16_t(raw));
    case VariableType::kI32:
      return double(std::int32_t(raw));
    case VariableType::kU32:
      return double(std::uint32_t(raw));
    case VariableType::kI64:
      return double(std::int64_t(raw));
    case VariableType::kU64:
      return double(raw);
    case VariableType::kF32: {
      const auto bits = std::uint32_t(raw);
      float f;
      std::memcpy(&f, &bits, sizeof f);
      return double(f);
    }
  }
  return std::nullopt;
}

}  // namespace cosim
