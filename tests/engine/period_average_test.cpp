// The recording's period columns are what a meter shows over each sample
// period, in every L298N drive mode: a fixture drives Timer1 PWM at 4 kHz and
// 1 kHz (periods that divide the 1 ms sample period, the case where instant
// samples alias to one PWM phase) with ENA chopped, drive/brake on IN1/IN2,
// the ENA jumper, and locked anti-phase. Recorded at 1 ms and at 1.1 ms, the
// means of duty, force and current match a 1 us recording of the instant
// values averaged over the same periods, and the control effort is the same.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "cosim/engine.h"
#include "engine_test_util.h"
#include "fixture_path.h"

namespace cosim {
namespace {

struct DriveCase {
  char mode;       // the fixture's mode letter
  char frequency;  // '4': 4 kHz, '1': 1 kHz
};

std::string Name(const DriveCase& c) { return std::string(1, c.mode) + (c.frequency == '4' ? "_4kHz" : "_1kHz"); }

constexpr double kAveragedRun_s = 0.25;

Scenario DriveScenario(const DriveCase& c, double sample_period_s) {
  Scenario s = test::FirmwareScenario(test::FixtureElf("drive_modes"), kAveragedRun_s);
  s.wiring.motor_ena = PinRef{'B', 5, 11};
  s.wiring.motor_in1 = PinRef{'B', 6, 12};
  s.wiring.motor_in2 = PinRef{'B', 7, 13};
  s.wiring.ena_jumpered = c.mode == 'J';
  s.initial.theta_rad = std::numbers::pi;
  s.recording.sample_period_s = sample_period_s;
  // Once the firmware's UART receiver is on.
  s.steps = {test::At(1e-3, SerialWriteStep{std::string{c.mode, c.frequency}})};
  return s;
}

std::vector<Sample> Record(const DriveCase& c, double sample_period_s) {
  Engine engine(DriveScenario(c, sample_period_s));
  RunResult r = engine.Run();
  EXPECT_EQ(r.outcome, Outcome::kCompleted) << r.detail;
  return std::move(r.samples);
}

// The mean of an instant column of the 1 us recording over (t0, t1].
double ReferenceMean(const std::vector<Sample>& fine, SampleColumn column, double t0_s, double t1_s) {
  double sum = 0.0;
  int n = 0;
  for (const Sample& s : fine) {
    const double t = s[kColTime_s];
    if (t <= t0_s + 1e-12 || t > t1_s + 1e-12) continue;
    sum += s[column];
    ++n;
  }
  return n > 0 ? sum / n : std::nan("");
}

// control_effort as the verdict takes it (metrics.h): each period's mean |F| times its length.
double Effort(const std::vector<Sample>& samples) {
  double effort_n_s = 0.0;
  for (std::size_t k = 1; k < samples.size(); ++k) {
    effort_n_s += samples[k][kColForceAbsMean_n] * (samples[k][kColTime_s] - samples[k - 1][kColTime_s]);
  }
  return effort_n_s;
}

class PeriodAverage : public ::testing::TestWithParam<DriveCase> {};

TEST_P(PeriodAverage, MeansMatchAFineRecordingAtEitherSamplePeriod) {
  const DriveCase c = GetParam();
  const std::vector<Sample> fine = Record(c, 1e-6);
  ASSERT_GT(fine.size(), 200000u);
  double force_scale_n = 0.0, current_scale_a = 0.0;
  double fine_effort_n_s = 0.0;
  for (std::size_t i = 1; i < fine.size(); ++i) {
    force_scale_n = std::max(force_scale_n, std::abs(fine[i][kColForce_n]));
    current_scale_a = std::max(current_scale_a, std::abs(fine[i][kColMotorCurrent_a]));
    fine_effort_n_s += std::abs(fine[i][kColForce_n]) * (fine[i][kColTime_s] - fine[i - 1][kColTime_s]);
  }
  ASSERT_GT(force_scale_n, 0.5) << "the fixture must move the cart";

  struct Signal {
    SampleColumn mean;
    SampleColumn instant;
    double scale;
  };
  const Signal signals[] = {{kColDuty, kColDutyNow, 1.0},
                            {kColForceMean_n, kColForce_n, force_scale_n},
                            {kColMotorCurrentMean_a, kColMotorCurrent_a, current_scale_a}};
  std::vector<double> efforts;
  for (const double period_s : {1e-3, 1.1e-3}) {
    const std::vector<Sample> coarse = Record(c, period_s);
    efforts.push_back(Effort(coarse));
    int driven = 0;
    for (std::size_t k = 1; k < coarse.size(); ++k) {
      const double t0 = coarse[k - 1][kColTime_s];
      const double t1 = coarse[k][kColTime_s];
      // The first milliseconds hold the command's bytes and the timer's start.
      if (t0 < 3e-3) continue;
      for (const Signal& sig : signals) {
        const double reference = ReferenceMean(fine, sig.instant, t0, t1);
        const double recorded = coarse[k][sig.mean];
        // 1 % of the value, and 0.1 % of the signal's range where it passes zero.
        ASSERT_NEAR(recorded, reference, 0.01 * std::abs(reference) + 1e-3 * sig.scale)
            << kSampleColumns[sig.mean].name << " over (" << t0 << ", " << t1 << "] s at period " << period_s;
      }
      // A 1.1 ms window holds 1.1 periods of the 1 kHz PWM: 0.27 to 0.45 in anti-phase.
      if (std::abs(coarse[k][kColDuty]) > 0.25) ++driven;
    }
    // The drive is at +-40 % all along but for the period of each reversal.
    EXPECT_GT(driven, int(0.8 * double(coarse.size())));
  }
  EXPECT_NEAR(efforts[0], efforts[1], 0.01 * efforts[0]);
  EXPECT_NEAR(efforts[0], fine_effort_n_s, 0.01 * fine_effort_n_s);
}

INSTANTIATE_TEST_SUITE_P(DriveModes, PeriodAverage,
                         ::testing::Values(DriveCase{'E', '4'}, DriveCase{'E', '1'}, DriveCase{'D', '4'},
                                           DriveCase{'D', '1'}, DriveCase{'J', '4'}, DriveCase{'J', '1'},
                                           DriveCase{'A', '4'}, DriveCase{'A', '1'}),
                         [](const ::testing::TestParamInfo<DriveCase>& param_info) { return Name(param_info.param); });

double SaturatedTime(const RunResult& r) {
  double total_s = 0.0;
  for (const SaturationSpan& span : r.saturation_spans) total_s += span.to_s - span.from_s;
  return total_s;
}

// Flat out is the bridge driving one way without a gap (saturation.h): a
// 40 % PWM in any mode never is, at any sample period; a bridge held on for
// 2 s each way is, 2 s at a time, whatever the sample period.
TEST(PeriodAverage, SaturationIsTheBridgeFlatOutAtAnySamplePeriod) {
  for (const double period_s : {1e-3, 1.1e-3, 10e-3}) {
    Engine pwm(DriveScenario({'A', '1'}, period_s));
    EXPECT_TRUE(pwm.Run().saturation_spans.empty()) << period_s;
  }
  Scenario held = test::FirmwareScenario(test::FixtureElf("ram_the_stops"), 4.5);
  held.hang_timeout_s = 5.0;  // it busy-waits between reversals
  std::vector<double> totals;
  for (const double period_s : {1e-3, 1.1e-3, 10e-3}) {
    held.recording.sample_period_s = period_s;
    Engine engine(held);
    const RunResult r = engine.Run();
    ASSERT_EQ(r.saturation_spans.size(), 3u) << period_s;  // 0-2 s, 2-4 s, 4-4.5 s
    for (const SaturationSpan& span : r.saturation_spans) {
      EXPECT_GT(span.to_s - span.from_s, 0.49) << period_s;
    }
    totals.push_back(SaturatedTime(r));
  }
  EXPECT_NEAR(totals[0], 4.5, 2e-3);  // from the first quantum the firmware drives
  EXPECT_EQ(totals[0], totals[1]);
  EXPECT_EQ(totals[0], totals[2]);
}

// Without the jumper (`motor_ena` on a pin the fixture never drives) the
// drive/brake firmware cannot move the motor: ENA reads low, the bridge coasts.
TEST(PeriodAverage, JumperFirmwareWithoutTheJumperNeverDrives) {
  Scenario s = DriveScenario({'J', '4'}, 1e-3);
  s.wiring.ena_jumpered = false;
  Engine engine(s);
  const RunResult r = engine.Run();
  ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.detail;
  for (const Sample& sample : r.samples) ASSERT_EQ(sample[kColDuty], 0.0) << "at " << sample[kColTime_s];
}

}  // namespace
}  // namespace cosim
