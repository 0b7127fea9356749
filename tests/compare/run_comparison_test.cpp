// Whole run directories: finding the files, the divergence, and the reports
// (one JUnit testcase per compared quantity).
#include "compare_test_dir.h"
#include "cosim/comparison_report.h"
#include "cosim/input_error.h"

namespace cosim::test {
namespace {

using RunComparisonTest = CompareDirTest;

class TwoRunsTest : public CompareDirTest {
 protected:
  void WriteRun(const std::string& dir, const std::string& theta_late, const std::string& last_line) {
    Write(dir + "/s.json", Summary("completed", "\"peak_angle_deg\": 2", "", "anywhere/s.csv"));
    Write(dir + "/s.csv", "time_s,theta_deg\n0,0\n0.001,0\n0.002," + theta_late + "\n");
    Write(dir + "/s.serial.log", "100 0.000006250 fw> ready\n40000 0.002500000 fw> " + last_line + "\n");
  }
};

TEST_F(TwoRunsTest, IdenticalRunsReportNoDifference) {
  WriteRun("a", "1", "ok");
  WriteRun("b", "1", "ok");
  const RunComparison c = CompareRuns(dir_ / "a", dir_ / "b", {});
  EXPECT_FALSE(c.exceeded());
  EXPECT_FALSE(c.divergence_s);
  for (const auto& q : c.quantities) EXPECT_FALSE(q.differs) << q.name << ": " << q.summary;
  EXPECT_NE(ComparisonText(c).find("compared        5 quantities: 0 differ, 0 beyond tolerance"), std::string::npos)
      << ComparisonText(c);
}

TEST_F(TwoRunsTest, TheDivergenceIsTheEarliestPartingAndEachQuantityIsATestcase) {
  WriteRun("a", "1", "ok");
  WriteRun("b", "3", "ERR");
  const RunComparison c = CompareRuns(dir_ / "a", dir_ / "b", {});
  EXPECT_TRUE(c.exceeded());
  ASSERT_TRUE(c.divergence_s);
  EXPECT_DOUBLE_EQ(*c.divergence_s, 0.002);  // theta at 2 ms, before the serial line at 2.5 ms
  EXPECT_EQ(c.divergence_in, "theta_deg");
  EXPECT_EQ(c.signal_divergence_s, c.divergence_s);
  const std::string junit = ComparisonJUnit(c);
  EXPECT_NE(junit.find("tests=\"5\" failures=\"2\""), std::string::npos) << junit;
  EXPECT_NE(junit.find("<testcase classname=\"compare[s vs s].signal\" name=\"theta_deg\">\n      <failure"),
            std::string::npos)
      << junit;
  EXPECT_NE(junit.find("<property name=\"divergence_s\" value=\"0.002000\"/>"), std::string::npos);
  const std::string json = ComparisonJson(c);
  EXPECT_NE(json.find("\"divergence_s\": 0.002,"), std::string::npos) << json;
  EXPECT_EQ(json, ComparisonJson(CompareRuns(dir_ / "a", dir_ / "b", {})));  // deterministic
  WriteComparisonReports(c, dir_ / "out" / "s.compare.json", dir_ / "out" / "s.compare.junit.xml");
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / "s.compare.junit.xml"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out" / "s.compare.json.partial"));
}

TEST_F(TwoRunsTest, ABannerThatDiffersFirstDoesNotHideWhenTheSignalsPart) {
  WriteRun("a", "1", "ok");
  WriteRun("b", "3", "ok");
  Write("b/s.serial.log", "100 0.000006250 fw> ready kp=27\n40000 0.002500000 fw> ok\n");
  const RunComparison c = CompareRuns(dir_ / "a", dir_ / "b", {});
  EXPECT_DOUBLE_EQ(*c.divergence_s, 0.00000625);
  EXPECT_EQ(c.divergence_in, "serial log");
  ASSERT_TRUE(c.signal_divergence_s);
  EXPECT_DOUBLE_EQ(*c.signal_divergence_s, 0.002);
  EXPECT_NE(ComparisonText(c).find("divergence      at t = 0.000 s (serial log); the recorded signals at t = 0.002 s "
                                   "(theta_deg)"),
            std::string::npos)
      << ComparisonText(c);
}

TEST_F(TwoRunsTest, ASizeOnlyOneSummaryHasIsANoteNotAQuantity) {
  WriteRun("a", "1", "ok");
  WriteRun("b", "1", "ok");
  Write("b/s.json",
        Summary("completed", "\"peak_angle_deg\": 2", "", "s.csv", "{\"flash_bytes\": 9000, \"ram_bytes\": 700}"));
  const RunComparison c = CompareRuns(dir_ / "a", dir_ / "b", {});
  EXPECT_FALSE(c.exceeded());
  EXPECT_EQ(Find(c.quantities, "flash"), nullptr);
  ASSERT_EQ(c.notes.size(), 1u);
  EXPECT_EQ(c.notes[0],
            "no firmware size in A's summary (a model run, or written by an older cosim): flash/RAM not compared");
}

TEST_F(RunComparisonTest, AMissingOrAmbiguousDirectoryIsAnInputError) {
  try {
    LocateRunOutputs(dir_ / "nowhere");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir_ / "nowhere").string() + ": expected a run's output directory, got nothing at this path");
  }
  Write("two/x.json", Summary("completed", ""));
  Write("two/y.json", Summary("completed", ""));
  Write("two/x.profile.json", "{}");
  try {
    LocateRunOutputs(dir_ / "two");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir_ / "two").string() + ": expected one run summary, got 2 (x.json, y.json)");
  }
  Write("nocsv/s.json", Summary("completed", "", "", "s.csv"));
  EXPECT_THROW(LocateRunOutputs(dir_ / "nocsv"), InputError);
}

}  // namespace
}  // namespace cosim::test
