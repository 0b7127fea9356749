// Sections the link places far from .text (a bootloader's code, a table
// above 64 KiB) are loaded from an ELF where the link put them, as
// avr-objcopy puts them in a HEX: the ELF runs as its HEX does (found by a
// stranger's firmware, whose ELF lost them and crashed at its EICALL).
#include <gtest/gtest.h>

#include "cosim/elf_image.h"
#include "cosim/engine.h"
#include "engine_test_util.h"
#include "fixture_path.h"

namespace cosim {
namespace {

constexpr std::uint16_t kPortB = 0x25, kPortC = 0x28;  // data addresses

struct Ports {
  Outcome outcome{};
  std::uint8_t portb = 0, portc = 0;
};

Ports RunFarSections(const std::filesystem::path& firmware) {
  Engine engine(test::FirmwareScenario(firmware, 0.01));
  Ports p;
  p.outcome = engine.Run().outcome;
  p.portb = engine.avr().raw()->data[kPortB];
  p.portc = engine.avr().raw()->data[kPortC];
  return p;
}

TEST(FarSections, AnElfRunsItsFarTableAndFunctionAsItsHexDoes) {
  for (const auto& firmware : {test::FixtureElf("far_sections"), test::FixtureHex("far_sections")}) {
    SCOPED_TRACE(firmware.string());
    const Ports p = RunFarSections(firmware);
    EXPECT_EQ(p.outcome, Outcome::kCompleted);
    EXPECT_EQ(p.portb, 0x5A) << "ELPM read the table at 0x10100";
    EXPECT_EQ(p.portc, 0xA5) << "EICALL ran the function at 0x20100";
  }
}

TEST(FarSections, TheImageHoldsEachSectionAtItsAddressAndTheCodeEndCoversTheFarCode) {
  const ElfImage image = ReadElfImage(test::FixtureElf("far_sections"), {256 * 1024, 4096, 3});
  ASSERT_GE(image.flash.size(), 0x20104u);
  EXPECT_EQ(image.flash_base, 0u);
  EXPECT_EQ(image.flash[0x10100], 0x5A);
  EXPECT_EQ(image.flash[0x100ff], 0xFF) << "the gap is erased flash";
  EXPECT_EQ(image.flash[0x20102] | (image.flash[0x20103] << 8), 0x9508) << "the far function's RET";
  EXPECT_EQ(image.code_end_byte, 0x20104u);
  EXPECT_LT(image.flash_bytes_used, 0x400u) << "the gaps are not counted as used flash";
}

}  // namespace
}  // namespace cosim
