// The flash and RAM a run report records for `cosim compare`: the ELF's
// .text + .data and .data + .bss + .noinit, as avr-size counts them (the
// numbers add_avr_firmware prints after each link).
#include <gtest/gtest.h>

#include <cstdio>
#include <regex>
#include <string>

#include "cosim/elf_image.h"
#include "fixture_path.h"

namespace cosim::test {
namespace {

// avr-size -A: one "<section> <size> <addr>" line per section.
std::uint64_t SectionSize(const std::string& table, const std::string& section) {
  std::smatch m;
  const std::regex line("\\n\\" + section + "[ \\t]+([0-9]+)");
  return std::regex_search(table, m, line) ? std::stoull(m[1]) : 0;
}

TEST(FirmwareSize, FlashAndRamAsAvrSizeCountsThem) {
  for (const char* fixture : {"hello", "encoder_counter"}) {
    const auto elf = FixtureElf(fixture);
    std::string table;
    FILE* pipe = ::popen((std::string(COSIM_TEST_AVR_SIZE) + " -A '" + elf.string() + "'").c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    char buffer[256];
    while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) table += buffer;
    ASSERT_EQ(::pclose(pipe), 0) << table;
    const std::uint64_t text = SectionSize(table, ".text"), data = SectionSize(table, ".data");
    const std::uint64_t bss = SectionSize(table, ".bss"), noinit = SectionSize(table, ".noinit");
    ASSERT_GT(text, 0u) << table;
    const ElfImage image = ReadElfImage(elf, {256 * 1024, 4096, 3});
    EXPECT_EQ(image.flash.size(), text + data) << fixture;
    EXPECT_EQ(image.ram_bytes, data + bss + noinit) << fixture;
  }
}

}  // namespace
}  // namespace cosim::test
