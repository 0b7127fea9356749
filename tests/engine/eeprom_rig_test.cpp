// The EEPROM as part of the rig (eeprom_image.h): erased unless asked, the
// firmware file's EEPROM data (ELF .eeprom, HEX records at 0x810000) only
// with `initial: firmware`, and `keep` carrying it from one run to the next.
// The eeprom_boots fixture counts its boots in EEPROM (its .eeprom starts
// the count at 40) and prints "boots <n>".
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "cosim/elf_image.h"
#include "cosim/engine.h"
#include "cosim/input_error.h"
#include "engine_test_util.h"
#include "fixture_path.h"
#include "hex_record.h"

namespace cosim {
namespace {

namespace fs = std::filesystem;

std::string BootLine(const fs::path& firmware, const EepromConfig& eeprom) {
  Scenario s = test::FirmwareScenario(firmware, 0.05);
  s.eeprom = eeprom;
  Engine engine(s);
  const RunResult r = engine.Run();
  EXPECT_EQ(r.outcome, Outcome::kCompleted) << r.detail;
  const std::string text = SerialText(r.serial_from_firmware);
  const auto at = text.find("boots ");
  return at == std::string::npos ? "(no boot line in `" + text + "`)" : text.substr(at, text.find('\r', at) - at);
}

fs::path EepromDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("cosim_eeprom_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The fixture's HEX (built without .eeprom, like the IDE's) with its
// .eeprom added back at 0x810000 as avr-objcopy writes it, count set to `boots`.
fs::path HexWithEeprom(const fs::path& dir, std::uint8_t boots) {
  ElfImage elf = ReadElfImage(test::FixtureElf("eeprom_boots"), {256 * 1024, 4096, 3});
  const std::array<std::uint8_t, 2> forty{40, 0};
  auto cell = std::search(elf.eeprom.begin(), elf.eeprom.end(), forty.begin(), forty.end());
  EXPECT_NE(cell, elf.eeprom.end()) << "the fixture's .eeprom holds 40";
  *cell = boots;
  std::ifstream in(test::FixtureHex("eeprom_boots"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text = text.substr(0, text.find(":00000001FF"));
  text += test::HexRecord(0x04, 0, {0x00, 0x81});
  text += test::HexRecord(0x00, 0, elf.eeprom);
  text += ":00000001FF\n";
  const fs::path hex = dir / "with_eeprom.hex";
  std::ofstream(hex) << text;
  return hex;
}

TEST(EepromRig, StartsErasedEvenWhenTheElfHasAnEepromSection) {
  EXPECT_EQ(BootLine(test::FixtureElf("eeprom_boots"), {}), "boots 1");
}

TEST(EepromRig, InitialFirmwareLoadsTheElfEepromSection) {
  EXPECT_EQ(BootLine(test::FixtureElf("eeprom_boots"), {EepromConfig::Initial::kFirmware, {}, {}}), "boots 41");
}

TEST(EepromRig, KeepCarriesTheContentsToTheNextRun) {
  const fs::path dir = EepromDir("keep");
  const fs::path kept = dir / "board.eeprom";
  EXPECT_EQ(BootLine(test::FixtureElf("eeprom_boots"), {EepromConfig::Initial::kErased, {}, kept}), "boots 1");
  ASSERT_TRUE(fs::exists(kept));
  EXPECT_EQ(fs::file_size(kept), 4096u);
  EXPECT_FALSE(fs::exists(dir / "board.eeprom.partial"));
  std::ifstream in(kept, std::ios::binary);
  std::vector<std::uint8_t> image((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(std::count_if(image.begin(), image.end(), [](std::uint8_t b) { return b != 0xFF; }), 2)
      << "erased but for the count, 1 as a little-endian word";
  // The next run starts from what the first left, and keeps to the same file.
  EXPECT_EQ(BootLine(test::FixtureElf("eeprom_boots"), {EepromConfig::Initial::kFile, kept, kept}), "boots 2");
  EXPECT_EQ(BootLine(test::FixtureElf("eeprom_boots"), {EepromConfig::Initial::kFile, kept, kept}), "boots 3");
  fs::remove_all(dir);
}

TEST(EepromRig, HexEepromRecordsLoadOnlyWithInitialFirmware) {
  const fs::path dir = EepromDir("hex");
  const fs::path hex = HexWithEeprom(dir, 7);
  EXPECT_EQ(BootLine(hex, {}), "boots 1") << "an IDE upload never writes the EEPROM";
  EXPECT_EQ(BootLine(hex, {EepromConfig::Initial::kFirmware, {}, {}}), "boots 8");
  fs::remove_all(dir);
}

TEST(EepromRig, InitialHexFileStartsFromItsBytes) {
  const fs::path dir = EepromDir("eep");
  // An .eep as the IDE exports it: EEPROM addresses from 0.
  ElfImage elf = ReadElfImage(test::FixtureElf("eeprom_boots"), {256 * 1024, 4096, 3});
  std::replace(elf.eeprom.begin(), elf.eeprom.end(), std::uint8_t(40), std::uint8_t(99));
  const fs::path eep = dir / "preset.eep";
  std::ofstream(eep) << test::HexRecord(0x00, 0, elf.eeprom) << test::kHexEof;
  EXPECT_EQ(BootLine(test::FixtureElf("eeprom_boots"), {EepromConfig::Initial::kFile, eep, {}}), "boots 100");
  fs::remove_all(dir);
}

TEST(EepromRig, InitialFirmwareWithoutEepromDataIsAnInputError) {
  Scenario s = test::FirmwareScenario(test::FixtureElf("hello"), 0.01);
  s.eeprom.initial = EepromConfig::Initial::kFirmware;
  try {
    Engine engine(s);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has no EEPROM data"), std::string::npos) << e.what();
  }
}

TEST(EepromRig, RawImageOfTheWrongSizeIsAnInputError) {
  const fs::path dir = EepromDir("size");
  const fs::path raw = dir / "short.bin";
  std::ofstream(raw) << "abc";
  Scenario s = test::FirmwareScenario(test::FixtureElf("eeprom_boots"), 0.01);
  s.eeprom = {EepromConfig::Initial::kFile, raw, {}};
  try {
    Engine engine(s);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected a raw EEPROM image of 4096 bytes"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("got 3 bytes"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace cosim
