// Monte Carlo: the Wilson bound against hand-worked binomial cases, the
// distributions' moments, the seeds' derivation pinned, run N planned alone
// equal to run N of the whole, the loader's errors, and the shard file's
// exact round trip of a report.
#include "cosim/monte_carlo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>

#include "cosim/run_report.h"
#include "cosim/scenario_loader.h"
#include "cosim/shard_file.h"
#include "cosim/sweep.h"

namespace cosim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

const char* kModelHead =
    "name: mc\ncontroller: model\nmodel: {gains: {kp_angle: 204.26, kd_angle: 3.70, n_angle: 75.30, kp_pos: -0.03, "
    "kd_pos: -0.24, n_pos: 9.48}}\nplant: {preset: rig}\nduration: 2 s\nseed: 7\n"
    "steps:\n  - {at: 0.5 s, disturb: {force: 1 N, duration: 100 ms, point: cart}}\n";

Scenario Load(const std::string& monte_carlo) {
  return LoadScenarioFromString(std::string(kModelHead) + monte_carlo, "mc.yaml");
}

// (k of n, z) -> the Wilson lower bound, worked by hand from
// (p + z^2/2n - z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n).
TEST(MonteCarloTest, WilsonLowerBoundOfKnownBinomialCases) {
  EXPECT_NEAR(WilsonLowerBound(95, 100, 1.96), 0.888248, 1e-6);                     // p = .95: .922371 / 1.038416
  EXPECT_NEAR(WilsonLowerBound(10, 10, 1.96), 10.0 / (10.0 + 1.96 * 1.96), 1e-12);  // all succeed: n / (n + z^2)
  EXPECT_NEAR(WilsonLowerBound(50, 100, 1.96), 0.403830, 1e-6);
  EXPECT_EQ(WilsonLowerBound(0, 10, 1.96), 0.0);
  EXPECT_EQ(WilsonLowerBound(0, 0, 1.96), 0.0);
  EXPECT_NEAR(ConfidenceZ(0.95), 1.959964, 1e-6);
  EXPECT_NEAR(ConfidenceZ(0.99), 2.575829, 1e-6);
  // 99 of 100 completed is not "at least 99 % at 95 % confidence": the bound is 94.55 %.
  EXPECT_NEAR(WilsonLowerBound(99, 100, ConfidenceZ(0.95)), 0.945514, 1e-6);
  // The bound grows towards the rate with more runs.
  EXPECT_LT(WilsonLowerBound(99, 100, 1.96), WilsonLowerBound(990, 1000, 1.96));
  EXPECT_LT(WilsonLowerBound(990, 1000, 1.96), 0.99);
}

TEST(MonteCarloTest, EmpiricalQuantileIsLinearBetweenOrderStatistics) {
  EXPECT_EQ(EmpiricalQuantile({5, 1, 4, 2, 3}, 0.5), 3.0);
  EXPECT_NEAR(EmpiricalQuantile({5, 1, 4, 2, 3}, 0.9), 4.6, 1e-12);  // numpy.quantile: 4.6
  EXPECT_EQ(EmpiricalQuantile({5, 1, 4, 2, 3}, 0.0), 1.0);
  EXPECT_EQ(EmpiricalQuantile({5, 1, 4, 2, 3}, 1.0), 5.0);
  EXPECT_EQ(EmpiricalQuantile({1, 2, kInf}, 0.9), kInf);  // "never" sorts last
  EXPECT_EQ(EmpiricalQuantile({1, 2, kInf}, 0.5), 2.0);
  EXPECT_TRUE(std::isnan(EmpiricalQuantile({}, 0.5)));
}

// Run seeds are SplitMix64(SplitMix64(seed) ^ n * 0xD1B54A32D192ED03): pinned
// (computed independently, in Python) so a run's seed never changes silently.
TEST(MonteCarloTest, RunSeedsArePinned) {
  EXPECT_EQ(MonteCarloRunSeed(1, 1), 2569293373224866520ull);
  EXPECT_EQ(MonteCarloRunSeed(1, 2), 3279294537695293187ull);
  EXPECT_EQ(MonteCarloRunSeed(42, 7), 956014191956182556ull);
}

struct Moments {
  double mean, sd;
};
Moments Draw(const MonteCarloParameter& p, double nominal, int n) {
  plant::Rng rng(3, 9);
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(DrawParameter(p, nominal, rng));
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / n;
  double ss = 0.0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return {mean, std::sqrt(ss / (n - 1))};
}

TEST(MonteCarloTest, DistributionsHaveTheirMoments) {
  constexpr int n = 40000;
  MonteCarloParameter normal;
  normal.kind = MonteCarloParameter::Kind::kNormal;
  normal.sigma = 0.10;
  normal.sigma_relative = true;
  normal.min = 0.0;
  normal.max = kInf;
  normal.min_exclusive = true;
  const Moments m = Draw(normal, 0.5, n);  // 0.5 kg +- 10 %: sd 0.05
  EXPECT_NEAR(m.mean, 0.5, 4 * 0.05 / std::sqrt(n));
  EXPECT_NEAR(m.sd, 0.05, 0.05 * 0.02);

  MonteCarloParameter uniform;
  uniform.kind = MonteCarloParameter::Kind::kUniform;
  uniform.half_width = 0.20;
  uniform.half_width_relative = true;
  const Moments u = Draw(uniform, 2.0, n);  // 2 +- 20 %: U(1.6, 2.4), sd 0.8 / sqrt(12)
  EXPECT_NEAR(u.mean, 2.0, 4 * 0.231 / std::sqrt(n));
  EXPECT_NEAR(u.sd, 0.8 / std::sqrt(12.0), 0.231 * 0.02);

  MonteCarloParameter absolute = uniform;
  absolute.low = 10e-6;
  absolute.high = 30e-6;
  plant::Rng rng(5);
  for (int i = 0; i < 1000; ++i) {
    const double v = DrawParameter(absolute, 123.0, rng);  // the nominal plays no part
    ASSERT_GE(v, 10e-6);
    ASSERT_LT(v, 30e-6);
  }

  MonteCarloParameter choice;
  choice.kind = MonteCarloParameter::Kind::kChoice;
  choice.choices = {1.0, 2.0, 3.0};
  int counts[3] = {0, 0, 0};
  plant::Rng rng2(11);
  for (int i = 0; i < 30000; ++i) ++counts[int(DrawParameter(choice, 0.0, rng2)) - 1];
  for (int c : counts) EXPECT_NEAR(c, 10000, 4 * std::sqrt(30000 * (1.0 / 3) * (2.0 / 3)));

  // A wide normal on a positive parameter is drawn again below 0: truncated.
  MonteCarloParameter wide = normal;
  wide.sigma = 2.0;
  plant::Rng rng3(13);
  for (int i = 0; i < 2000; ++i) ASSERT_GT(DrawParameter(wide, 0.5, rng3), 0.0);
}

const char* kSection =
    "monte_carlo:\n"
    "  runs: 40\n"
    "  parameters:\n"
    "    - {parameter: plant.cart_mass, uniform: {plus_minus: 10 %}}\n"
    "    - {parameter: plant.cart_viscous_friction, normal: {sigma: 20 %}}\n"
    "    - {parameter: sensors.sonar.jitter, uniform: [0 us, 20 us]}\n"
    "    - {parameter: sensors.sonar.dropout_probability, choice: [0, 2 %, 0.05]}\n"
    "    - {parameter: \"steps[0].disturb.force\", uniform: [0.5 N, 1.5 N]}\n"
    "  expect:\n"
    "    - {outcome: completed, rate_at_least: 99 %, confidence: 95 %}\n"
    "    - {metric: peak_angle, quantile: 0.99, below: 5 deg}\n";

TEST(MonteCarloTest, LoadsTheSectionWithStoredNamesAndUnits) {
  const Scenario s = Load(kSection);
  ASSERT_TRUE(s.monte_carlo);
  const MonteCarlo& mc = *s.monte_carlo;
  EXPECT_EQ(mc.runs, 40u);
  ASSERT_EQ(mc.parameters.size(), 5u);
  EXPECT_EQ(mc.parameters[0].parameter, "plant.cart_pendulum.cart_mass_kg");
  EXPECT_TRUE(mc.parameters[0].half_width_relative);
  EXPECT_DOUBLE_EQ(mc.parameters[0].half_width, 0.10);
  EXPECT_DOUBLE_EQ(*mc.parameters[2].high, 20e-6);
  EXPECT_DOUBLE_EQ(mc.parameters[3].choices[1], 0.02);
  EXPECT_EQ(mc.parameters[4].parameter, "steps[0].disturb.force_n");
  ASSERT_EQ(mc.rates.size(), 1u);
  EXPECT_DOUBLE_EQ(mc.rates[0].rate, 0.99);
  EXPECT_DOUBLE_EQ(mc.rates[0].confidence, 0.95);
  ASSERT_EQ(mc.quantiles.size(), 1u);
  EXPECT_EQ(mc.quantiles[0].op, CompareOp::kBelow);
  EXPECT_NEAR(mc.quantiles[0].bound, 5.0, 1e-12);  // peak_angle_deg is in degrees
}

TEST(MonteCarloTest, RunNAloneIsRunNOfTheWholeAndIndependentOfTheCount) {
  const Scenario s = Load(kSection);
  const std::vector<MonteCarloPoint> all = ExpandMonteCarlo(s);
  ASSERT_EQ(all.size(), 40u);
  EXPECT_EQ(all[6].label, "mc07");
  const MonteCarloPoint alone = PlanMonteCarloRun(s, 7);
  EXPECT_EQ(alone.seed, all[6].seed);
  EXPECT_EQ(alone.seed, MonteCarloRunSeed(7, 7));
  EXPECT_EQ(alone.scenario.seed, alone.seed);
  EXPECT_EQ(alone.values, all[6].values);
  EXPECT_EQ(alone.scenario.plant_overrides, all[6].scenario.plant_overrides);
  EXPECT_FALSE(alone.scenario.monte_carlo);
  // More runs: the first 40 are the same draws.
  Scenario more = s;
  more.monte_carlo->runs = 400;
  EXPECT_EQ(PlanMonteCarloRun(more, 7).values, alone.values);
  // The draws land where the parameter lives, inside their ranges.
  const double mass = all[6].scenario.plant_overrides.at("cart_pendulum.cart_mass_kg");
  const double nominal = ParameterValue(s, "plant.cart_pendulum.cart_mass_kg");
  EXPECT_GE(mass, nominal * 0.9);
  EXPECT_LE(mass, nominal * 1.1);
  const double force = std::get<DisturbStep>(all[6].scenario.steps[0].action).force_n;
  EXPECT_GE(force, 0.5);
  EXPECT_LT(force, 1.5);
  // Different runs draw differently.
  EXPECT_NE(all[0].values, all[1].values);
  EXPECT_THROW(PlanMonteCarloRun(s, 41), std::invalid_argument);
  EXPECT_THROW(PlanMonteCarloRun(s, 0), std::invalid_argument);
}

// A relative width too wide for its nominal value draws impossible values:
// planning stops with the parameter named (exit 2), nothing is clipped.
TEST(MonteCarloTest, DrawOutsideTheRangeIsAnError) {
  const Scenario s = Load(
      "monte_carlo:\n  runs: 40\n  parameters:\n    - {parameter: plant.cart_mass, uniform: {plus_minus: 150 %}}\n");
  try {
    ExpandMonteCarlo(s);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("plant.cart_mass: drew -"), std::string::npos) << e.what();
  }
}

TEST(MonteCarloTest, ChecksNameTheWorstRuns) {
  MonteCarlo mc;
  mc.runs = 4;
  mc.worst_runs = 2;
  mc.rates.push_back({"rate", "completed", 0.5, 0.95, 3});
  mc.quantiles.push_back({"q", "peak_angle", 0.5, CompareOp::kBelow, 2.0, 4});
  std::vector<MonteCarloRunInfo> runs;
  for (std::uint32_t n = 1; n <= 4; ++n) runs.push_back({n, "mc" + std::to_string(n), n * 10ull, {}});
  const std::vector<std::string> outcomes = {"completed", "fell", "completed", "fell"};
  const std::vector<std::vector<MetricValue>> metrics = {
      {{"peak_angle_deg", 1.0}}, {{"peak_angle_deg", 9.0}}, {{"peak_angle_deg", 0.5}}, {{"peak_angle_deg", 3.0}}};
  const auto checks = EvaluateMonteCarlo(mc, runs, outcomes, metrics);
  ASSERT_EQ(checks.size(), 2u);
  EXPECT_FALSE(checks[0].result.passed);  // 2 of 4: Wilson lower 15 % < 50 %
  EXPECT_NEAR(*checks[0].result.measured, 100 * WilsonLowerBound(2, 4, ConfidenceZ(0.95)), 1e-9);
  ASSERT_EQ(checks[0].worst.size(), 2u);
  EXPECT_EQ(checks[0].worst[0].run_number, 2u);
  EXPECT_EQ(checks[0].worst[1].run_number, 4u);
  EXPECT_FALSE(checks[1].result.passed);  // median of 0.5, 1, 3, 9 = 2, not < 2
  EXPECT_DOUBLE_EQ(*checks[1].result.measured, 2.0);
  EXPECT_EQ(checks[1].worst[0].run_number, 2u);  // 9 deg
  EXPECT_EQ(checks[1].worst[1].run_number, 4u);  // 3 deg
}

void ExpectError(const std::string& section, const std::string& where, const std::string& what) {
  try {
    Load(section);
    FAIL() << "no error for " << section;
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()).substr(0, where.size()), where) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(MonteCarloTest, BadInputNamesItsPlace) {
  // kModelHead has 8 lines: the section starts on line 9.
  ExpectError("monte_carlo: {runs: 0}\n", "mc.yaml:9:21:", "got 0");
  ExpectError("monte_carlo:\n  runs: 5\n  parameters:\n    - {parameter: plant.colour, normal: {sigma: 1 %}}\n",
              "mc.yaml:12:19:", "plant.colour");
  ExpectError("monte_carlo:\n  runs: 5\n  parameters:\n    - {parameter: plant.cart_mass, normal: {sigma: -1 %}}\n",
              "mc.yaml:12:52:", "-1 %");
  ExpectError("monte_carlo:\n  runs: 5\n  parameters:\n    - {parameter: plant.cart_mass}\n",
              "mc.yaml:12:7:", "exactly one distribution");
  ExpectError("monte_carlo:\n  runs: 5\n  parameters:\n    - {parameter: plant.cart_mass, uniform: [2 kg, 1 kg]}\n",
              "mc.yaml:12:45:", "low <= high");
  ExpectError("monte_carlo:\n  runs: 5\n  parameters:\n    - {parameter: plant.cart_mass, uniform: [1 s, 2 kg]}\n",
              "mc.yaml:12:46:", "1 s");
  ExpectError("monte_carlo:\n  runs: 5\n  expect:\n    - {outcome: completed, rate_at_least: 101 %}\n",
              "mc.yaml:12:43:", "101 %");
  ExpectError(
      "monte_carlo:\n  runs: 5\n  expect:\n    - {outcome: completed, rate_at_least: 90 %, confidence: 100 %}\n",
      "mc.yaml:12:61:", "100 %");
  ExpectError("monte_carlo:\n  runs: 5\n  expect:\n    - {metric: peak_angle, quantile: 0.9}\n",
              "mc.yaml:12:7:", "comparison");
  ExpectError("monte_carlo:\n  runs: 5\n  expect:\n    - {metric: peak_angle, quantile: 0.9, below: 3 m}\n",
              "mc.yaml:12:50:", "3 m");
  ExpectError("monte_carlo:\n  runs: 5\n  parameters:\n    - {parameter: \"steps[3].disturb.force\", choice: [1 N]}\n",
              "mc.yaml:12:19:", "steps[3].disturb.force");
  ExpectError("sweep: {parameter: model.setpoint, values: [1 cm, 2 cm]}\nmonte_carlo: {runs: 2}\n",
              "mc.yaml:10:1:", "got both");
}

// What a shard keeps of a run reads back exactly: the merged summary is the
// unsharded one byte for byte.
TEST(MonteCarloTest, ShardFileKeepsReportsExactly) {
  RunReport r;
  r.scenario_name = "mc \"quoted\"\tname";
  r.scenario_file = "dir/mc.yaml";
  r.label = "mc07";
  r.controller = "model";
  r.outcome = Outcome::kFell;
  r.outcome_detail = "fell at 1.2345678901234567 s\n\x01";
  r.simulated_s = 0.1 + 0.2;
  r.wall_s = 1.5;
  r.results.push_back({"peak", false, "peak_angle 90 deg", 1.0 / 3.0, "deg", 12});
  r.results.push_back({"done", true, "", std::nullopt, "", 13});
  r.metrics = {{"overshoot_percent", 2.0 / 3.0}, {"settling_time_s", kInf}, {"peak_angle_deg", std::nan("")}};
  r.notes = {"a note", "b"};
  r.end_stops.count = 3;
  r.end_stops.first.push_back({0.25, true, 0.012345678901234567});
  r.end_stops_checked = true;
  r.csv_path = "out/mc-mc07.csv";
  r.exit_code = 1;
  r.flash_bytes = 15522;  // a firmware run's sizes go into the merged JSON too
  ShardFile s;
  s.scenario_file = "dir/mc.yaml";
  s.scenario_hash = 0xFEDCBA9876543210ull;
  s.seed = 18446744073709551615ull;
  s.duration_s = 0.1;
  s.shard = 2;
  s.shards = 4;
  s.total_runs = 9;
  s.run_indices = {1};
  s.runs = {r};
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "mc_test.shard-2-of-4.json";
  WriteShardFile(path, s);
  const ShardFile back = ReadShardFile(path);
  std::filesystem::remove(path);
  EXPECT_EQ(back.scenario_hash, s.scenario_hash);
  EXPECT_EQ(back.seed, s.seed);
  EXPECT_EQ(back.duration_s, s.duration_s);
  EXPECT_EQ(back.run_indices, s.run_indices);
  EXPECT_EQ(back.total_runs, 9u);
  ASSERT_EQ(back.runs.size(), 1u);
  EXPECT_EQ(back.runs[0].simulated_s, r.simulated_s);
  EXPECT_EQ(back.runs[0].metrics[0].value, 2.0 / 3.0);
  EXPECT_EQ(back.runs[0].end_stops.first[0].impact_speed_m_per_s, 0.012345678901234567);
  EXPECT_EQ(back.runs[0].flash_bytes, r.flash_bytes);
  EXPECT_EQ(back.runs[0].ram_bytes, std::nullopt);
  RunSet a, b;
  a.scenario_name = b.scenario_name = "mc";
  a.runs = {r};
  b.runs = back.runs;
  EXPECT_EQ(JsonSummary(a), JsonSummary(b));
  EXPECT_EQ(JUnitXml(a), JUnitXml(b));
  EXPECT_EQ(ShardJson(back), ShardJson(s));
  EXPECT_TRUE(InShard(0, 1, 4));
  EXPECT_TRUE(InShard(5, 2, 4));
  EXPECT_FALSE(InShard(5, 1, 4));
}

}  // namespace
}  // namespace cosim
