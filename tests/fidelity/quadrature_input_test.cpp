// A quadrature encoder on INT4/INT5 with INPUT_PULLUP, CHANGE interrupts and
// digitalRead() decoding, while analogWrite() runs on PE3 of the same port
// (fixture quadrature_input). The driven inputs must keep the encoder's
// levels whatever the pull-ups do (13.2.1 "Configuring the Pin"; a pull-up
// is 20-50 kOhm), so every edge gives exactly one interrupt: the count is
// exact at every rate the ISR has time for, and drops only beyond that.
#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>

#include "cosim/avr.h"
#include "fixture_path.h"
#include "simavr_probes/atmega2560.h"
#include "simavr_probes/pin_edges.h"
#include "simavr_probes/quadrature_source.h"
#include "simavr_probes/serial_query.h"
#include "simavr_probes/uart_tx_log.h"

namespace cosim::fidelity {
namespace {

using simavr_probes::PinEdgeRecorder;

using simavr_probes::atmega2560::kFcpuHz;
constexpr Cycles kBoot{50 * 16'000};
constexpr std::uint64_t kAnswerTimeoutCycles = 20 * 16'000;

class EncoderBench {
 public:
  EncoderBench() : avr_(test::FixtureElf("quadrature_input")), uart_(avr_.raw()), encoder_(avr_.raw(), 'E', 4, 5) {
    avr_.RunUntil(kBoot);
  }

  long Count() {
    const std::optional<std::string> answer = simavr_probes::AskSerial(avr_.raw(), uart_, '?', kAnswerTimeoutCycles);
    if (!answer) {
      ADD_FAILURE() << "the sketch did not answer '?'";
      return 0;
    }
    return std::strtol(answer->c_str(), nullptr, 10);
  }

  // Turns the shaft 2/3 of `edges` forward and 1/3 back at `edges_per_s`;
  // returns how far the count moved.
  long Turn(long edges, long edges_per_s) {
    const long before = Count();
    const long forward = edges * 2 / 3;
    const std::uint64_t interval = kFcpuHz / std::uint64_t(edges_per_s);
    encoder_.Move(forward, edges - forward, interval);
    avr_.RunUntil(avr_.cycle() + Cycles{interval * std::uint64_t(edges + 1) + 16'000});
    EXPECT_TRUE(encoder_.idle());
    return Count() - before;
  }

  static long NetEdges(long edges) { return edges * 2 / 3 - (edges - edges * 2 / 3); }

  Avr& avr() { return avr_; }

 private:
  Avr avr_;
  simavr_probes::UartTxLog uart_;
  simavr_probes::QuadratureSource encoder_;
};

long EdgesFor(long edges_per_s) { return std::max(300L, edges_per_s / 20); }

TEST(QuadratureInput, CountIsExactAtRatesTheIsrCanService) {
  EncoderBench bench;
  // well below the ~40k edges/s a digitalRead() ISR pair manages at 16 MHz
  for (long rate : {1000L, 2000L, 5000L, 10000L, 20000L}) {
    const long edges = EdgesFor(rate);
    EXPECT_EQ(bench.Turn(edges, rate), EncoderBench::NetEdges(edges)) << rate << " edges/s";
  }
  EXPECT_TRUE(bench.avr().FidelityErrors().empty()) << bench.avr().FidelityErrors().front();
}

// Both inputs held low by the encoder while the sketch rewrites PORTE (and
// DDRE) thousands of times with the pull-ups enabled: no edge, no interrupt.
TEST(QuadratureInput, PortWritesNeitherRaiseHeldInputsNorInterrupt) {
  EncoderBench bench;
  PinEdgeRecorder a(bench.avr().raw(), 'E', 4);
  PinEdgeRecorder b(bench.avr().raw(), 'E', 5);
  const long before = bench.Count();
  bench.avr().RunUntil(bench.avr().cycle() + Cycles{100 * 16'000});
  EXPECT_EQ(bench.Count(), before);
  EXPECT_TRUE(a.edges().empty());
  EXPECT_TRUE(b.edges().empty());
  EXPECT_FALSE(a.initial_level());
  EXPECT_FALSE(b.initial_level());
}

// Above some rate the next edge arrives before the ISR of the last one has
// read the pins, and counts are lost. Finds that rate (to 1000 edges/s) and
// reports it; it must lie between the rates proven exact above and the
// 100k edges/s (160 cycles apart) that no digitalRead() pair can follow.
TEST(QuadratureInput, LossBeginsWhenEdgesOutrunTheIsr) {
  EncoderBench bench;
  long last_exact = 20000;
  long first_loss = 0;
  for (long rate = 25000; rate <= 100000 && first_loss == 0; rate += 5000) {
    const long edges = EdgesFor(rate);
    if (bench.Turn(edges, rate) == EncoderBench::NetEdges(edges))
      last_exact = rate;
    else
      first_loss = rate;
  }
  ASSERT_NE(first_loss, 0) << "no loss even at 100k edges/s";
  for (long rate = last_exact + 1000; rate < first_loss; rate += 1000) {
    const long edges = EdgesFor(rate);
    if (bench.Turn(edges, rate) != EncoderBench::NetEdges(edges)) {
      first_loss = rate;
      break;
    }
  }
  std::cout << "[ quadrature ] counts lost from " << first_loss << " edges/s (exact at " << first_loss - 1000 << ")\n";
  RecordProperty("loss_begins_edges_per_s", std::to_string(first_loss));
}

}  // namespace
}  // namespace cosim::fidelity
