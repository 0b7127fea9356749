// The recording files: complete-or-absent, exact numbers, a VCD GTKWave reads.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "cosim/atomic_file.h"
#include "cosim/csv_recorder.h"
#include "cosim/serial_log.h"
#include "cosim/vcd_writer.h"

namespace cosim {
namespace {

std::string ReadFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::filesystem::path RecorderDir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("cosim_recorder_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(AtomicFile, AppearsOnlyWhenCommitted) {
  const auto dir = RecorderDir("atomic");
  const auto path = dir / "out.csv";
  {
    AtomicFile file(path);
    file.Write("abc", 3);
    EXPECT_FALSE(std::filesystem::exists(path));
    file.Commit();
  }
  EXPECT_EQ(ReadFile(path), "abc");
  {
    AtomicFile abandoned(dir / "gone.csv");
    abandoned.Write("x", 1);
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "gone.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "gone.csv.partial")) << "an interrupted run leaves nothing behind";
}

TEST(CsvRecorder, HeaderAndExactNumbers) {
  const auto dir = RecorderDir("csv");
  CsvRecorder csv(dir / "run.csv", {"fw_encoder_count"});
  Sample s;
  s[kColTime_s] = 0.001;
  s[kColTheta_deg] = 0.1 + 0.2;  // not 0.3: the file must say so
  s[kColDutyNow] = -1.0;
  s[kColEncoderCountSent] = -1200.0;
  s.firmware[0] = -1199.0;
  s.firmware_count = 1;
  csv.Add(s);
  csv.Commit();
  std::istringstream lines(ReadFile(dir / "run.csv"));
  std::string header, row;
  std::getline(lines, header);
  std::getline(lines, row);
  EXPECT_EQ(header.rfind("time_s,cart_position_m,cart_velocity_m_per_s,theta_deg,", 0), 0u) << header;
  EXPECT_NE(header.find(",held,fw_encoder_count"), std::string::npos) << header;
  EXPECT_EQ(row.rfind("0.001,0,0,0.30000000000000004,", 0), 0u) << row;
  EXPECT_NE(row.find(",-1,-1200,"), std::string::npos) << row;
  EXPECT_EQ(row.substr(row.rfind(',') + 1), "-1199");
  // Column count matches the header.
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), std::count(row.begin(), row.end(), ','));
}

TEST(VcdWriter, CyclesInPicosecondsAndChangesOnly) {
  const auto dir = RecorderDir("vcd");
  {
    VcdWriter vcd(dir / "run.vcd", 16'000'000);
    const int a = vcd.AddWire("encoder_a");
    const int tx = vcd.AddWire("uart0_tx_byte", 8);
    vcd.Begin(Cycles{0}, {0, 0});
    vcd.Change(Cycles{1}, a, 1);
    vcd.Change(Cycles{1}, a, 1);  // no change: not written
    vcd.Change(Cycles{16'000'000}, tx, 'h');
    vcd.Commit(Cycles{32'000'000});
  }
  const std::string text = ReadFile(dir / "run.vcd");
  EXPECT_NE(text.find("$timescale 1 ps $end"), std::string::npos);
  EXPECT_NE(text.find("$var wire 1 ! encoder_a $end"), std::string::npos);
  EXPECT_NE(text.find("$var wire 8 \" uart0_tx_byte [7:0] $end"), std::string::npos);
  EXPECT_NE(text.find("#62500\n1!\n"), std::string::npos) << "one cycle at 16 MHz is 62500 ps";
  EXPECT_EQ(text.find("1!\n1!"), std::string::npos);
  EXPECT_NE(text.find("#1000000000000\nb1101000 \"\n"), std::string::npos) << "1 s later, 'h'";
  EXPECT_NE(text.find("#2000000000000\n"), std::string::npos);
}

TEST(SerialLog, LinesInCycleOrderWithBothDirections) {
  const auto dir = RecorderDir("serial");
  std::vector<SerialByte> out, in;
  std::uint64_t c = 100;
  for (char ch : std::string("ok\r\nT,1\r\n")) out.push_back({Cycles{c += 10}, std::uint8_t(ch)});
  c = 125;
  for (char ch : std::string("sp 20\n")) in.push_back({Cycles{c++}, std::uint8_t(ch)});
  WriteSerialLog(dir / "run.serial.log", out, in, 16'000'000);
  EXPECT_EQ(ReadFile(dir / "run.serial.log"),
            "# cycle time_s dir text (fw>: sent by the firmware, >fw: sent to it)\n"
            "110 0.000006875 fw> ok\n"
            "125 0.000007813 >fw sp 20\n"
            "150 0.000009375 fw> T,1\n");
}

// Written as the bytes come (flushed at each "yield"), the log is the file
// written at once from all of them: ties to the input, a line held back
// while a line of the other direction that started earlier is still open.
TEST(SerialLog, WrittenAsTheRunGoesIsTheSameFile) {
  const auto dir = RecorderDir("serial_stream");
  std::vector<SerialByte> out, in;
  std::uint64_t c = 0;
  for (int line = 0; line < 300; ++line) {
    for (char ch : "fw line " + std::to_string(line) + "\r\n") out.push_back({Cycles{c += 7}, std::uint8_t(ch)});
    if (line % 7 == 0) {
      std::uint64_t d = c - 40;  // starts inside the firmware's line, ends after it
      for (char ch : "cmd " + std::to_string(line) + "\n") in.push_back({Cycles{d += 9}, std::uint8_t(ch)});
    }
  }
  out.push_back({Cycles{c + 5}, std::uint8_t('x')});  // an unterminated last line
  WriteSerialLog(dir / "whole.serial.log", out, in, 16'000'000);

  SerialLogWriter log(dir / "stream.serial.log", 16'000'000);
  std::size_t i = 0, j = 0;
  for (std::uint64_t now = 0; i < out.size() || j < in.size(); now += 50) {
    for (; i < out.size() && out[i].cycle.count < now; ++i) log.FromFirmware(out[i]);
    for (; j < in.size() && in[j].cycle.count < now; ++j) log.ToFirmware(in[j]);
    log.Flush(Cycles{now > 50 ? now - 50 : 0});
  }
  log.Commit();
  const std::string whole = ReadFile(dir / "whole.serial.log");
  EXPECT_GT(whole.size(), 5000u);
  EXPECT_EQ(ReadFile(dir / "stream.serial.log"), whole);
}

// A rename that fails (the name is a directory) leaves no partial file.
TEST(AtomicFile, FailedRenameLeavesNoPartial) {
  const auto dir = RecorderDir("atomic_rename");
  std::filesystem::create_directories(dir / "report.xml");
  AtomicFile file(dir / "report.xml");
  file.Write("abc", 3);
  EXPECT_THROW(file.Commit(), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir / "report.xml.partial"));
}

}  // namespace
}  // namespace cosim
