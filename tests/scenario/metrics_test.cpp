// Metrics against closed-form responses: first- and second-order step
// responses, whose rise, settling and overshoot are textbook formulas.
#include "cosim/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace cosim::metrics {
namespace {

struct Series {
  std::vector<double> t, y;
};

template <typename F>
Series Sample(F f, double t_end, double dt) {
  Series s;
  for (int i = 0; i * dt <= t_end + 1e-12; ++i) {
    s.t.push_back(i * dt);
    s.y.push_back(f(i * dt));
  }
  return s;
}

constexpr double kDt = 1e-4;

TEST(Metrics, FirstOrderStep) {
  const double tau = 0.5, r = 0.1;
  const Series s = Sample([&](double t) { return r * (1.0 - std::exp(-t / tau)); }, 10.0, kDt);
  const Step step{0.0, r};
  EXPECT_NEAR(RiseTime_s(s.t, s.y, step), tau * std::log(9.0), 1e-6);
  EXPECT_NEAR(SettlingTime_s(s.t, s.y, step), tau * std::log(50.0), 1e-6);
  EXPECT_DOUBLE_EQ(OvershootPercent(s.y, step), 0.0);
  EXPECT_DOUBLE_EQ(Undershoot(s.y, step), 0.0);
}

TEST(Metrics, SteadyStateErrorAveragesTheTail) {
  // Ends 5 mm short of a 10 cm reference, with a ripple that averages out over 1 s.
  const Series s = Sample(
      [](double t) { return 0.095 * (1.0 - std::exp(-t)) + 0.002 * std::sin(20 * std::numbers::pi * t); }, 20.0, kDt);
  EXPECT_NEAR(SteadyStateError(s.t, s.y, 0.1), 0.005, 1e-6);
}

TEST(Metrics, UnderdampedSecondOrderStep) {
  const double zeta = 0.3, wn = 4.0, r = -0.2;  // a step toward -x: signs must not matter
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  const Series s = Sample(
      [&](double t) {
        return r * (1.0 - std::exp(-zeta * wn * t) *
                              (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t)));
      },
      20.0, kDt);
  const Step step{0.0, r};
  EXPECT_NEAR(OvershootPercent(s.y, step), 100.0 * std::exp(-std::numbers::pi * zeta / std::sqrt(1 - zeta * zeta)),
              1e-4);
  // The 2 % envelope bound: the response settles no later than the envelope does.
  const double envelope_s = -std::log(0.02 * std::sqrt(1 - zeta * zeta)) / (zeta * wn);
  const double settle = SettlingTime_s(s.t, s.y, step);
  EXPECT_LE(settle, envelope_s);
  EXPECT_GT(settle, envelope_s - 2.0 * std::numbers::pi / wd);
  // At the settling time the error is exactly on the band.
  const std::size_t i = std::size_t(std::llround(settle / kDt));
  EXPECT_NEAR(std::abs(s.y[i] - r), 0.02 * std::abs(r), 1e-5);
}

TEST(Metrics, NonMinimumPhaseUndershoot) {
  // y = r (1 - e^-t) - 0.03 t e^-(t/0.2): dips below 0 first.
  const Series s = Sample([](double t) { return 0.1 * (1 - std::exp(-t)) - 0.3 * t * std::exp(-t / 0.2); }, 10.0, kDt);
  double min = 0.0;
  for (double v : s.y) min = std::min(min, v);
  EXPECT_NEAR(Undershoot(s.y, Step{0.0, 0.1}), -min, 1e-12);
  EXPECT_GT(Undershoot(s.y, Step{0.0, 0.1}), 0.0);
}

TEST(Metrics, NeverSettlingIsInfinite) {
  const Series s = Sample([](double t) { return 0.1 + 0.05 * std::sin(t); }, 10.0, kDt);
  EXPECT_TRUE(std::isinf(SettlingTime_s(s.t, s.y, Step{0.0, 0.1})));
  const Series slow = Sample([](double t) { return 0.01 * t; }, 5.0, kDt);
  EXPECT_TRUE(std::isinf(RiseTime_s(slow.t, slow.y, Step{0.0, 0.1})));
}

TEST(Metrics, DisturbanceSettlingUsesPeakDeviation) {
  // Zero step: the band is 2 % of the largest deviation, here 1 * e^-... peak.
  const Series s = Sample([](double t) { return std::exp(-t) * std::sin(3 * t); }, 20.0, kDt);
  double peak = 0.0;
  for (double v : s.y) peak = std::max(peak, std::abs(v));
  const double settle = SettlingTime_s(s.t, s.y, Step{0.0, 0.0});
  const std::size_t i = std::size_t(std::llround(settle / kDt));
  EXPECT_NEAR(std::abs(s.y[i]), 0.02 * peak, 1e-4);
  for (std::size_t k = i + 1; k < s.y.size(); ++k) ASSERT_LE(std::abs(s.y[k]), 0.02 * peak + 1e-12);
}

TEST(Metrics, PeaksTravelFallEffort) {
  // Samples of the mean |sin| over each period before them: the exact integral
  // of |sin| between samples (-cos), so the sum is exact at any spacing.
  const auto abs_sin_integral = [](double t) {
    const double half_turns = std::floor(t / std::numbers::pi);
    return 2.0 * half_turns + (1.0 - std::cos(t - half_turns * std::numbers::pi));
  };
  std::vector<double> times, means;
  for (int i = 0; i <= 7; ++i) {
    const double t = i * (2.0 * std::numbers::pi / 7.0);
    times.push_back(t);
    means.push_back(i == 0 ? 0.0 : (abs_sin_integral(t) - abs_sin_integral(times[i - 1])) / (t - times[i - 1]));
  }
  EXPECT_NEAR(ControlEffort_n_s(times, means), 4.0, 1e-12);  // integral of |sin| over a turn
  const Series s = Sample([](double t) { return std::sin(t); }, 2.0 * std::numbers::pi, 1e-5);
  EXPECT_NEAR(PeakAbs(s.y), 1.0, 1e-9);
  const Series x = Sample([](double t) { return 0.07 + 0.1 * std::sin(t); }, 6.0, 1e-4);
  EXPECT_NEAR(MaxTravel(x.y), 0.1, 1e-8);
  const Series th = Sample([](double t) { return -t * t; }, 3.0, 1e-4);
  EXPECT_NEAR(TimeToFall_s(th.t, th.y), std::sqrt(std::numbers::pi / 2), 1e-6);
  const Series up = Sample([](double t) { return 0.1 * std::sin(t); }, 3.0, 1e-4);
  EXPECT_TRUE(std::isinf(TimeToFall_s(up.t, up.y)));
}

}  // namespace
}  // namespace cosim::metrics
