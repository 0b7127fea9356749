// The serial logs: the first line whose text differs, with both cycle stamps.
#include "compare_test_dir.h"
#include "cosim/input_error.h"

namespace cosim::test {
namespace {

using SerialCompareTest = CompareDirTest;

constexpr const char* kLogHeader = "# cycle time_s dir text (fw>: sent by the firmware, >fw: sent to it)\n";

TEST_F(SerialCompareTest, ReadsTheLogFormat) {
  const auto log = ReadSerialLog(Write("a.serial.log", std::string(kLogHeader) + "16000 0.001000000 fw> # ready kp=30\n"
                                                                                 "32000 0.002000000 >fw st\n"
                                                                                 "48000 0.003000000 fw> \n"));
  ASSERT_EQ(log.size(), 3u);
  EXPECT_EQ(log[0].cycle, 16000u);
  EXPECT_EQ(log[0].direction, "fw>");
  EXPECT_EQ(log[0].text, "# ready kp=30");
  EXPECT_EQ(log[1].direction, ">fw");
  EXPECT_EQ(log[2].text, "");
  EXPECT_EQ(log[2].file_line, 4);
}

TEST_F(SerialCompareTest, FirstDifferingLineWithCycleStamps) {
  const auto a = ReadSerialLog(Write("a.log", std::string(kLogHeader) + "100 0.000006250 fw> hello\n"
                                                                        "200 0.000012500 fw> kp=30\n"));
  const auto b = ReadSerialLog(Write("b.log", std::string(kLogHeader) + "100 0.000006250 fw> hello\n"
                                                                        "260 0.000016250 fw> kp=27\n"));
  const ComparedQuantity q = CompareSerialLogs(a, b, {});
  EXPECT_TRUE(q.exceeded);
  ASSERT_TRUE(q.parted_at_s);
  EXPECT_DOUBLE_EQ(*q.parted_at_s, 0.0000125);
  EXPECT_EQ(
      q.summary,
      "line 2 differs: A cycle 200 (0.000013 s) fw> `kp=30`, B cycle 260 (0.000016 s) fw> `kp=27` (2 vs 2 lines)");
  CompareConfig ignore;
  ignore.serial_checked = false;
  const ComparedQuantity ignored = CompareSerialLogs(a, b, ignore);
  EXPECT_TRUE(ignored.differs);
  EXPECT_FALSE(ignored.exceeded);
}

TEST_F(SerialCompareTest, SameTextAtOtherCyclesIsReportedNotExceeded) {
  const auto a = ReadSerialLog(Write("a.log", "100 0.000006250 fw> hello\n200 0.000012500 fw> x\n"));
  const auto b = ReadSerialLog(Write("b.log", "100 0.000006250 fw> hello\n201 0.000012563 fw> x\n"));
  const ComparedQuantity q = CompareSerialLogs(a, b, {});
  EXPECT_TRUE(q.differs);
  EXPECT_FALSE(q.exceeded);
  EXPECT_NE(q.summary.find("same 2 lines; line 2 at another cycle: A cycle 200"), std::string::npos) << q.summary;
  EXPECT_EQ(CompareSerialLogs(a, a, {}).summary, "identical (2 lines)");
}

TEST_F(SerialCompareTest, AMissingLineDiffers) {
  const auto a = ReadSerialLog(Write("a.log", "100 0.000006250 fw> hello\n200 0.000012500 fw> bye\n"));
  const auto b = ReadSerialLog(Write("b.log", "100 0.000006250 fw> hello\n"));
  const ComparedQuantity q = CompareSerialLogs(a, b, {});
  EXPECT_TRUE(q.exceeded);
  EXPECT_NE(q.summary.find("B (no line 2)"), std::string::npos) << q.summary;
}

TEST_F(SerialCompareTest, AMalformedLineNamesItsFileAndLine) {
  const auto log = Write("bad.serial.log", std::string(kLogHeader) + "100 0.1 fw> ok\nnot a log line\n");
  try {
    ReadSerialLog(log);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              log.string() + ":3: expected `<cycle> <time_s> fw>|>fw <text>`, got `not a log line`");
  }
}

}  // namespace
}  // namespace cosim::test
