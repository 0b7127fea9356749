// What one 10 us cosim quantum costs in the plant: Advance() with each input
// mode, plus the encoder's edge search and one interpolation, as an engine
// stepping every quantum would call them; and, amortised per quantum, the
// plant as the engine really drives it (planned ahead, cut at PWM edges).
// Compare with the emulator's cost of 160 cycles.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "cosim/avr.h"
#include "cosim/edge_predictor.h"
#include "fixture_path.h"
#include "plant/encoder.h"
#include "plant/plant.h"

namespace {

constexpr double kQuantum_s = 10e-6;
constexpr int kHalfPeriodSteps = 2000;  // reverse every 20 ms so the cart stays on the rail

plant::State Swinging() {
  plant::State s = plant::HangingAtRest(0.2);
  s.theta_rad += 0.5;
  return s;
}

void BM_PlantStep_AverageBridge(benchmark::State& state) {
  plant::Plant p(plant::Table1(), Swinging());
  long i = 0;
  for (auto _ : state) {
    const bool forward = (i++ / kHalfPeriodSteps) % 2 == 0;
    p.Advance(kQuantum_s, plant::AverageBridge{0.6, forward, !forward});
    benchmark::DoNotOptimize(p.state_vector());
  }
}
BENCHMARK(BM_PlantStep_AverageBridge);

void BM_PlantStep_PinSequence(benchmark::State& state) {
  // The worst quantum of ENA PWM: the pin changes inside it.
  plant::Plant p(plant::Table1(), Swinging());
  long i = 0;
  for (auto _ : state) {
    const bool forward = (i++ / kHalfPeriodSteps) % 2 == 0;
    plant::PinSequence seq(plant::BridgePins{true, forward, !forward});
    seq.Add(3.125e-6, plant::BridgePins{false, forward, !forward});
    p.Advance(kQuantum_s, seq);
    benchmark::DoNotOptimize(p.state_vector());
  }
}
BENCHMARK(BM_PlantStep_PinSequence);

void BM_PlantStep_IdealForce(benchmark::State& state) {
  plant::Plant p(plant::Table1(), Swinging());
  long i = 0;
  for (auto _ : state) {
    const double force_n = (i++ / kHalfPeriodSteps) % 2 == 0 ? 2.0 : -2.0;
    p.Advance(kQuantum_s, plant::IdealForce{force_n});
    benchmark::DoNotOptimize(p.state_vector());
  }
}
BENCHMARK(BM_PlantStep_IdealForce);

// A full quantum as the engine does it: Advance, encoder edges, one sonar-time lookup.
void BM_Quantum_AdvanceEncoderStateAt(benchmark::State& state) {
  plant::Plant p(plant::Table1(), Swinging());
  plant::Encoder enc(plant::EncoderParams{});
  plant::EncoderEdges edges;
  long i = 0;
  for (auto _ : state) {
    const bool forward = (i++ / kHalfPeriodSteps) % 2 == 0;
    p.Advance(kQuantum_s, plant::AverageBridge{0.6, forward, !forward});
    enc.CountChangesInStep(p.last_step(), edges);
    benchmark::DoNotOptimize(edges.size);
    benchmark::DoNotOptimize(p.StateAt(4.3e-6).cart_pos_m);
  }
}
BENCHMARK(BM_Quantum_AdvanceEncoderStateAt);

// The plant as the cosim engine drives it (engine.cpp, Engine::Plan): planned
// ahead on the pins' present levels up to 128 quanta, to the next 1 ms sample,
// or to the end of the quantum the next PWM edge is expected in (the engine's
// EdgePredictor, fed the edges at their cycles), with the encoder's edges
// searched over every plan. A plan that an edge cuts short is rewound and
// re-planned as in Engine::CutPlan; the 490 Hz ENA PWM here (Timer3
// phase-correct, 32 640 cycles, 204 quanta a period) is a timer's, so its
// edges come where predicted. One iteration is one PWM period at duty 0.4,
// reversing every 20 ms; the counter is the cost per 10 us of simulated time.
void BM_PlannedQuanta_PaperPwm(benchmark::State& state) {
  constexpr long kQuantumCycles = 160;
  constexpr long kPeriodCycles = 32'640;
  constexpr long kHighCycles = 13'056;  // duty 0.4
  constexpr long kEdgeOffsetCycles = 37;  // where the period starts inside its first quantum
  constexpr long kPlanAheadQuanta = 128;  // EngineOptions::plan_ahead_quanta
  constexpr long kSampleQuanta = 100;     // 1 ms
  long plan_quanta = kPlanAheadQuanta;    // shortened after a cut, as the engine does
  plant::PlantParams params = plant::Table1();
  params.friction = plant::RigFriction();
  plant::Plant p(params, Swinging());
  plant::Encoder enc(plant::EncoderParams{});
  plant::EncoderEdges edges;
  cosim::EdgePredictor predictor;
  long period = 0;
  long q = 1;                         // the latest wake, a quantum boundary
  long plan_start = 1, plan_end = 1;  // in quanta; the first wake plans
  long edge = 0;                      // the next edge: rises even, falls odd
  long total_edges = 0;
  const auto edge_cycle = [&](long n) { return (n / 2) * kPeriodCycles + kEdgeOffsetCycles + (n % 2) * kHighCycles; };
  const auto duty_in = [&](long quantum) {  // ENA high time over a quantum / its length
    const long a = quantum * kQuantumCycles, b = a + kQuantumCycles;
    const long k = (a - kEdgeOffsetCycles) / kPeriodCycles;
    long high = 0;
    for (long rise : {(k - 1) * kPeriodCycles, k * kPeriodCycles, (k + 1) * kPeriodCycles}) {
      rise += kEdgeOffsetCycles;
      high += std::max(0L, std::min(b, rise + kHighCycles) - std::max(a, rise));
    }
    return double(high) / double(kQuantumCycles);
  };
  for (auto _ : state) {
    const long period_end_quanta = (++period * kPeriodCycles) / kQuantumCycles;
    while (q < period_end_quanta) {
      // The emulator runs to the next wake: the plan's end, or the end of
      // the quantum in which the next edge falls, if that is sooner.
      const long edge_wake = edge_cycle(edge) / kQuantumCycles + 1;
      q = std::min(plan_end, edge_wake);
      for (; edge_cycle(edge) < q * kQuantumCycles; ++edge) predictor.Record(cosim::Cycles{std::uint64_t(edge_cycle(edge))});
      if (q < plan_end) {
        p.RewindTo(double(q - plan_start) * kQuantum_s);
        plan_quanta = std::max(1L, std::min(plan_quanta, q - plan_start));
      } else {
        plan_quanta = std::min(kPlanAheadQuanta, 2 * plan_quanta);
      }
      long horizon = q + plan_quanta;
      if (const auto next = predictor.Next()) {
        const long edge_quantum_end = long(next->count) / kQuantumCycles + 1;
        if (edge_quantum_end > q) {
          horizon = std::min(q + kPlanAheadQuanta, edge_quantum_end);
        } else if (q - edge_quantum_end < 2) {
          horizon = q + 1;
        }
      }
      horizon = std::min(horizon, (q / kSampleQuanta + 1) * kSampleQuanta);
      const bool forward = (q / 2000) % 2 == 0;
      const double measured = duty_in(q - 1);
      const double held = edge % 2 == 1 ? 1.0 : 0.0;  // high between a rise and the fall after it
      if (measured == held || horizon == q + 1) {
        p.Advance(double(horizon - q) * kQuantum_s, plant::AverageBridge{measured, forward, !forward});
      } else {
        p.Advance(kQuantum_s, plant::AverageBridge{measured, forward, !forward});
        p.Continue(double(horizon - q - 1) * kQuantum_s, plant::AverageBridge{held, forward, !forward});
      }
      enc.CountChangesInStep(p.last_step(), edges);
      total_edges += long(edges.size);
      plan_start = q;
      plan_end = horizon;
    }
    benchmark::DoNotOptimize(p.state_vector());
  }
  benchmark::DoNotOptimize(total_edges);
  state.counters["per_10us_quantum"] = benchmark::Counter(double(kPeriodCycles / kQuantumCycles) * double(state.iterations()),
                                                          benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PlannedQuanta_PaperPwm);

// The other side of the ratio, in the same run: what the patched emulator
// spends on 10 us (160 cycles) of the paper's firmware with no parts
// attached. Run a millisecond per iteration, as simavr runs between the
// engine's wakes, and counted per quantum (a RunUntil per 160 cycles would
// add its own timer to every quantum). The plant's share of a simulated
// second is BM_PlannedQuanta_... / this, both per_10us_quantum.
void BM_Emulator_PaperFirmware(benchmark::State& state) {
  cosim::Avr avr(cosim::test::FirmwareFile("pendulum/pendulum_firmware.elf"));
  avr.RunUntil(cosim::Cycles{16'000'000 / 10});  // past setup()
  for (auto _ : state) {
    avr.RunUntil(avr.cycle() + cosim::Cycles{16'000});
  }
  state.counters["emulated_MHz"] =
      benchmark::Counter(16'000.0 * double(state.iterations()) / 1e6, benchmark::Counter::kIsRate);
  state.counters["per_10us_quantum"] = benchmark::Counter(100.0 * double(state.iterations()),
                                                          benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Emulator_PaperFirmware);

}  // namespace

BENCHMARK_MAIN();
