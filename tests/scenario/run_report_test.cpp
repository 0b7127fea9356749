// The CI contract of a run: JUnit names each expectation (a failure by name,
// with file:line), the JSON carries the metrics, both without wall-clock
// times, and the exit code ranks a broken run over a failed expectation.
#include "cosim/run_report.h"

#include <gtest/gtest.h>

#include "cosim/build_version.h"
#include "cosim/utf8.h"

#include <regex>

namespace cosim {
namespace {

RunReport Report(std::vector<ExpectationResult> results, Outcome outcome = Outcome::kCompleted) {
  RunReport r;
  r.scenario_name = "step";
  r.scenario_file = "scenarios/step.yaml";
  r.outcome = outcome;
  r.wall_s = 12.345;
  r.results = std::move(results);
  r.metrics = {{"overshoot_percent", 8.65}, {"settling_time_s", std::numeric_limits<double>::infinity()}};
  r.exit_code = IsFirmwareFault(outcome) ? 3 : 0;
  for (const auto& e : r.results) {
    if (!e.passed && r.exit_code == 0) r.exit_code = 1;
  }
  return r;
}

ExpectationResult Result(std::string name, bool passed, std::string message, int line) {
  ExpectationResult e;
  e.name = std::move(name);
  e.passed = passed;
  e.message = std::move(message);
  e.source_line = line;
  return e;
}

TEST(RunReportTest, JUnitNamesTheFailedExpectation) {
  RunSet set{"step",
             "scenarios/step.yaml",
             {Report({Result("stays up", true, "outcome completed", 10),
                      Result("overshoot < 1 %", false, "overshoot 8.65 %, expected < 1 %", 11)})},
             {},
             std::nullopt};
  const std::string xml = JUnitXml(set);
  EXPECT_NE(xml.find("<testsuites name=\"cosim\" tests=\"2\" failures=\"1\" errors=\"0\">"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<testcase classname=\"step\" name=\"stays up\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<failure message=\"overshoot &lt; 1 %: overshoot 8.65 %, expected &lt; 1 %\">"
                     "scenarios/step.yaml:11: overshoot &lt; 1 %: overshoot 8.65 %, expected &lt; 1 %</failure>"),
            std::string::npos)
      << xml;
  EXPECT_EQ(xml.find("12.345"), std::string::npos) << "wall time makes the file differ between runs";
  EXPECT_EQ(CombinedExitCode(set), 1);
}

TEST(RunReportTest, ABrokenRunIsAnErrorAndExit3) {
  RunSet set{"step",
             "scenarios/step.yaml",
             {Report({Result("stays up", false, "outcome crashed", 10)}, Outcome::kCrashed)},
             {},
             std::nullopt};
  set.runs[0].outcome_detail = "PC outside the code";
  const std::string xml = JUnitXml(set);
  EXPECT_NE(xml.find("<testcase classname=\"step\" name=\"run\">\n      <error type=\"crashed\" message=\"PC outside "
                     "the code\"/>"),
            std::string::npos)
      << xml;
  EXPECT_EQ(CombinedExitCode(set), 3);
}

TEST(RunReportTest, SweepTrendsAreTheirOwnSuite) {
  RunSet set{"sweep", "s.yaml", {Report({}), Report({})}, {Result("grows", false, "not increasing", 4)}, std::nullopt};
  set.runs[0].label = "setpoint_m=0.1";
  set.runs[1].label = "setpoint_m=0.2";
  const std::string xml = JUnitXml(set);
  EXPECT_NE(xml.find("<testsuite name=\"step[setpoint_m=0.2]\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<testsuite name=\"sweep[sweep]\" tests=\"1\" failures=\"1\""), std::string::npos) << xml;
  EXPECT_EQ(CombinedExitCode(set), 1);
}

TEST(RunReportTest, JsonHasTheMetricsAndNeverIsNull) {
  RunSet set{"step", "scenarios/step.yaml", {Report({Result("stays up", true, "ok", 10)})}, {}, std::nullopt};
  const std::string json = JsonSummary(set);
  EXPECT_NE(json.find("\"overshoot_percent\": 8.65"), std::string::npos) << json;
  EXPECT_NE(json.find("\"settling_time_s\": null"), std::string::npos) << json;
  EXPECT_NE(json.find("\"exit_code\": 0"), std::string::npos) << json;
  EXPECT_EQ(json.find("wall"), std::string::npos) << json;
}

// Scenario text is checked to be UTF-8; what the firmware sent (a serial line
// in a message) is not the user's to fix, so the reports replace what is no
// UTF-8 and stay valid JSON and XML.
TEST(RunReportTest, ReportsAreUtf8WhateverTheFirmwareSent) {
  RunSet set{"step",
             "scenarios/step.yaml",
             {Report({Result("serial", false, "got `ok\xFF\xC3`, caf\xC3\xA9", 10)})},
             {},
             std::nullopt};
  const std::string json = JsonSummary(set);
  const std::string xml = JUnitXml(set);
  EXPECT_NE(json.find("got `ok\xEF\xBF\xBD\xEF\xBF\xBD`, caf\xC3\xA9"), std::string::npos) << json;
  EXPECT_NE(xml.find("got `ok\xEF\xBF\xBD\xEF\xBF\xBD`, caf\xC3\xA9"), std::string::npos) << xml;
  EXPECT_FALSE(FirstInvalidUtf8(json).has_value());
  EXPECT_FALSE(FirstInvalidUtf8(xml).has_value());
}

// Issue 16: both reports name the build that wrote them, as --version does.
TEST(RunReportTest, ReportsNameTheBuild) {
  RunSet set{"step", "scenarios/step.yaml", {Report({Result("stays up", true, "", 3)})}, {}, std::nullopt};
  const BuildVersion& v = CosimBuildVersion();
  EXPECT_EQ(v.project, COSIM_TEST_PROJECT_VERSION);
  EXPECT_TRUE(std::regex_match(std::string(v.git_commit), std::regex("[0-9a-f]{12}|unknown"))) << v.git_commit;
  EXPECT_TRUE(std::regex_match(std::string(v.simavr_patches), std::regex("[0-9]+ patches sha256:[0-9a-f]{12}")))
      << v.simavr_patches;
  const std::string json = JsonSummary(set);
  EXPECT_NE(json.find("\"cosim_version\": {\"version\": \"" COSIM_TEST_PROJECT_VERSION "\", \"git_commit\": \"" +
                      std::string(v.git_commit) + "\", \"simavr\": \"" + std::string(v.simavr) +
                      "\", \"simavr_patch_series\": \"" + std::string(v.simavr_patches) + "\"}"),
            std::string::npos)
      << json;
  const std::string xml = JUnitXml(set);
  for (const std::string& property : std::vector<std::string>{
           "<property name=\"cosim_version\" value=\"" COSIM_TEST_PROJECT_VERSION "\"/>",
           "<property name=\"cosim_git_commit\" value=\"" + std::string(v.git_commit) + "\"/>",
           "<property name=\"simavr_version\" value=\"" + std::string(v.simavr) + "\"/>",
           "<property name=\"simavr_patch_series\" value=\"" + std::string(v.simavr_patches) + "\"/>"}) {
    EXPECT_NE(xml.find(property), std::string::npos) << property << "\n" << xml;
  }
  EXPECT_EQ(VersionLine(), "cosim " COSIM_TEST_PROJECT_VERSION " (git " + std::string(v.git_commit) + "), simavr " +
                               std::string(v.simavr) + " with " + std::string(v.simavr_patches));
}

}  // namespace
}  // namespace cosim
