#pragma once
// The EEPROM as part of the rig: what it holds when the run starts
// (scenario.h's EepromConfig) and where it is kept when the run ends, so that
// the next run starts from it, like a board across uploads.
//
// A file is an Intel HEX when it is named *.hex or *.eep (addresses from 0,
// or from 0x810000 as avr-objcopy writes .eeprom; bytes it does not name are
// erased, 0xFF), otherwise a raw image exactly as large as the EEPROM (what
// `keep` writes, and `avrdude -U eeprom:r:FILE:r` reads off a board).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cosim/avr.h"
#include "cosim/scenario.h"

namespace cosim {

// Throws InputError "<file>: ..." (HEX: "<file>:<line>: ...") for a missing
// or unreadable file, a raw image of another size or a HEX outside the EEPROM.
std::vector<std::uint8_t> ReadEepromFile(const std::filesystem::path& path, std::uint32_t eeprom_bytes,
                                         const std::string& mcu);

// The image the run starts from. `initial: firmware` with a firmware that
// carries no EEPROM data throws InputError: the scenario asked for data the
// file does not have.
std::vector<std::uint8_t> InitialEeprom(const EepromConfig& config, const Avr& avr, const std::string& mcu);

// Loads InitialEeprom into the MCU.
void LoadInitialEeprom(const EepromConfig& config, Avr& avr, const std::string& mcu);

// Writes the MCU's EEPROM to config.keep_file as a raw image, atomically (the
// file appears whole or not at all); nothing without keep_file.
void KeepEeprom(const EepromConfig& config, const Avr& avr);

}  // namespace cosim
