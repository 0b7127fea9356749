// Fuzz target: loading a firmware file, the way a run does (format check,
// the HEX or ELF read into a fresh MCU, the ELF's symbol table). Any bytes
// must end in a loaded MCU or in a one-line std::runtime_error naming the
// file; never a crash, never a sanitizer report.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "cosim/avr.h"
#include "cosim/elf_symbols.h"
#include "cosim/firmware_image.h"

namespace {

// One scratch file per process (libFuzzer runs inputs one after another).
const std::filesystem::path& ScratchFile() {
  static const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("cosim_fuzz_firmware_" + std::to_string(::getpid()));
  return path;
}

void Write(const std::filesystem::path& path, const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path& path = ScratchFile();
  Write(path, data, size);
  try {
    const cosim::Avr avr(path);
    if (cosim::CheckFirmwareFile(path, "atmega2560") == cosim::FirmwareFormat::kElf) {
      const cosim::ElfSymbols symbols = cosim::ElfSymbols::Read(path);
      for (const cosim::ElfSymbol& s : symbols.all()) (void)symbols.Describe(s.address);
    }
  } catch (const std::runtime_error&) {
  }
  std::filesystem::remove(path);
  return 0;
}
