// The waveform generation modes Arduino's init() does not use (fixture
// timer_modes sets one per timer): frequency and duty of every output
// against the formulas of the ATmega2560 datasheet (Tables 16-8, 17-2,
// 20-8; 17.9.3 fast PWM, 17.9.4 phase correct, 17.9.5 phase and frequency
// correct, 16.7.2 CTC), and the steady levels of OCR = TOP / BOTTOM.
#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "cosim/avr.h"
#include "fixture_path.h"
#include "simavr_probes/atmega2560.h"
#include "simavr_probes/pin_edges.h"
#include "simavr_probes/pin_waveform.h"

namespace cosim::fidelity {
namespace {

using namespace simavr_probes;

using simavr_probes::atmega2560::kFcpuHz;

// f = f_clk / (N * (TOP + 1))
constexpr double FastPwmHz(int n, int top) { return kFcpuHz / (double(n) * (top + 1)); }
// f = f_clk / (2 * N * TOP), phase correct and phase and frequency correct
constexpr double DualSlopeHz(int n, int top) { return kFcpuHz / (2.0 * n * top); }
// CTC with toggle: f = f_clk / (2 * N * (1 + OCRnA))
constexpr double CtcToggleHz(int n, int top) { return kFcpuHz / (2.0 * n * (top + 1)); }

struct Output {
  const char* what;
  char port;
  int bit;
  double frequency_hz;   // 0: a steady level
  double duty_or_level;  // duty, or the steady level (0/1)
};

// The register values of firmware/fixtures/timer_modes/timer_modes.ino.
constexpr std::array<Output, 15> kOutputs = {{
    {"T0 mode 7, OC0B non-inverting", 'G', 5, FastPwmHz(64, 99), (24 + 1) / 100.0},
    {"T1 mode 14, OC1A toggle", 'B', 5, FastPwmHz(8, 1999) / 2, 0.5},
    {"T1 mode 14, OC1B non-inverting", 'B', 6, FastPwmHz(8, 1999), (500 + 1) / 2000.0},
    {"T1 mode 14, OC1C inverting", 'B', 7, FastPwmHz(8, 1999), 1 - (1000 + 1) / 2000.0},
    {"T2 mode 2 (CTC), OC2A toggle", 'B', 4, CtcToggleHz(8, 99), 0.5},
    {"T2 mode 2 (CTC), OC2B toggle", 'H', 6, CtcToggleHz(8, 99), 0.5},
    {"T3 mode 8, OC3A non-inverting", 'E', 3, DualSlopeHz(8, 1000), 250 / 1000.0},
    {"T3 mode 8, OC3B inverting", 'E', 4, DualSlopeHz(8, 1000), 1 - 600 / 1000.0},
    {"T3 mode 8, OC3C = TOP", 'E', 5, 0, 1},
    {"T4 mode 11, OC4A toggle at TOP", 'H', 3, DualSlopeHz(1, 400) / 2, 0.5},
    {"T4 mode 11, OC4B non-inverting", 'H', 4, DualSlopeHz(1, 400), 100 / 400.0},
    {"T4 mode 11, OC4C = BOTTOM", 'H', 5, 0, 0},
    {"T5 mode 3, OC5A inverting", 'L', 3, DualSlopeHz(1, 0x3FF), 1 - 256.0 / 0x3FF},
    {"T5 mode 3, OC5B = TOP", 'L', 4, 0, 1},
    {"T5 mode 3, OC5C = BOTTOM", 'L', 5, 0, 0},
}};

TEST(TimerModes, EveryOutputMatchesTheDatasheetFormula) {
  Avr avr(test::FixtureElf("timer_modes"));
  std::vector<std::unique_ptr<PinEdgeRecorder>> pins;
  for (const Output& o : kOutputs) pins.push_back(std::make_unique<PinEdgeRecorder>(avr.raw(), o.port, o.bit));
  const Cycles begin{5 * 16'000};
  const Cycles end{25 * 16'000};
  avr.RunUntil(end);

  for (std::size_t i = 0; i < kOutputs.size(); ++i) {
    const Output& o = kOutputs[i];
    SCOPED_TRACE(o.what);
    ASSERT_TRUE(pins[i]->complete());
    if (o.frequency_hz == 0) {
      EXPECT_TRUE(EdgesIn(*pins[i], begin.count, end.count).empty());
      EXPECT_EQ(LevelAt(*pins[i], begin.count), o.duty_or_level == 1);
      continue;
    }
    const std::optional<PwmMeasurement> measured = MeasurePwm(*pins[i], begin.count, end.count);
    ASSERT_TRUE(measured.has_value()) << "no waveform";
    EXPECT_NEAR(kFcpuHz / measured->period_cycles, o.frequency_hz, o.frequency_hz * 1e-3);
    // an edge shows at the end of the instruction in progress (up to 2 cycles
    // in this idle loop), at most 0.5% of the shortest period here (800 cycles)
    EXPECT_NEAR(measured->duty, o.duty_or_level, 0.005);
  }
  EXPECT_TRUE(avr.FidelityErrors().empty()) << avr.FidelityErrors().front();
}

}  // namespace
}  // namespace cosim::fidelity
