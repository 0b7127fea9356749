// The ISR profiles: latency/duration max and p99 per vector, loop period and jitter.
#include "compare_test_dir.h"

namespace cosim::test {
namespace {

using ProfileCompareTest = CompareDirTest;

std::string Stats(double max_us, double p99_us, double mean_us) {
  return "{\"count\": 10, \"min_cycles\": 1, \"mean_cycles\": 1, \"p99_cycles\": 1, \"max_cycles\": 1, "
         "\"stddev_cycles\": 0, \"min_us\": 0.1, \"mean_us\": " +
         std::to_string(mean_us) + ", \"p99_us\": " + std::to_string(p99_us) +
         ", \"max_us\": " + std::to_string(max_us) + "}";
}

std::string Profile(const std::string& vector, double duration_max_us, double jitter_us) {
  return "{\"f_cpu_hz\": 16000000,\n \"vectors\": [\n  {\"vector\": 17, \"name\": \"" + vector +
         "\", \"handler\": null, \"raised\": 10, \"count\": 10, \"latency\": " + Stats(0.5, 0.4, 0.3) +
         ", \"duration\": " + Stats(duration_max_us, 4.0, 3.0) +
         "}],\n \"loop\": {\"source\": \"TIMER1_COMPA\", \"found\": true, \"how_found\": \"x\", \"edges\": 5, "
         "\"period\": " +
         Stats(5000, 5000, 5000) + ", \"jitter_cycles\": 3, \"jitter_us\": " + std::to_string(jitter_us) + "}}\n";
}

TEST_F(ProfileCompareTest, FiguresMoveBeyondBothTolerancesToBeExceeded) {
  const RunProfile a = ReadRunProfile(Write("a.profile.json", Profile("TIMER1_COMPA", 10.0, 0.2)));
  ASSERT_EQ(a.vectors.size(), 1u);
  EXPECT_EQ(a.vectors[0].duration.max_us, 10.0);
  ASSERT_TRUE(a.loop);
  EXPECT_EQ(a.loop->period.mean_us, 5000.0);
  // Duration max 10 -> 12 us: 17 % and 2 us, beyond 10 % and 1 us.
  const RunProfile b = ReadRunProfile(Write("b.profile.json", Profile("TIMER1_COMPA", 12.0, 0.9)));
  auto qs = CompareProfiles(a, b, {});
  ASSERT_NE(Find(qs, "TIMER1_COMPA duration max"), nullptr);
  EXPECT_TRUE(Find(qs, "TIMER1_COMPA duration max")->exceeded);
  EXPECT_EQ(Find(qs, "TIMER1_COMPA duration max")->summary, "10 us -> 12 us (beyond 10 % and 1 us)");
  EXPECT_FALSE(Find(qs, "TIMER1_COMPA latency p99")->differs);
  // Jitter 0.2 -> 0.9 us is 78 % but under 1 us: within.
  EXPECT_TRUE(Find(qs, "loop jitter")->differs);
  EXPECT_FALSE(Find(qs, "loop jitter")->exceeded);
  CompareConfig strict;
  strict.profile_absolute_s = 0.1e-6;
  EXPECT_TRUE(Find(CompareProfiles(a, b, strict), "loop jitter")->exceeded);
}

TEST_F(ProfileCompareTest, AVectorOnlyOneBuildUsesIsExceeded) {
  const RunProfile a = ReadRunProfile(Write("a.profile.json", Profile("TIMER1_COMPA", 10.0, 0.2)));
  const RunProfile b = ReadRunProfile(Write("b.profile.json", Profile("INT4", 10.0, 0.2)));
  const auto qs = CompareProfiles(a, b, {});
  EXPECT_EQ(Find(qs, "TIMER1_COMPA")->summary, "only in A (10 calls)");
  EXPECT_TRUE(Find(qs, "INT4")->exceeded);
}

}  // namespace
}  // namespace cosim::test
