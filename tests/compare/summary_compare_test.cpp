// Outcome, metrics, expectation verdicts and sizes from two JSON summaries.
#include "compare_test_dir.h"
#include "cosim/input_error.h"

namespace cosim::test {
namespace {

using SummaryCompareTest = CompareDirTest;

TEST_F(SummaryCompareTest, ReadsARunSummary) {
  const RunSummary s = ReadRunSummary(Write(
      "s.json", Summary("completed", "\"peak_angle_deg\": 3.5, \"settling_time_s\": null",
                        "{\"name\": \"up\", \"passed\": true, \"measured\": 0.5, \"unit\": \"deg\", \"message\": \"\", "
                        "\"line\": 12}",
                        "out/s.csv", "{\"flash_bytes\": 9000, \"ram_bytes\": 700}")));
  EXPECT_EQ(s.outcome, "completed");
  ASSERT_EQ(s.metrics.size(), 2u);
  EXPECT_EQ(s.metrics[0].first, "peak_angle_deg");
  EXPECT_EQ(s.metrics[0].second, 3.5);
  EXPECT_FALSE(s.metrics[1].second.has_value());
  ASSERT_EQ(s.expectations.size(), 1u);
  EXPECT_EQ(s.expectations[0].line, 12);
  EXPECT_EQ(s.csv_file_name, "s.csv");
  ASSERT_TRUE(s.firmware_size);
  EXPECT_EQ(s.firmware_size->ram_bytes, 700u);
}

TEST_F(SummaryCompareTest, OutcomeMetricAndVerdictChanges) {
  const std::string up_pass = "{\"name\": \"up\", \"passed\": true, \"measured\": 0.5, \"line\": 3}";
  const std::string up_fail = "{\"name\": \"up\", \"passed\": false, \"measured\": 1.5, \"line\": 3}";
  const RunSummary a = ReadRunSummary(Write(
      "a.json", Summary("completed", "\"peak_angle_deg\": 4.0, \"overshoot\": 10, \"time_to_fall_s\": null", up_pass)));
  const RunSummary b = ReadRunSummary(Write(
      "b.json", Summary("crashed", "\"peak_angle_deg\": 4.02, \"overshoot\": 12, \"time_to_fall_s\": 1.5", up_fail)));
  const auto qs = CompareSummaries(a, b, {});
  EXPECT_TRUE(Find(qs, "outcome")->exceeded);
  EXPECT_EQ(Find(qs, "outcome")->summary, "completed (exit 0) -> crashed (exit 3): ran for 1 s");
  // 0.5 % within the default 1 %; 20 % beyond; never -> 1.5 s always.
  EXPECT_TRUE(Find(qs, "peak_angle_deg")->differs);
  EXPECT_FALSE(Find(qs, "peak_angle_deg")->exceeded);
  EXPECT_EQ(Find(qs, "peak_angle_deg")->summary, "4 deg -> 4.02 deg (+0.5 %, within 1 %)");
  EXPECT_TRUE(Find(qs, "overshoot")->exceeded);
  EXPECT_EQ(Find(qs, "time_to_fall_s")->summary, "never -> 1.5 s");
  EXPECT_TRUE(Find(qs, "time_to_fall_s")->exceeded);
  EXPECT_TRUE(Find(qs, "up")->exceeded);
  EXPECT_EQ(Find(qs, "up")->summary, "passed -> failed (measured 0.5 -> 1.5)");
  CompareConfig loose;
  loose.metric_relative = 0.25;
  EXPECT_FALSE(Find(CompareSummaries(a, b, loose), "overshoot")->exceeded);
}

TEST_F(SummaryCompareTest, SizesAreReportedNeverExceeded) {
  const RunSummary a =
      ReadRunSummary(Write("a.json", Summary("completed", "", "", "", "{\"flash_bytes\": 9000, \"ram_bytes\": 700}")));
  const RunSummary b =
      ReadRunSummary(Write("b.json", Summary("completed", "", "", "", "{\"flash_bytes\": 9016, \"ram_bytes\": null}")));
  const auto qs = CompareSummaries(a, b, {});
  ASSERT_NE(Find(qs, "flash"), nullptr);
  EXPECT_EQ(Find(qs, "flash")->summary, "9000 bytes -> 9016 bytes (+16)");
  EXPECT_FALSE(Find(qs, "flash")->exceeded);
  EXPECT_EQ(Find(qs, "ram")->summary, "700 bytes -> unknown (HEX)");
  EXPECT_FALSE(Find(qs, "outcome")->differs);
}

TEST_F(SummaryCompareTest, ASweepOrBrokenSummaryIsAnInputError) {
  const auto sweep = Write("sweep.json", "{\"scenario\": \"s\", \"runs\": [{}, {}]}");
  try {
    ReadRunSummary(sweep);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), sweep.string() + ":1: expected the summary of one run, got 2 runs (a sweep)");
  }
  const auto truncated = Write("t.json", "{\"scenario\": \"s\",\n \"runs\": [");
  EXPECT_THROW(ReadRunSummary(truncated), InputError);
  const auto no_outcome = Write("n.json", "{\"scenario\": \"s\",\n \"runs\": [\n {\"label\": \"\"}]}");
  try {
    ReadRunSummary(no_outcome);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), no_outcome.string() + ":3: expected `outcome` (an outcome), got none");
  }
}

}  // namespace
}  // namespace cosim::test
