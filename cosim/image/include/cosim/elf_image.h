#pragma once
// What an AVR ELF puts into the MCU, read by us rather than by simavr's
// elf_read_firmware (which dereferences whatever a damaged file gives it and
// lets a .mmcu section configure the simulator, down to writing a VCD file):
// .text with .data's initial values right after it (what avr-objcopy puts in
// the HEX), the code's end, and the .eeprom, .fuse and .lock contents.
// Everything is checked before anything is loaded.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cosim {

struct ElfImage {
  // From flash_base: .text, then .data's initial values, and every other
  // section the link placed in the flash (a bootloader's, a far table: at
  // its address, erased flash 0xFF in the gaps), as avr-objcopy's HEX has it.
  std::uint32_t flash_base = 0;
  std::vector<std::uint8_t> flash;
  std::uint32_t code_end_byte = 0;       // first byte past the last code (.text or another executable section)
  std::uint32_t flash_bytes_used = 0;    // the sections' bytes, without the gaps between them
  std::vector<std::uint8_t> eeprom;      // .eeprom (empty: none)
  std::vector<std::uint8_t> fuses;       // .fuse (empty: none)
  std::optional<std::uint8_t> lockbits;  // .lock
  std::string mmcu;                      // the .mmcu section's MCU name ("" without one)
  // .data + .bss + .noinit: the SRAM the program takes before its stack and
  // heap (what avr-size and the Arduino IDE count as RAM).
  std::uint32_t ram_bytes = 0;
};

struct ElfLimits {
  std::uint32_t flash_bytes;
  std::uint32_t eeprom_bytes;
  std::uint32_t fuse_bytes;
};

// Throws InputError "<file>: <what>" for a file that is not a loadable AVR ELF
// or does not fit the MCU.
ElfImage ReadElfImage(const std::filesystem::path& path, const ElfLimits& limits);

}  // namespace cosim
