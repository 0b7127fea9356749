// The rule that takes one periodic activity as the control loop
// (loop_detection.h), on candidates built from made-up period histograms.
#include "cosim/loop_detection.h"

#include <gtest/gtest.h>

namespace cosim {
namespace {

constexpr std::uint32_t kF = 16'000'000;

LoopCandidate Candidate(LoopCandidate::Kind kind, const std::string& name, const std::vector<std::uint64_t>& periods,
                        double work, double relative, std::uint64_t absolute) {
  CycleHistogram h;
  for (std::uint64_t p : periods) h.Add(p);
  LoopCandidate c;
  c.kind = kind;
  c.name = name;
  c.entries = periods.size() + 1;
  c.work_cycles = work;
  Shape(h, relative, absolute, c);
  return c;
}

std::vector<std::uint64_t> Repeat(std::uint64_t period, int n) {
  return std::vector<std::uint64_t>(std::size_t(n), period);
}

// A 5 ms millis() deadline: 5 ticks of 1.024 ms, one in eight a tick shorter.
std::vector<std::uint64_t> MillisDeadline(int n) {
  std::vector<std::uint64_t> p;
  for (int i = 0; i < n; ++i) p.push_back(i % 8 == 7 ? 65'536 : 81'920);
  return p;
}

LoopCandidate Isr(const std::string& name, std::vector<std::uint64_t> periods, double work) {
  return Candidate(LoopCandidate::Kind::kTimerIsr, name, periods, work, kIsrPeriodTolerance, 0);
}
LoopCandidate Function(const std::string& name, std::vector<std::uint64_t> periods, double work) {
  return Candidate(LoopCandidate::Kind::kFunction, name, periods, work, kFunctionPeriodTolerance, 17'600);
}

TEST(LoopDetection, TheTimerIsrWithTheMostWorkPerCallAndNotTheCoresTick) {
  LoopCandidate tick = Isr("TIMER0_OVF", Repeat(16'384, 100), 94);
  tick.excluded = "the Arduino core's millis() tick";
  const std::vector<LoopCandidate> isrs = {tick, Isr("TIMER2_OVF", Repeat(4'000, 100), 40),
                                           Isr("TIMER3_COMPA", Repeat(80'000, 100), 400)};
  const LoopDetection d = DetectControlLoop(isrs, {}, std::nullopt, kF);
  ASSERT_TRUE(d.chosen);
  EXPECT_EQ(d.chosen->name, "TIMER3_COMPA");
  EXPECT_NE(d.reason.find("most work per call"), std::string::npos) << d.reason;
  ASSERT_EQ(d.considered.size(), 2u);
  EXPECT_NE(d.considered[0].find("millis() tick"), std::string::npos);
}

TEST(LoopDetection, AnIrregularTimerIsrIsNoLoop) {
  std::vector<std::uint64_t> irregular;
  for (int i = 0; i < 100; ++i) irregular.push_back(40'000 + std::uint64_t(i % 5) * 20'000);
  const LoopDetection d = DetectControlLoop({Isr("TIMER4_CAPT", irregular, 300)}, {}, std::nullopt, kF);
  EXPECT_FALSE(d.chosen);
  EXPECT_NE(d.reason.find("none found"), std::string::npos) << d.reason;
}

TEST(LoopDetection, AMillisDeadlineStepIsTheMostFrequentSteadyFunction) {
  const std::vector<LoopCandidate> functions = {
      Function("printStatus", Repeat(4'000'000, 20), 7'000),  // slower, more work
      Function("controlStep", MillisDeadline(200), 20'000),
      Function("__mulsf3", MillisDeadline(200), 130),  // what the step calls
      Function("millis", Repeat(300, 10'000), 40),     // every pass: too fast
  };
  const LoopDetection d = DetectControlLoop({}, functions, std::nullopt, kF);
  ASSERT_TRUE(d.chosen);
  EXPECT_EQ(d.chosen->name, "controlStep");
  EXPECT_NE(d.reason.find("the most frequent"), std::string::npos) << d.reason;
}

TEST(LoopDetection, ABurstOfCallsIsNotSteady) {
  // A print loop: 40 calls 0.1 ms apart every 100 ms.
  std::vector<std::uint64_t> burst;
  for (int i = 0; i < 400; ++i) burst.push_back(i % 40 == 39 ? 1'600'000 - 39 * 1'600 : 1'600);
  const LoopDetection d = DetectControlLoop({}, {Function("Print::write", burst, 200)}, std::nullopt, kF);
  EXPECT_FALSE(d.chosen) << d.reason;
}

TEST(LoopDetection, AnIsrThatOnlyPacesAFunctionGivesWayToIt) {
  const std::vector<LoopCandidate> isrs = {Isr("TIMER1_COMPA", Repeat(32'000, 100), 30)};
  const std::vector<LoopCandidate> functions = {Function("step", Repeat(32'000 + 50, 100), 9'000)};
  const LoopDetection d = DetectControlLoop(isrs, functions, std::nullopt, kF);
  ASSERT_TRUE(d.chosen);
  EXPECT_EQ(d.chosen->name, "step");
  EXPECT_NE(d.reason.find("paces it"), std::string::npos) << d.reason;
}

TEST(LoopDetection, TheTrigPinIsANamedFallbackOnly) {
  const LoopCandidate pin = Candidate(LoopCandidate::Kind::kPin, "PA2", Repeat(960'000, 50), 0, 0.05, 17'600);
  LoopDetection d = DetectControlLoop({}, {}, pin, kF);
  ASSERT_TRUE(d.chosen);
  EXPECT_EQ(d.chosen->name, "PA2");
  EXPECT_EQ(d.reason.rfind("FALLBACK", 0), 0u) << d.reason;
  // Any steady function comes first.
  d = DetectControlLoop({}, {Function("step", MillisDeadline(100), 900)}, pin, kF);
  ASSERT_TRUE(d.chosen);
  EXPECT_EQ(d.chosen->name, "step");
}

}  // namespace
}  // namespace cosim
