// A watchdog reset breaks the run (exit 3, a JUnit <error>) unless the
// scenario expects it with `outcome: watchdog_reset`; an expected outcome is
// judged by the expectations, whatever it is.
#include <gtest/gtest.h>

#include "cosim/run_report.h"
#include "cosim/verdict.h"

namespace cosim {
namespace {

Scenario WithExpectations(std::vector<Expectation> expectations) {
  Scenario s;
  s.name = "watchdog";
  s.source_file = "watchdog.yaml";
  s.expectations = std::move(expectations);
  return s;
}

Expectation OutcomeIs(std::string outcome) {
  Expectation e;
  e.kind = Expectation::Kind::kOutcome;
  e.name = "outcome " + outcome;
  e.outcome = std::move(outcome);
  return e;
}

Expectation NoWatchdogReset() {
  Expectation e;
  e.kind = Expectation::Kind::kNoWatchdogReset;
  e.name = "no watchdog reset";
  return e;
}

RunResult WatchdogReset() {
  RunResult r;
  r.outcome = Outcome::kWatchdogReset;
  r.detail = "the watchdog reset the MCU";
  r.watchdog_resets = 1;
  return r;
}

int ExitCode(const Scenario& s, const RunResult& r) { return MakeRunReport(s, r).exit_code; }

TEST(WatchdogVerdict, AnUnexpectedResetBreaksTheRun) {
  const Scenario s = WithExpectations({});
  EXPECT_TRUE(IsFirmwareFault(Outcome::kWatchdogReset));
  EXPECT_EQ(ExitCode(s, WatchdogReset()), 3);
  const RunSet set{s.name, s.source_file, {MakeRunReport(s, WatchdogReset())}, {}, std::nullopt};
  EXPECT_EQ(CombinedExitCode(set), 3);
  EXPECT_NE(JUnitXml(set).find("<error type=\"watchdog_reset\" message=\"the watchdog reset the MCU\"/>"),
            std::string::npos)
      << JUnitXml(set);
}

TEST(WatchdogVerdict, ExpectingAnotherOutcomeOrNoResetStillBreaksTheRun) {
  EXPECT_EQ(ExitCode(WithExpectations({OutcomeIs("completed")}), WatchdogReset()), 3);
  EXPECT_EQ(ExitCode(WithExpectations({NoWatchdogReset()}), WatchdogReset()), 3);
}

TEST(WatchdogVerdict, AnExpectedResetIsJudgedByTheExpectations) {
  const Scenario s = WithExpectations({OutcomeIs("watchdog_reset")});
  const RunReport report = MakeRunReport(s, WatchdogReset());
  ASSERT_EQ(report.results.size(), 1u);
  EXPECT_TRUE(report.results[0].passed) << report.results[0].message;
  EXPECT_EQ(report.exit_code, 0);
  const RunSet set{s.name, s.source_file, {report}, {}, std::nullopt};
  EXPECT_EQ(JUnitXml(set).find("<error"), std::string::npos) << JUnitXml(set);

  // Expected, but another expectation fails: 1, not 3.
  const Scenario also_no_reset = WithExpectations({OutcomeIs("watchdog_reset"), NoWatchdogReset()});
  EXPECT_EQ(ExitCode(also_no_reset, WatchdogReset()), 1);
}

TEST(WatchdogVerdict, AnExpectedResetThatDoesNotHappenFailsTheExpectation) {
  RunResult completed;
  EXPECT_EQ(ExitCode(WithExpectations({OutcomeIs("watchdog_reset")}), completed), 1);
}

TEST(WatchdogVerdict, OneRuleForEveryFaultOutcome) {
  RunResult hung;
  hung.outcome = Outcome::kHung;
  EXPECT_EQ(ExitCode(WithExpectations({}), hung), 3);
  EXPECT_EQ(ExitCode(WithExpectations({OutcomeIs("hung")}), hung), 0);
  EXPECT_EQ(ExitCode(WithExpectations({OutcomeIs("crashed")}), hung), 3);
}

}  // namespace
}  // namespace cosim
