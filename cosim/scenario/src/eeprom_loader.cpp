// The `eeprom:` section: what the MCU's EEPROM holds at the start and where
// it is kept at the end (cosim/eeprom_image.h).
#include <filesystem>

#include "cosim/eeprom_file.h"
#include "loader_sections.h"

namespace cosim::detail {
namespace {

std::filesystem::path Resolve(const std::string& written, const std::filesystem::path& source_file) {
  std::filesystem::path path = written;
  if (path.is_relative()) path = source_file.parent_path() / path;
  return path.lexically_normal();
}

}  // namespace

void ReadEeprom(const YamlContext& ctx, const YAML::Node& node, const std::filesystem::path& source_file,
                const std::filesystem::path& firmware, bool check_files, EepromConfig& eeprom) {
  const MapReader map(ctx, node, "eeprom", {"initial", "keep"});
  if (map.Has("initial")) {
    const YAML::Node value = map.Get("initial");
    const std::string written = ReadString(ctx, value, "eeprom.initial");
    if (written == "erased") {
      eeprom.initial = EepromConfig::Initial::kErased;
    } else if (written == "firmware" || written == "elf") {
      if (written == "elf" && firmware.extension() != ".elf") {
        ctx.Fail(value,
                 "expected `firmware` for `eeprom.initial` with a HEX firmware (its records at 0x810000), got "
                 "`elf`");
      }
      eeprom.initial = EepromConfig::Initial::kFirmware;
    } else {
      eeprom.initial = EepromConfig::Initial::kFile;
      eeprom.initial_file = Resolve(written, source_file);
      if (check_files) {
        try {
          ReadEepromFile(eeprom.initial_file, 4096, "atmega2560");
        } catch (const std::exception& e) {
          ctx.Fail(value,
                   "expected `erased`, `firmware` or an EEPROM file (raw 4096 bytes, or *.hex/*.eep) "
                   "relative to the scenario for `eeprom.initial`, got " +
                       Backticked(written) + " (" + e.what() + ")");
        }
      }
    }
  }
  if (map.Has("keep")) {
    const YAML::Node value = map.Get("keep");
    const std::string written = ReadString(ctx, value, "eeprom.keep");
    eeprom.keep_file = Resolve(written, source_file);
    std::error_code ec;
    // A scenario named by a bare file name: its directory is the current one.
    const std::filesystem::path dir =
        eeprom.keep_file.has_parent_path() ? eeprom.keep_file.parent_path() : std::filesystem::path(".");
    if (written.empty() || std::filesystem::is_directory(eeprom.keep_file, ec) ||
        !std::filesystem::is_directory(dir, ec)) {
      ctx.Fail(value, "expected a file in an existing directory, relative to the scenario, for `eeprom.keep`, got " +
                          Backticked(written));
    }
  }
}

}  // namespace cosim::detail
