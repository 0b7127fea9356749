#include "cosim/eeprom_file.h"

#include <algorithm>
#include <fstream>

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

}  // namespace cosim
