// The paper's experimental firmware (firmware/pendulum) running unchanged in
// the emulator, driven through its real pins: encoder edges on PE4/PE5, echoes
// on PA3 answering TRIG on PA2, bytes into UART0; observed on its UART, on
// ENA/IN1/IN2 and in its SRAM.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numeric>
#include <regex>

extern "C" {
#include <simavr/avr_uart.h>
#include <simavr/sim_io.h>
}

#include "isr_profile.h"
#include "pendulum_rig.h"
#include "pin_recorder.h"

namespace cosim::test {
namespace {

// Timer3 phase-correct PWM with the Arduino core's prescaler of 64: the pin is
// high for 2 * OCR counts around BOTTOM, the period is 2 * 255 counts (490.2 Hz).
constexpr std::uint64_t kPwmCyclesPerCount = 2 * 64;
constexpr std::uint64_t kPwmPeriodCycles = 2 * 255 * 64;

// The paper's remap, from its description (Sec. IV): |demand| 1..255 -> 50..255.
int ExpectedPwm(long demand) {
  if (demand == 0) return 0;
  const double magnitude = std::min(255.0, std::fabs(double(demand)));
  return int(std::lround(50.0 + (magnitude - 1.0) * 205.0 / 254.0));
}

double Number(const std::string& text, const std::string& key) {
  const std::regex re(key + "=(-?[0-9.]+)");
  std::smatch m;
  if (!std::regex_search(text, m, re)) return NAN;
  return std::stod(m[1].str());
}

// simavr 1.6 logs "TIMER: ... UNSUPPORTED" for the phase-correct mode analogWrite uses.
bool EmulatorLacksPwm(const Avr& avr) {
  for (const std::string& e : avr.FidelityErrors()) {
    if (e.find("TIMER") != std::string::npos && e.find("UNSUPPORTED") != std::string::npos) return true;
  }
  return false;
}

TEST(PendulumFirmware, BannerNamesVersionAndTableThreeGains) {
  PendulumRig rig;
  rig.RunUntil(Ms(100));
  const std::string text = rig.text();
  ASSERT_EQ(text.rfind("# pendulum-cascade-pid v", 0), 0u) << text;
  const auto angle = rig.LinesStartingWith("# angle ");
  const auto position = rig.LinesStartingWith("# position ");
  ASSERT_EQ(angle.size(), 1u) << text;
  ASSERT_EQ(position.size(), 1u) << text;
  EXPECT_DOUBLE_EQ(Number(angle[0], "kp"), 30.0);
  EXPECT_DOUBLE_EQ(Number(angle[0], "ki"), 28.6);
  EXPECT_DOUBLE_EQ(Number(angle[0], "kd"), 0.1);
  EXPECT_DOUBLE_EQ(Number(position[0], "kp"), 0.1945);
  EXPECT_DOUBLE_EQ(Number(position[0], "ki"), 0.0);
  EXPECT_DOUBLE_EQ(Number(position[0], "kd"), 0.000357);
  EXPECT_EQ(rig.LinesStartingWith("# T,ms,angle_pulses,").size(), 1u);
}

TEST(PendulumFirmware, TelemetryAtFiftyHertzStartsHangingAtMinus1200) {
  PendulumRig rig;
  rig.RunUntil(Ms(1100));
  const auto lines = rig.Telemetry();
  ASSERT_GE(lines.size(), 40u);
  for (const auto& t : lines) {
    EXPECT_EQ(t.angle_pulses, -1200);  // hanging at power-on: the paper's convention
    EXPECT_EQ(t.state, 'W');           // waiting for upright, motor off
    EXPECT_EQ(t.output, 0);
  }
  EXPECT_EQ(rig.ReadInt32("encoder_count"), -1200);
  // Fixed rate in the firmware's own clock, and in emulated time.
  const double span_ms = double(lines.back().ms - lines.front().ms);
  EXPECT_NEAR(span_ms / double(lines.size() - 1), 20.0, 0.2);
  const double span_cycles = double((lines.back().cycle - lines.front().cycle).count);
  EXPECT_NEAR(span_cycles / double(lines.size() - 1) / kFcpuHz * 1e3, 20.0, 0.3);
}

TEST(PendulumFirmware, EncoderEdgesMoveTheReportedAngleCountForCount) {
  PendulumRig rig;
  rig.RunUntil(Ms(60));
  rig.EncoderSteps(37, +1, Us(50));  // B leading A: anticlockwise, counts up
  rig.RunFor(Ms(45));
  auto last = rig.LastTelemetry();
  ASSERT_TRUE(last);
  EXPECT_EQ(last->angle_pulses, -1200 + 37);
  EXPECT_EQ(rig.ReadInt32("encoder_count"), -1200 + 37);
  rig.EncoderSteps(12, -1, Us(50));
  rig.RunFor(Ms(45));
  last = rig.LastTelemetry();
  ASSERT_TRUE(last);
  EXPECT_EQ(last->angle_pulses, -1200 + 37 - 12);
  EXPECT_EQ(rig.ReadInt32("encoder_count"), -1200 + 25);
  EXPECT_EQ(rig.ReadInt32("encoder_errors"), 0);
}

TEST(PendulumFirmware, FullTurnWrapsToTheSameAngleAndCountStaysExact) {
  PendulumRig rig;
  rig.RunUntil(Ms(60));
  rig.EncoderSteps(2400 + 5, -1, Us(25));  // a clockwise turn and a bit: 40k edges/s
  rig.RunFor(Ms(45));
  EXPECT_EQ(rig.ReadInt32("encoder_count"), -1200 - 2405);
  EXPECT_EQ(rig.ReadInt32("encoder_errors"), 0);
  const auto last = rig.LastTelemetry();
  ASSERT_TRUE(last);
  EXPECT_EQ(last->angle_pulses, -1200 - 5 + 2400);  // 1195: folded into [-1200, 1200)
}

TEST(PendulumFirmware, BothChannelsChangingAtOnceIsCountedAsAnError) {
  PendulumRig rig;
  rig.RunUntil(Ms(60));
  // From (1, 1) to (0, 0) in the same cycle: a skipped state, direction unknown.
  rig.avr().DrivePin(PendulumPins::kEncoderPort, PendulumPins::kEncoderA, false);
  rig.avr().DrivePin(PendulumPins::kEncoderPort, PendulumPins::kEncoderB, false);
  rig.RunFor(Ms(1));
  EXPECT_EQ(rig.ReadInt32("encoder_errors"), 1);
  EXPECT_EQ(rig.ReadInt32("encoder_count"), -1200);
}

TEST(PendulumFirmware, EchoOf580usReadsTenCentimetres) {
  PendulumRig rig;
  rig.sonar().SetEchoWidth(Us(580));
  rig.RunUntil(Ms(400));
  int readings = 0;
  for (const auto& t : rig.Telemetry()) {
    if (t.position_cm == 0.0) continue;  // before the first ping
    EXPECT_NEAR(t.position_cm, 10.0, 0.2) << "at " << t.ms << " ms";
    ++readings;
  }
  EXPECT_GE(readings, 15);
  // The HC-SR04's datasheet: a trigger of at least 10 us, at most one ping per 60 ms.
  EXPECT_GE(rig.sonar().last_trigger_high().count, Us(10).count);
  const int pings = rig.sonar().triggers();
  EXPECT_GE(pings, 5);
  EXPECT_LE(pings, int(400 / 60) + 1);
}

TEST(PendulumFirmware, LostEchoesKeepTheLastGoodDistanceAndAreCounted) {
  PendulumRig rig;
  rig.sonar().SetEchoWidth(Us(1160));  // 20 cm at 20 degC is 1166 us; 1160 us -> 19.9 cm
  rig.RunUntil(Ms(200));
  rig.sonar().SetEchoWidth(Cycles{0});
  rig.RunUntil(Ms(700));
  const auto last = rig.LastTelemetry();
  ASSERT_TRUE(last);
  EXPECT_NEAR(last->position_cm, 19.9, 0.2);
  rig.SendLine("st");
  rig.RunFor(Ms(30));
  const auto status = rig.LinesStartingWith("S state=");
  ASSERT_EQ(status.size(), 1u) << rig.text();
  EXPECT_GE(Number(status[0], "ping_failures"), 7);  // 500 ms of silence at one ping per 60 ms
  EXPECT_LE(Number(status[0], "ping_failures"), 9);
}

// For every complete ENA high pulse in [from, to): its width gives the OCR value
// the firmware wrote. The firmware prints telemetry right after an angle
// computation, and between two lines the output only ramps (the integral), so
// the duty must lie between the remapped outputs of the lines on either side
// (+-1 count for rounding); IN1/IN2 must match their sign.
int CheckEnaAgainstTelemetry(const PinRecorder& ena, const PinRecorder& in1, const PinRecorder& in2,
                             const std::vector<TelemetryLine>& telemetry, Cycles from, Cycles to) {
  int checked = 0;
  for (const auto& [rise, fall] : ena.HighPulses(from, to)) {
    std::size_t after = 0;
    while (after < telemetry.size() && telemetry[after].cycle < fall) ++after;
    if (after == 0 || after == telemetry.size()) continue;
    const TelemetryLine& before = telemetry[after - 1];
    const TelemetryLine& next = telemetry[after];
    if (before.state != 'B' || next.state != 'B') continue;
    const double counts = double((fall - rise).count) / double(kPwmCyclesPerCount);
    const int low = std::min(ExpectedPwm(before.output), ExpectedPwm(next.output));
    const int high = std::max(ExpectedPwm(before.output), ExpectedPwm(next.output));
    EXPECT_GE(counts, low - 1.0) << "pulse at cycle " << rise.count << ", outputs " << before.output << ".."
                                 << next.output;
    EXPECT_LE(counts, high + 1.0) << "pulse at cycle " << rise.count << ", outputs " << before.output << ".."
                                  << next.output;
    const Cycles middle{(rise.count + fall.count) / 2};
    EXPECT_EQ(in1.LevelAt(middle), before.output > 0) << "IN1 at cycle " << middle.count;
    EXPECT_EQ(in2.LevelAt(middle), before.output < 0) << "IN2 at cycle " << middle.count;
    ++checked;
  }
  return checked;
}

TEST(PendulumFirmware, HeldNearUprightEnaDutyAndDirectionFollowTheOutput) {
  PendulumRig rig;
  PinRecorder ena(rig.avr(), PendulumPins::kEnaPort, PendulumPins::kEna);
  PinRecorder in1(rig.avr(), PendulumPins::kBridgePort, PendulumPins::kIn1);
  PinRecorder in2(rig.avr(), PendulumPins::kBridgePort, PendulumPins::kIn2);
  rig.sonar().SetEchoWidth(Us(580));  // 10 cm: on the position setpoint
  rig.RunUntil(Ms(100));
  rig.EncoderSteps(1200 + 2, +1, Us(20));  // lifted to +2 pulses (0.3 deg towards the sensor)
  rig.RunUntil(Ms(700));
  const auto caught = rig.LinesStartingWith("# ");
  ASSERT_NE(caught.back().find(" caught"), std::string::npos) << rig.text();
  if (ena.edges().empty() && EmulatorLacksPwm(rig.avr())) {
    GTEST_SKIP() << "emulator has no phase-correct PWM on OC3A yet: " << rig.avr().FidelityErrors().front();
  }
  const Cycles first_check = Ms(450);  // the catch was at ~0.33 s; the output has settled into its ramp
  int negative = CheckEnaAgainstTelemetry(ena, in1, in2, rig.Telemetry(), first_check, Ms(700));
  EXPECT_GE(negative, 100);                   // 250 ms of 2.04 ms periods
  EXPECT_LT(rig.LastTelemetry()->output, 0);  // leaning towards the sensor: drive towards it

  rig.EncoderSteps(5, -1, Us(20));  // now -3 pulses: leaning away from the sensor
  const Cycles moved = rig.avr().cycle();
  rig.RunUntil(Ms(1100));
  const Cycles settled = moved + Ms(25);  // the next telemetry line after the move
  int positive = CheckEnaAgainstTelemetry(ena, in1, in2, rig.Telemetry(), settled, Ms(1100));
  EXPECT_GE(positive, 150);
  EXPECT_GT(rig.LastTelemetry()->output, 0);

  // The waveform itself: Timer3 phase-correct, 16 MHz / 64 / 510 = 490.2 Hz.
  const auto pulses = ena.HighPulses(settled, Ms(1100));
  ASSERT_GE(pulses.size(), 2u);
  EXPECT_EQ((pulses[1].first - pulses[0].first).count, kPwmPeriodCycles);
}

TEST(PendulumFirmware, CommandsChangeTheSetpointAndBadOnesGetAnError) {
  PendulumRig rig;
  rig.RunUntil(Ms(60));
  rig.SendLine("sp 15");
  rig.RunFor(Ms(50));
  EXPECT_EQ(rig.LinesStartingWith("OK sp").size(), 1u) << rig.text();
  EXPECT_DOUBLE_EQ(rig.LastTelemetry()->position_setpoint_cm, 15.0);
  rig.SendLine("sp 99");  // beyond the travel limit
  rig.RunFor(Ms(50));
  EXPECT_EQ(rig.LinesStartingWith("ERR sp").size(), 1u) << rig.text();
  EXPECT_DOUBLE_EQ(rig.LastTelemetry()->position_setpoint_cm, 15.0);
  rig.SendLine("fly to the moon");
  rig.SendLine("ga -1 0 0");
  rig.RunFor(Ms(60));
  EXPECT_EQ(rig.LinesStartingWith("ERR unknown command").size(), 1u) << rig.text();
  EXPECT_EQ(rig.LinesStartingWith("ERR gains must be >= 0").size(), 1u) << rig.text();
  // A line longer than the buffer, sent in pieces the UART's FIFO can take.
  for (int i = 0; i < 3; ++i) {
    avr_irq_t* in = avr_io_getirq(rig.avr().raw(), AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);
    for (int j = 0; j < 40; ++j) avr_raise_irq(in, 'x');
    rig.RunFor(Ms(10));
  }
  rig.SendLine("");
  rig.RunFor(Ms(30));
  EXPECT_EQ(rig.LinesStartingWith("ERR line too long").size(), 1u) << rig.text();
  // Still alive and listening.
  const std::size_t before = rig.Telemetry().size();
  rig.SendLine("ga 25 20 0.2");
  rig.SendLine("st");
  rig.RunFor(Ms(100));
  EXPECT_GT(rig.Telemetry().size(), before + 3);
  const auto status = rig.LinesStartingWith("S angle ");
  ASSERT_EQ(status.size(), 1u) << rig.text();
  EXPECT_DOUBLE_EQ(Number(status[0], "kp"), 25.0);
  EXPECT_DOUBLE_EQ(Number(status[0], "kd"), 0.2);
}

TEST(PendulumFirmware, DisableStopsTheMotorAndEnableRearms) {
  PendulumRig rig;
  PinRecorder ena(rig.avr(), PendulumPins::kEnaPort, PendulumPins::kEna);
  rig.sonar().SetEchoWidth(Us(580));
  rig.RunUntil(Ms(60));
  rig.EncoderSteps(1200 - 10, +1, Us(20));  // -10 pulses: output saturates, ENA steady high
  rig.RunUntil(Ms(500));
  ASSERT_EQ(rig.LastTelemetry()->state, 'B') << rig.text();
  EXPECT_TRUE(ena.LevelAt(rig.avr().cycle()));
  rig.SendLine("dis");
  rig.RunFor(Ms(50));
  EXPECT_EQ(rig.LastTelemetry()->state, 'D');
  EXPECT_EQ(rig.LastTelemetry()->output, 0);
  EXPECT_FALSE(ena.LevelAt(rig.avr().cycle()));
  rig.SendLine("en");
  rig.RunFor(Ms(400));
  EXPECT_EQ(rig.LastTelemetry()->state, 'B');
}

TEST(PendulumFirmware, GivesUpBeyondTheFallAngle) {
  PendulumRig rig;
  rig.sonar().SetEchoWidth(Us(580));
  rig.RunUntil(Ms(60));
  rig.EncoderSteps(1200 + 5, +1, Us(20));
  rig.RunUntil(Ms(400));
  ASSERT_EQ(rig.LastTelemetry()->state, 'B') << rig.text();
  // To 265 pulses (40 deg), well past the 30 deg fall angle: a margin, because until
  // the pull-up fidelity patch a port write while the motor runs can cost a count.
  rig.EncoderSteps(260, +1, Us(20));
  rig.RunFor(Ms(50));
  EXPECT_EQ(rig.LinesStartingWith("# ").back().find(" fell") != std::string::npos, true) << rig.text();
  EXPECT_EQ(rig.LastTelemetry()->state, 'W');
  EXPECT_EQ(rig.LastTelemetry()->output, 0);
}

// The counter must equal the edges sent while the firmware rewrites PORTE/DDRE
// (analogWrite on PE3, its neighbour) at every change of the motor command.
TEST(PendulumFirmware, EncoderCountStaysExactWhileTheMotorIsDriven) {
  PendulumRig rig;
  rig.sonar().SetEchoWidth(Us(580));
  rig.RunUntil(Ms(60));
  rig.EncoderSteps(1200 + 3, +1, Us(20));
  rig.RunUntil(Ms(400));
  ASSERT_EQ(rig.LastTelemetry()->state, 'B') << rig.text();
  int sent = 3;
  for (int i = 0; i < 100; ++i) {  // +-3 counts about upright, 1 ms apart, for 0.6 s
    const int direction = (i / 3) % 2 == 0 ? -1 : +1;
    rig.EncoderSteps(1, direction, Ms(1));
    rig.RunFor(Ms(5));
    sent += direction;
  }
  if (const int overrides = rig.DrivenInputOverrides(); overrides > 0) {
    GTEST_SKIP() << "emulator let a pull-up override the driven encoder inputs " << overrides
                 << " times (port writes re-apply pull-ups: fidelity patch pending); firmware count "
                 << rig.ReadInt32("encoder_count") << ", sent " << sent;
  }
  EXPECT_EQ(rig.ReadInt32("encoder_count"), sent);
  EXPECT_EQ(rig.ReadInt32("encoder_errors"), 0);
}

// Measurements for the closing note: printed, and bounded by what the design needs.

struct PeriodStats {
  std::size_t samples = 0;
  double mean_ms = 0, min_ms = 0, max_ms = 0;
};

// Samples the firmware's own angle-computation counter every 10 us while the
// encoder jitters by one count every 0.5 ms (so the ISRs keep running).
PeriodStats MeasureAnglePeriods(PendulumRig& rig, Cycles duration) {
  std::vector<Cycles> computes;
  std::int32_t last = rig.ReadInt32("angle_compute_count");
  const Cycles end = rig.avr().cycle() + duration;
  int jitter = 0;
  for (Cycles t = rig.avr().cycle(); t < end; t += Us(10)) {
    rig.RunUntil(t);
    if ((t.count / Us(500).count) % 2 != std::uint64_t(jitter)) {
      rig.EncoderStep(jitter ? -1 : +1);
      jitter ^= 1;
    }
    const std::int32_t now = rig.ReadInt32("angle_compute_count");
    if (now != last) computes.push_back(t);
    last = now;
  }
  PeriodStats stats;
  std::vector<double> periods_ms;
  for (std::size_t i = 1; i < computes.size(); ++i) {
    periods_ms.push_back(ToSeconds(computes[i] - computes[i - 1], kFcpuHz) * 1e3);
  }
  if (periods_ms.empty()) return stats;
  stats.samples = periods_ms.size();
  stats.mean_ms = std::accumulate(periods_ms.begin(), periods_ms.end(), 0.0) / double(periods_ms.size());
  stats.max_ms = *std::max_element(periods_ms.begin(), periods_ms.end());
  stats.min_ms = *std::min_element(periods_ms.begin(), periods_ms.end());
  return stats;
}

std::ostream& operator<<(std::ostream& out, const PeriodStats& s) {
  return out << "mean " << s.mean_ms << " ms, min " << s.min_ms << " ms, max " << s.max_ms << " ms over " << s.samples
             << " periods";
}

void Balance(PendulumRig& rig, Cycles echo) {
  rig.sonar().SetEchoWidth(echo);
  rig.RunUntil(Ms(60));
  rig.EncoderSteps(1200 + 3, +1, Us(20));
  rig.RunUntil(Ms(400));
  ASSERT_EQ(rig.LastTelemetry()->state, 'B') << rig.text();
}

TEST(PendulumFirmwareTiming, IsrDurationsAndAngleLoopPeriodWhileBalancing) {
  PendulumRig rig;
  IsrProfile isr(rig.avr());
  Balance(rig, Us(1160));  // 20 cm: a longer blocking pulseIn than at 10 cm
  const PeriodStats periods = MeasureAnglePeriods(rig, Ms(1000));
  ASSERT_EQ(rig.LastTelemetry()->state, 'B') << rig.text();
  std::cout << "angle loop period, echoes of 1160 us: " << periods << "\n";
  ASSERT_GE(periods.samples, 150u);
  EXPECT_NEAR(periods.mean_ms, 5.0, 0.15);  // PID_v1 gating on millis(): 5 ms on average
  EXPECT_LT(periods.max_ms, 6.5);           // the blocking ping and the prints fit between samples

  struct Named {
    int vector;
    const char* name;
  };
  for (Named v : {Named{5, "INT4 (encoder A)"}, Named{6, "INT5 (encoder B)"}, Named{23, "TIMER0_OVF (millis)"},
                  Named{25, "USART0_RX"}, Named{26, "USART0_UDRE"}}) {
    const VectorStats& s = isr.vector(v.vector);
    std::cout << v.name << ": " << s.count << " runs, max " << s.max_cycles << " cycles, mean "
              << (s.count ? double(s.total_cycles) / double(s.count) : 0.0) << " cycles\n";
  }
  // The encoder ISR must be far shorter than the fastest edge spacing it must
  // survive: a pendulum falling through bottom at ~12 rad/s gives 4.7k edges/s (210 us).
  EXPECT_GT(isr.vector(5).count, 100u);
  EXPECT_GT(isr.vector(6).count, 100u);
  EXPECT_LT(isr.vector(5).max_cycles, 200u);
  EXPECT_LT(isr.vector(6).max_cycles, 200u);
}

TEST(PendulumFirmwareTiming, LostEchoesDelayAnAngleSampleByAtMostTheTimeout) {
  PendulumRig rig;
  Balance(rig, Us(580));
  rig.sonar().SetEchoWidth(Cycles{0});
  const int triggers_before = rig.sonar().triggers();
  // 8 pings go unanswered in 0.5 s: fewer than the 10 that stop the controller.
  const PeriodStats periods = MeasureAnglePeriods(rig, Ms(500));
  EXPECT_GE(rig.sonar().triggers() - triggers_before, 7);
  ASSERT_EQ(rig.LastTelemetry()->state, 'B') << rig.text();
  std::cout << "angle loop period, no echoes: " << periods << "\n";
  EXPECT_LT(periods.max_ms, 5.0 + 5.0 + 0.5);  // sample time + pulseIn timeout + slack
}

}  // namespace
}  // namespace cosim::test
