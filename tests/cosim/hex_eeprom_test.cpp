// EEPROM data in Intel HEX files: a firmware HEX's records at 0x810000 (as
// avr-objcopy writes .eeprom) are kept apart from the flash, and an
// EEPROM-only file (.eep) is read with addresses from 0.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "cosim/input_error.h"
#include "cosim/intel_hex.h"
#include "hex_record.h"

namespace cosim {
namespace {

constexpr std::uint32_t kEepromBytes = 4096;

using test::HexRecord;
using test::kFlashBytes;
using test::kHexEof;
const std::string kToEeprom = HexRecord(0x04, 0, {0x00, 0x81});  // upper address 0x0081: 0x810000

std::string ErrorOf(const std::string& text, std::uint32_t eeprom_bytes) {
  try {
    ParseIntelHex(text, "f.hex", kFlashBytes, "atmega2560", eeprom_bytes);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(HexEeprom, RecordsAt0x810000AreTheEeprom) {
  const std::string text = HexRecord(0, 0x0000, {0x0C, 0x94}) + kToEeprom + HexRecord(0, 0x0010, {1, 2, 3}) +
                           HexRecord(0, 0x0013, {4}) + kHexEof;
  const HexImage image = ParseIntelHex(text, "f.hex", kFlashBytes, "atmega2560", kEepromBytes);
  ASSERT_EQ(image.segments.size(), 1u);
  EXPECT_EQ(image.segments[0].address, 0u);
  EXPECT_EQ(image.end(), 2u) << "the EEPROM is not part of the code's end";
  ASSERT_EQ(image.eeprom.size(), 1u);
  EXPECT_EQ(image.eeprom[0].address, 0x10u);
  EXPECT_EQ(image.eeprom[0].bytes, (std::vector<std::uint8_t>{1, 2, 3, 4}));
}

TEST(HexEeprom, WithoutRoomForEepromTheRecordsAreRefusedAsBefore) {
  const std::string text = HexRecord(0, 0, {0x0C}) + kToEeprom + HexRecord(0, 0, {1}) + kHexEof;
  EXPECT_EQ(ErrorOf(text, 0),
            "f.hex:3: expected data inside the 0x40000 bytes of atmega2560 flash, got 1 bytes at 0x810000..0x810000");
}

TEST(HexEeprom, PastTheEepromEndIsRefused) {
  const std::string text = HexRecord(0, 0, {0x0C}) + kToEeprom + HexRecord(0, 0x0FFF, {1, 2}) + kHexEof;
  EXPECT_EQ(ErrorOf(text, kEepromBytes),
            "f.hex:3: expected data inside the 0x40000 bytes of atmega2560 flash or the 0x1000 bytes of atmega2560 "
            "EEPROM at 0x810000, got 2 bytes at 0x810FFF..0x811000");
}

TEST(HexEeprom, EepOnlyFileAddressesFromZero) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "hex_eeprom_test.eep";
  std::ofstream(path) << HexRecord(0, 0x0FFE, {0xAB, 0xCD}) << kHexEof;
  const HexImage image = ReadEepromHex(path, kEepromBytes, "atmega2560");
  ASSERT_EQ(image.eeprom.size(), 1u);
  EXPECT_EQ(image.eeprom[0].address, 0x0FFEu);
  EXPECT_TRUE(image.segments.empty());
  std::ofstream(path) << HexRecord(0, 0x0FFF, {0xAB, 0xCD}) << kHexEof;
  try {
    ReadEepromHex(path, kEepromBytes, "atmega2560");
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":1: expected data inside the 0x1000 bytes of atmega2560 EEPROM at 0x0000"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace cosim
