#pragma once
// A strict Intel HEX reader: the whole file is checked before any byte of it
// is loaded, so a corrupt or cut-short image is refused rather than run half
// loaded. Checked: every line is a record (`:` and hex digit pairs), its length
// byte matches the line, its checksum, its type (00 data, 01 end of file, 02/04
// extended segment/linear address, 03/05 start address, ignored), one
// end-of-file record with nothing but blank lines after it, no two records
// writing the same byte, and every byte inside the flash or, at 0x810000 (where
// avr-objcopy puts .eeprom in a HEX), inside the EEPROM.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace cosim {

// One run of contiguous bytes.
struct HexSegment {
  std::uint32_t address = 0;  // byte address in flash
  std::vector<std::uint8_t> bytes;
};

// The virtual address avr-gcc and avr-objcopy give EEPROM data.
inline constexpr std::uint32_t kHexEepromBase = 0x810000;

// The image: segments in address order, neither overlapping nor adjacent.
struct HexImage {
  std::vector<HexSegment> segments;
  // Records at kHexEepromBase and above, addressed from the EEPROM's start.
  std::vector<HexSegment> eeprom;
  std::uint32_t end() const noexcept {
    return segments.empty() ? 0 : segments.back().address + std::uint32_t(segments.back().bytes.size());
  }
};

// `text` is the file's contents; `file` and `mcu` only name them in messages.
// `eeprom_bytes` 0: EEPROM records are refused like any outside the flash.
// Throws InputError "<file>:<line>: <what>, got <value>" (addresses in hex).
HexImage ParseIntelHex(std::string_view text, const std::string& file, std::uint32_t flash_bytes,
                       const std::string& mcu, std::uint32_t eeprom_bytes = 0);
// The same from a file, refusing one larger than any HEX of that flash could be.
HexImage ReadIntelHex(const std::filesystem::path& path, std::uint32_t flash_bytes, const std::string& mcu,
                      std::uint32_t eeprom_bytes = 0);
// A HEX of EEPROM contents alone (an Arduino/avrdude .eep file): addresses
// from 0, or from kHexEepromBase as in a firmware HEX; returned in `eeprom`.
HexImage ReadEepromHex(const std::filesystem::path& path, std::uint32_t eeprom_bytes, const std::string& mcu);

}  // namespace cosim
