// The strict Intel HEX reader: a good file gives exactly the flash simavr's
// own reader gave (and the ELF gives), and every malformed file is refused
// whole, before anything runs, with "<file>:<line>: ..." naming the value.
#include "cosim/intel_hex.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "cosim/avr.h"
#include "cosim/input_error.h"
#include "cosim/uart_capture.h"
#include "fixture_path.h"

extern "C" {
#include <simavr/sim_hex.h>
#include "hex_record.h"
}

namespace cosim {
namespace {

using test::HexRecord;
using test::kFlashBytes;
using test::kHexEof;

std::string ErrorOf(const std::string& text) {
  try {
    ParseIntelHex(text, "f.hex", kFlashBytes, "atmega2560");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string FileText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line + "\n");
  return lines;
}

TEST(IntelHex, RecordsBecomeContiguousSegments) {
  const std::string text = HexRecord(0, 0x0000, {1, 2, 3}) + HexRecord(0, 0x0003, {4}) + HexRecord(4, 0, {0x00, 0x01}) +
                           HexRecord(0, 0x0010, {9, 8}) + HexRecord(5, 0, {0, 0, 0, 0}) + kHexEof + "\n";
  const HexImage image = ParseIntelHex(text, "f.hex", kFlashBytes, "atmega2560");
  ASSERT_EQ(image.segments.size(), 2u);
  EXPECT_EQ(image.segments[0].address, 0u);
  EXPECT_EQ(image.segments[0].bytes, (std::vector<std::uint8_t>{1, 2, 3, 4}));
  EXPECT_EQ(image.segments[1].address, 0x10010u) << "type 04 sets the upper 16 address bits";
  EXPECT_EQ(image.segments[1].bytes, (std::vector<std::uint8_t>{9, 8}));
  EXPECT_EQ(image.end(), 0x10012u);
  // Type 02 (segment) addresses too, and CR LF line ends.
  const HexImage segmented =
      ParseIntelHex(":020000021000EC\r\n" + HexRecord(0, 0x0001, {7}) + kHexEof, "f.hex", kFlashBytes, "atmega2560");
  EXPECT_EQ(segmented.segments.at(0).address, 0x10001u);
}

TEST(IntelHex, GarbageRecord) {
  EXPECT_EQ(ErrorOf(HexRecord(0, 0, {1}) + "this is no record\n" + kHexEof),
            "f.hex:2: expected a record starting with `:`, got `this is no record`");
  EXPECT_EQ(ErrorOf(HexRecord(0, 0, {1}) + ":10000000ZZ\n" + kHexEof),
            "f.hex:2: expected hexadecimal digits, got `Z` at column 10");
  EXPECT_EQ(ErrorOf(HexRecord(0, 0, {1}) + "\n" + kHexEof),
            "f.hex:2: expected a record starting with `:`, got an empty line");
  EXPECT_EQ(ErrorOf(":0000000\n" + kHexEof),
            "f.hex:1: expected pairs of hexadecimal digits, got an odd count `:0000000`");
  EXPECT_EQ(ErrorOf(HexRecord(6, 0, {}) + kHexEof), "f.hex:1: expected a record type 00 to 05, got 0x06");
  EXPECT_EQ(ErrorOf(HexRecord(4, 0, {1}) + kHexEof),
            "f.hex:1: expected 2 data bytes in an extended linear address record, got 1");
}

TEST(IntelHex, ChecksumErrorOnALaterLine) {
  std::vector<std::string> lines = Lines(FileText(test::FixtureHex("hello")));
  ASSERT_GT(lines.size(), 10u);
  std::string& line = lines[6];                                       // line 7
  const std::size_t checksum_at = line.find_last_not_of("\r\n") - 1;  // avr-objcopy ends lines with CR LF
  const std::string good = line.substr(checksum_at, 2);
  const std::string bad = good == "00" ? "01" : "00";
  line.replace(checksum_at, 2, bad);
  std::string text;
  for (const auto& l : lines) text += l;
  const std::string shown = line.substr(0, 24) + "...";
  EXPECT_EQ(ErrorOf(text), "f.hex:7: expected checksum 0x" + good + ", got 0x" + bad + " `" + shown + "`");
}

TEST(IntelHex, HalfAFile) {
  const std::string text = FileText(test::FixtureHex("hello"));
  const std::size_t half = text.size() / 2;
  // Cut inside a line: that record is short of its length byte's data.
  const std::size_t line_start = text.rfind('\n', half) + 1;
  const std::string cut = text.substr(0, line_start + 21);  // `:` and 10 of a record's bytes
  const int line = 1 + int(std::count(cut.begin(), cut.end(), '\n'));
  const std::string error = ErrorOf(cut);
  EXPECT_EQ(
      error.rfind("f.hex:" + std::to_string(line) + ": expected 16 data bytes (the record's length byte), got 5 ", 0),
      0u)
      << error;
  // Cut at a line end: no end-of-file record.
  const std::string lines = text.substr(0, line_start);
  EXPECT_EQ(ErrorOf(lines), "f.hex:" + std::to_string(line) +
                                ": expected an end-of-file record (:00000001FF), got the end of the file: cut short?");
}

TEST(IntelHex, MissingOrMisplacedEndOfFile) {
  EXPECT_EQ(ErrorOf(HexRecord(0, 0, {1, 2})),
            "f.hex:2: expected an end-of-file record (:00000001FF), got the end of the file: cut short?");
  EXPECT_EQ(ErrorOf(HexRecord(0, 0, {1, 2}) + kHexEof + HexRecord(0, 0x10, {3})),
            "f.hex:3: expected nothing after the end-of-file record of line 2, got `:0100100003EC`");
  EXPECT_EQ(ErrorOf(kHexEof), "f.hex:1: expected data records before the end-of-file record, got none");
  EXPECT_EQ(ErrorOf(""), "f.hex:1: expected an end-of-file record (:00000001FF), got the end of the file: cut short?");
}

TEST(IntelHex, OverlappingRecords) {
  EXPECT_EQ(ErrorOf(HexRecord(0, 0x0100, {1, 2, 3, 4}) + HexRecord(0, 0x0200, {5}) + HexRecord(0, 0x0102, {6, 7, 8}) +
                    kHexEof),
            "f.hex:3: expected each flash byte written once, got 0x00102..0x00103 also written by line 1");
  EXPECT_EQ(ErrorOf(HexRecord(0, 0x0102, {6, 7, 8}) + HexRecord(0, 0x0100, {1, 2, 3}) + kHexEof),
            "f.hex:2: expected each flash byte written once, got 0x00102..0x00102 also written by line 1");
  EXPECT_EQ(ErrorOf(HexRecord(0, 0x0000, {1}) + HexRecord(4, 0, {0x00, 0x00}) + HexRecord(0, 0x0000, {1}) + kHexEof),
            "f.hex:3: expected each flash byte written once, got 0x00000..0x00000 also written by line 1");
}

TEST(IntelHex, OutsideFlashInHex) {
  EXPECT_EQ(ErrorOf(HexRecord(4, 0, {0x00, 0x04}) + HexRecord(0, 0x0010, {1, 2}) + kHexEof),
            "f.hex:2: expected data inside the 0x40000 bytes of atmega2560 flash, got 2 bytes at 0x40010..0x40011");
  EXPECT_EQ(ErrorOf(HexRecord(4, 0, {0x00, 0x03}) + HexRecord(0, 0xFFFF, {1, 2}) + kHexEof),
            "f.hex:2: expected a data record within its 64 KiB segment, got 2 bytes at offset 0xFFFF");
  // The EEPROM as avr-objcopy writes it (0x810000) is no flash either.
  EXPECT_EQ(ErrorOf(HexRecord(4, 0, {0x00, 0x81}) + HexRecord(0, 0x0000, {1}) + kHexEof),
            "f.hex:2: expected data inside the 0x40000 bytes of atmega2560 flash, got 1 bytes at 0x810000..0x810000");
}

// Before, simavr's reader loaded the fixture's HEX; ours must give the same bytes.
TEST(IntelHex, FixtureGivesWhatSimavrsReaderGave) {
  const auto path = test::FixtureHex("hello");
  const HexImage image = ReadIntelHex(path, kFlashBytes, "atmega2560");
  std::vector<std::uint8_t> ours(kFlashBytes, 0xFF), simavrs(kFlashBytes, 0xFF);
  for (const auto& s : image.segments) std::copy(s.bytes.begin(), s.bytes.end(), ours.begin() + s.address);
  ihex_chunk_p chunks = nullptr;
  const int count = read_ihex_chunks(path.c_str(), &chunks);
  ASSERT_GT(count, 0);
  for (int i = 0; i < count; ++i) std::memcpy(simavrs.data() + chunks[i].baseaddr, chunks[i].data, chunks[i].size);
  free_ihex_chunks(chunks);
  std::free(chunks);  // simavr's free_ihex_chunks frees each chunk's data, not the array
  EXPECT_TRUE(ours == simavrs);
  EXPECT_GT(image.end(), 1000u);
}

// The fixture's .hex runs exactly as its .elf: same flash, same UART bytes at the same cycles.
TEST(IntelHex, HexRunsLikeItsElf) {
  for (const char* fixture : {"hello", "micros_millis", "timer_modes"}) {
    Avr elf(test::FixtureElf(fixture));
    Avr hex(test::FixtureHex(fixture));
    ASSERT_EQ(std::memcmp(elf.raw()->flash, hex.raw()->flash, elf.raw()->flashend + 1), 0) << fixture;
    UartCapture elf_uart(elf), hex_uart(hex);
    const Cycles until{16'000'000 / 2};
    elf.RunUntil(until);
    hex.RunUntil(until);
    EXPECT_EQ(elf.raw()->pc, hex.raw()->pc) << fixture;
    EXPECT_EQ(elf.cycle().count, hex.cycle().count) << fixture;
    EXPECT_EQ(std::memcmp(elf.raw()->data, hex.raw()->data, elf.raw()->ramend + 1), 0) << fixture << ": SRAM";
    EXPECT_EQ(elf_uart.text(), hex_uart.text()) << fixture;
    ASSERT_EQ(elf_uart.bytes().size(), hex_uart.bytes().size());
    if (std::string(fixture) == "hello") {
      EXPECT_GT(elf_uart.bytes().size(), 5u) << "it prints its banner";
    }
    for (std::size_t i = 0; i < elf_uart.bytes().size(); ++i) {
      EXPECT_EQ(elf_uart.bytes()[i].cycle.count, hex_uart.bytes()[i].cycle.count) << fixture << " byte " << i;
    }
  }
}

// The Avr refuses a corrupt file whole: nothing is loaded, so nothing runs.
TEST(IntelHex, AvrRefusesACorruptFileWithItsLine) {
  const auto path = std::filesystem::temp_directory_path() / "cosim_hex_loader_test.hex";
  std::ofstream(path) << HexRecord(0, 0, {0x0C, 0x94}) << ":02000200FFFFFF\n" << kHexEof;
  try {
    Avr avr(path);
    FAIL() << "a corrupt HEX loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ":2: expected checksum 0xFE, got 0xFF `:02000200FFFFFF`");
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace cosim
