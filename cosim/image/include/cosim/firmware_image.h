#pragma once
// Identifies a firmware file before simavr sees it, so that a wrong file
// gives one clear line instead of simavr's scattered messages.
#include <filesystem>
#include <string>

namespace cosim {

enum class FirmwareFormat { kElf, kIntelHex };

// Throws InputError("<file>: ...") when the file is missing, is neither an
// AVR ELF nor an Intel HEX file, is an ELF built for an AVR architecture other
// than the one `mcu` belongs to, or is a HEX file that ReadIntelHex refuses
// (intel_hex.h: checked whole, "<file>:<line>: ...").
FirmwareFormat CheckFirmwareFile(const std::filesystem::path& path, const std::string& mcu);

}  // namespace cosim
