// The Avr wrapper: loading real firmware, the Arduino time base, and the
// one-line errors for files it must refuse.
#include "cosim/avr.h"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "cosim/uart_capture.h"
#include "fixture_path.h"

namespace cosim {
namespace {

constexpr std::uint32_t kFcpuHz = 16'000'000;

std::string LoadError(const std::filesystem::path& path) {
  try {
    Avr avr(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(Avr, HelloPrintsBannerAndMillisMatchesSimulatedTime) {
  Avr avr(test::FixtureElf("hello"));
  UartCapture uart(avr);
  constexpr int kSeconds = 5;
  avr.RunUntil(Cycles{std::uint64_t(kSeconds) * kFcpuHz + kFcpuHz / 10});
  ASSERT_EQ(avr.raw()->state != cpu_Crashed, true);
  const std::string text = uart.text();
  ASSERT_EQ(text.rfind("hello\r\n", 0), 0u) << text;

  // Each "millis N" line is stamped with the cycle its first byte left the
  // UART; millis() read just before must equal that time within one Arduino
  // tick (1.024 ms) plus the time to format and queue the line.
  const std::regex line_re("millis (\\d+)\r\n");
  std::size_t pos = 0;
  int lines = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), line_re); it != std::sregex_iterator(); ++it) {
    const long reported_ms = std::stol((*it)[1].str());
    pos = std::size_t(it->position());
    const double emitted_ms = ToSeconds(uart.bytes()[pos].cycle, kFcpuHz) * 1e3;
    EXPECT_LE(reported_ms, emitted_ms) << "line " << lines;
    EXPECT_GE(reported_ms, emitted_ms - 1.024 - 0.2) << "line " << lines;
    EXPECT_EQ(reported_ms / 1000, lines) << "one report per second";
    ++lines;
  }
  EXPECT_EQ(lines, kSeconds + 1);
  EXPECT_TRUE(avr.FidelityErrors().empty()) << avr.FidelityErrors().front();
}

TEST(Avr, LoadsIntelHexLikeElf) {
  Avr avr(test::FixtureHex("hello"));
  UartCapture uart(avr);
  avr.RunUntil(Cycles{kFcpuHz / 10});
  EXPECT_EQ(uart.text().rfind("hello\r\n", 0), 0u) << uart.text();
}

TEST(Avr, RunUntilStopsAtTheRequestedCycle) {
  Avr avr(test::FixtureElf("hello"));
  avr.RunUntil(Cycles{123'456});
  EXPECT_GE(avr.cycle().count, 123'456u);
  EXPECT_LT(avr.cycle().count, 123'456u + 5) << "at most one instruction late";
}

TEST(AvrErrors, MissingFileNamesTheFile) {
  EXPECT_EQ(LoadError("/nonexistent/firmware.elf"), "/nonexistent/firmware.elf: firmware file not found");
}

TEST(AvrErrors, HostExecutableIsNotAnAvrElf) {
  const auto self = std::filesystem::read_symlink("/proc/self/exe");
  const std::string error = LoadError(self);
  EXPECT_EQ(error.rfind(self.string() + ": ", 0), 0u) << error;
  EXPECT_NE(error.find("not an AVR ELF"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << "one line";
}

TEST(AvrErrors, TextFileIsNeitherElfNorHex) {
  const auto path = std::filesystem::temp_directory_path() / "cosim_avr_test_not_firmware.txt";
  std::ofstream(path) << "this is not firmware\n";
  EXPECT_EQ(LoadError(path), path.string() + ": neither an AVR ELF nor an Intel HEX file");
  std::filesystem::remove(path);
}

TEST(AvrErrors, ElfForAnotherMcuIsRefused) {
  const auto path = test::FixtureElf("hello").parent_path() / "fixture_hello_atmega328p.elf";
  EXPECT_EQ(LoadError(path),
            path.string() + ": ELF built for avr5 (e.g. atmega328p), not for atmega2560 (avr6 (atmega2560/2561))");
}

TEST(AvrErrors, CorruptHexIsRefused) {
  const auto path = std::filesystem::temp_directory_path() / "cosim_avr_test_corrupt.hex";
  std::ofstream(path) << ":100000000C9472000C9472000C9472000C947200FF\n";  // wrong checksum
  const std::string error = LoadError(path);
  EXPECT_EQ(error, path.string() + ":1: expected checksum 0xA8, got 0xFF `:100000000C9472000C94720...`");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace cosim
