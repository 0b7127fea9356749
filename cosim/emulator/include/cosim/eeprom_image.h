#pragma once
// The EEPROM as part of the rig: what it holds when the run starts
// (scenario.h's EepromConfig) and where it is kept when the run ends, so that
// the next run starts from it, like a board across uploads.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cosim/avr.h"
#include "cosim/eeprom_file.h"
#include "cosim/scenario.h"

namespace cosim {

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
