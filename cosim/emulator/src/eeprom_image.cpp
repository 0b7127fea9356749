#include "cosim/eeprom_image.h"

#include "cosim/atomic_file.h"
#include "cosim/input_error.h"

namespace cosim {

std::vector<std::uint8_t> InitialEeprom(const EepromConfig& config, const Avr& avr, const std::string& mcu) {
  switch (config.initial) {
    case EepromConfig::Initial::kErased:
      break;
    case EepromConfig::Initial::kFirmware:
      if (avr.firmware_eeprom().empty()) {
        throw InputError(avr.firmware_path().string() +
                         ": `eeprom: {initial: firmware}` but the firmware has no EEPROM data (no .eeprom section, "
                         "no HEX records at 0x810000)");
      }
      return avr.firmware_eeprom();
    case EepromConfig::Initial::kFile:
      return ReadEepromFile(config.initial_file, avr.eeprom_bytes(), mcu);
  }
  return std::vector<std::uint8_t>(avr.eeprom_bytes(), 0xFF);
}

void LoadInitialEeprom(const EepromConfig& config, Avr& avr, const std::string& mcu) {
  avr.SetEeprom(InitialEeprom(config, avr, mcu));
}

void KeepEeprom(const EepromConfig& config, const Avr& avr) {
  if (config.keep_file.empty()) return;
  const std::vector<std::uint8_t> image = avr.Eeprom();
  AtomicFile file(config.keep_file);
  file.Write(reinterpret_cast<const char*>(image.data()), image.size());
  file.Commit();
}

}  // namespace cosim
