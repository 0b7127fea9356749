#include "cosim/firmware_image.h"

#include <array>
#include <cstdint>
#include <fstream>
#include <stdexcept>

#include "cosim/input_error.h"
#include "cosim/intel_hex.h"

namespace cosim {
namespace {

constexpr std::uint16_t kEmAvr = 83;
constexpr std::uint32_t kEfAvrArchMask = 0x7f;

// avr-gcc's -mmcu families, as written in e_flags (binutils' EF_AVR_ARCH_*).
std::string ArchName(std::uint32_t arch) {
  switch (arch) {
    case 1:
      return "avr1";
    case 2:
      return "avr2";
    case 25:
      return "avr25";
    case 3:
      return "avr3";
    case 31:
      return "avr31";
    case 35:
      return "avr35";
    case 4:
      return "avr4";
    case 5:
      return "avr5 (e.g. atmega328p)";
    case 51:
      return "avr51 (e.g. atmega1284p)";
    case 6:
      return "avr6 (atmega2560/2561)";
    case 100:
      return "avrtiny";
    default:
      return arch >= 101 ? "avrxmega" + std::to_string(arch - 100) : "avr arch " + std::to_string(arch);
  }
}

std::uint32_t ExpectedArch(const std::string& mcu) {
  if (mcu == "atmega2560" || mcu == "atmega2561") return 6;
  if (mcu == "atmega1280" || mcu == "atmega1281" || mcu == "atmega1284p" || mcu == "atmega1284") return 51;
  if (mcu == "atmega328p" || mcu == "atmega328" || mcu == "atmega644p" || mcu == "atmega32u4") return 5;
  return 0;  // unknown: do not check
}

// Flash of the MCUs ExpectedArch knows; others: the 16 MiB a 24-bit AVR
// program counter could address (the Avr checks the real size when loading).
std::uint32_t FlashBytes(const std::string& mcu) {
  if (mcu == "atmega2560" || mcu == "atmega2561") return 256 * 1024;
  if (mcu == "atmega1280" || mcu == "atmega1281" || mcu == "atmega1284p" || mcu == "atmega1284") return 128 * 1024;
  if (mcu == "atmega644p") return 64 * 1024;
  if (mcu == "atmega328p" || mcu == "atmega328" || mcu == "atmega32u4") return 32 * 1024;
  return 16 * 1024 * 1024;
}

std::uint32_t EepromBytes(const std::string& mcu) {
  if (mcu == "atmega328p" || mcu == "atmega328" || mcu == "atmega32u4") return 1024;
  if (mcu == "atmega644p") return 2048;
  if (mcu == "atmega2560" || mcu == "atmega2561" || mcu == "atmega1280" || mcu == "atmega1281" ||
      mcu == "atmega1284p" || mcu == "atmega1284") {
    return 4096;
  }
  return 0x10000;
}

InputError Error(const std::filesystem::path& path, const std::string& what) {
  return InputError(path.string() + ": " + what);
}

}  // namespace

FirmwareFormat CheckFirmwareFile(const std::filesystem::path& path, const std::string& mcu) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error(path, "firmware file not found");
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(path, "firmware is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, "cannot open firmware file");
  std::array<unsigned char, 52> header{};
  in.read(reinterpret_cast<char*>(header.data()), header.size());
  const auto got = static_cast<std::size_t>(in.gcount());

  if (got >= 4 && header[0] == 0x7f && header[1] == 'E' && header[2] == 'L' && header[3] == 'F') {
    if (got < header.size() || header[4] != 1 || header[5] != 1) {
      throw Error(path, "ELF file is not 32-bit little-endian, so not an AVR ELF");
    }
    const std::uint16_t machine = std::uint16_t(header[18] | (header[19] << 8));
    if (machine != kEmAvr) {
      throw Error(path, "not an AVR ELF (e_machine " + std::to_string(machine) + ", AVR is 83)");
    }
    const std::uint32_t flags = std::uint32_t(header[36]) | (std::uint32_t(header[37]) << 8) |
                                (std::uint32_t(header[38]) << 16) | (std::uint32_t(header[39]) << 24);
    const std::uint32_t arch = flags & kEfAvrArchMask;
    const std::uint32_t expected = ExpectedArch(mcu);
    if (expected != 0 && arch != expected) {
      throw Error(path, "ELF built for " + ArchName(arch) + ", not for " + mcu + " (" + ArchName(expected) + ")");
    }
    return FirmwareFormat::kElf;
  }
  if (got >= 1 && header[0] == ':') {
    ReadIntelHex(path, FlashBytes(mcu), mcu, EepromBytes(mcu));  // the whole file, so that a corrupt one fails here
    return FirmwareFormat::kIntelHex;
  }
  throw Error(path, "neither an AVR ELF nor an Intel HEX file");
}

}  // namespace cosim
