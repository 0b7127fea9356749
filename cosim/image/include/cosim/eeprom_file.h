#pragma once
// An EEPROM image read from a file, checked against the MCU's EEPROM: what
// the scenario loader validates and the emulator loads.
//
// A file is an Intel HEX when it is named *.hex or *.eep (addresses from 0,
// or from 0x810000 as avr-objcopy writes .eeprom; bytes it does not name are
// erased, 0xFF), otherwise a raw image exactly as large as the EEPROM (what
// `keep` writes, and `avrdude -U eeprom:r:FILE:r` reads off a board).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace cosim {

// Throws InputError "<file>: ..." (HEX: "<file>:<line>: ...") for a missing
// or unreadable file, a raw image of another size or a HEX outside the EEPROM.
std::vector<std::uint8_t> ReadEepromFile(const std::filesystem::path& path, std::uint32_t eeprom_bytes,
                                         const std::string& mcu);

}  // namespace cosim
