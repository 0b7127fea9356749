// What one 10 us cosim quantum costs in the plant: Advance() with each input
// mode, plus the encoder's edge search and one interpolation, as an engine
// stepping every quantum would call them; and, amortised per quantum, the
// plant as the engine really drives it (planned ahead, cut at PWM edges).
// Compare with the emulator's cost of 160 cycles.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "cosim/avr.h"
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

// The plant as the cosim engine drives it (engine.h): planned up to 64 quanta
// ahead on the pins' present levels, cut and re-planned at the end of each quantum
// in which the firmware's 490 Hz ENA PWM (Timer3 phase-correct, 204 quanta a
// period) changed, with the encoder's edges searched over every new plan.
// One iteration is one PWM period at duty 0.4, reversing every 20 ms; the
// counter is the cost per 10 us of simulated time. (The engine also ends a
// plan at every 1 ms sample; this leaves that out, so it is a lower bound.)
void BM_PlannedQuanta_PaperPwm(benchmark::State& state) {
  constexpr int kPeriodQuanta = 204;
  constexpr int kHighQuanta = 82;  // duty 0.4
  constexpr long kPlanAheadQuanta = 64;  // EngineOptions::plan_ahead_quanta
  long plan_quanta = kPlanAheadQuanta;  // shortened after a cut, as the engine does
  plant::PlantParams params = plant::Table1();
  params.friction = plant::RigFriction();
  plant::Plant p(params, Swinging());
  plant::Encoder enc(plant::EncoderParams{});
  plant::EncoderEdges edges;
  long period = 0;
  long plan_start = 0, plan_end = 0;  // in quanta
  long total_edges = 0;
  const auto duty_of = [&](long q) {
    const long phase = q % kPeriodQuanta;
    // The edge quanta carry a fraction, the rest a whole level.
    if (phase == 0 || phase == kHighQuanta) return 0.5;
    return phase < kHighQuanta ? 1.0 : 0.0;
  };
  for (auto _ : state) {
    const long first = period * kPeriodQuanta;
    const bool forward = (period++ * kPeriodQuanta / 2000) % 2 == 0;
    for (long q = first; q < first + kPeriodQuanta; ++q) {
      const bool changed_before = duty_of(q - 1) != 0.0 && duty_of(q - 1) != 1.0;
      if (q != plan_end && !changed_before) continue;  // no wake here
      if (q < plan_end) {
        p.RewindTo(double(q - plan_start) * kQuantum_s);
        plan_quanta = std::max(1L, std::min(plan_quanta, q - plan_start));
      } else {
        plan_quanta = std::min(kPlanAheadQuanta, 2 * plan_quanta);
      }
      const double measured = duty_of(q - 1);
      const double held = (q % kPeriodQuanta) < kHighQuanta ? 1.0 : 0.0;
      if (measured == held || plan_quanta == 1) {
        p.Advance(double(plan_quanta) * kQuantum_s, plant::AverageBridge{measured, forward, !forward});
      } else {
        p.Advance(kQuantum_s, plant::AverageBridge{measured, forward, !forward});
        p.Continue(double(plan_quanta - 1) * kQuantum_s, plant::AverageBridge{held, forward, !forward});
      }
      enc.CountChangesInStep(p.last_step(), edges);
      total_edges += long(edges.size);
      plan_start = q;
      plan_end = q + plan_quanta;
    }
    benchmark::DoNotOptimize(p.state_vector());
  }
  benchmark::DoNotOptimize(total_edges);
  state.counters["per_10us_quantum"] = benchmark::Counter(double(kPeriodQuanta) * double(state.iterations()),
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
