#include "cosim/eeprom_image.h"

#include <fstream>
#include <iterator>

#include "cosim/atomic_file.h"
#include "cosim/input_error.h"
#include "cosim/intel_hex.h"

namespace cosim {
namespace {

bool IsHexName(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  return ext == ".hex" || ext == ".HEX" || ext == ".eep" || ext == ".ihex";
}

}  // namespace

std::vector<std::uint8_t> ReadEepromFile(const std::filesystem::path& path, std::uint32_t eeprom_bytes,
                                         const std::string& mcu) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path.string() + ": EEPROM file not found");
  std::vector<std::uint8_t> image(eeprom_bytes, 0xFF);
  if (IsHexName(path)) {
    for (const HexSegment& segment : ReadEepromHex(path, eeprom_bytes, mcu).eeprom) {
      std::copy(segment.bytes.begin(), segment.bytes.end(), image.begin() + segment.address);
    }
    return image;
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size != eeprom_bytes) {
    throw InputError(path.string() + ": expected a raw EEPROM image of " + std::to_string(eeprom_bytes) +
                     " bytes (the " + mcu + " EEPROM; name a HEX *.hex or *.eep), got " +
                     (ec ? std::string("an unreadable file") : std::to_string(size) + " bytes"));
  }
  std::ifstream in(path, std::ios::binary);
  in.read(reinterpret_cast<char*>(image.data()), std::streamsize(image.size()));
  if (std::size_t(in.gcount()) != image.size()) throw InputError(path.string() + ": cannot read the EEPROM image");
  return image;
}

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
