// A firmware variable read out of an SRAM image as the firmware holds it:
// little-endian (avr-gcc), sign- or zero-extended by its type, never past
// the image.
#include "cosim/firmware_variables.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>

#include "cosim/elf_symbols.h"
#include "cosim/input_error.h"
#include "fixture_path.h"

namespace cosim {
namespace {

TEST(FirmwareVariables, IntegersAreSignOrZeroExtendedByTheirType) {
  std::array<std::uint8_t, 16> sram{};
  sram[8] = 0xFE;  // -2 as i16, 65534 as u16
  sram[9] = 0xFF;
  const FirmwareVariable i16{"count", 8, VariableType::kI16};
  const FirmwareVariable u16{"count", 8, VariableType::kU16};
  const FirmwareVariable i8{"count", 8, VariableType::kI8};
  EXPECT_EQ(ReadFirmwareInteger(i16, sram.data(), sram.size()), -2);
  EXPECT_EQ(ReadFirmwareInteger(u16, sram.data(), sram.size()), 65534);
  EXPECT_EQ(ReadFirmwareInteger(i8, sram.data(), sram.size()), -2);
  EXPECT_EQ(ReadFirmwareVariable(i16, sram.data(), sram.size()), -2.0) << "the same value either way";
  EXPECT_EQ(FirmwareVariableBytes(i16), 2u);
  EXPECT_EQ(FirmwareVariableBytes(FirmwareVariable{"x", 0, VariableType::kI64}), 8u);
}

TEST(FirmwareVariables, AVariablePastTheImageReadsAsNothing) {
  std::array<std::uint8_t, 16> sram{};
  const FirmwareVariable i32{"tail", 14, VariableType::kI32};  // bytes 14..17 of 16
  EXPECT_EQ(ReadFirmwareInteger(i32, sram.data(), sram.size()), std::nullopt);
  EXPECT_EQ(ReadFirmwareVariable(i32, sram.data(), sram.size()), std::nullopt);
}

TEST(FirmwareVariables, AnIntegerBySymbolIsTypedByItsSizeAndCodeIsRefused) {
  const ElfSymbols symbols = ElfSymbols::Read(test::FixtureElf("enc_x4_static"));
  const FirmwareVariable ticks = ResolveIntegerVariable(symbols, "ticks");
  EXPECT_EQ(ticks.sram_address, symbols.Find("ticks")->address);
  EXPECT_EQ(FirmwareVariableBytes(ticks), symbols.Find("ticks")->size_bytes);
  EXPECT_THROW((void)ResolveIntegerVariable(symbols, "onEdge"), InputError);
  EXPECT_THROW((void)ResolveIntegerVariable(symbols, "no_such_variable"), InputError);
}

}  // namespace
}  // namespace cosim
