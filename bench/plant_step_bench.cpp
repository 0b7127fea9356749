// What one 10 us cosim quantum costs in the plant: Advance() with each input
// mode, plus the encoder's edge search and one interpolation, as an engine
// stepping every quantum would call them; and, amortised per quantum, the
// plant as the engine really drives it (planned ahead to the next PWM edge).
// Compare with the emulator's cost of 160 cycles: BM_PlantShareOfEmulator
// measures that ratio in one run, the two taking turns.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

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
// ahead on the pins' present levels up to 100 quanta (samples end no plan),
// or to the end of the quantum the next PWM edge is expected in (the engine's
// EdgePredictor, fed the edges at their cycles), with the encoder's edges
// searched over every plan. A plan that an edge cuts short is rewound and
// re-planned as in Engine::CutPlan; the 490 Hz ENA PWM here (Timer3
// phase-correct, 32 640 cycles, 204 quanta a period) is a timer's, so its
// edges come where predicted. Duty 0.4, reversing every 20 ms.
class PlannedPwmDrive {
 public:
  static constexpr long kQuantumCycles = 160;
  static constexpr long kPeriodCycles = 32'640;

  PlannedPwmDrive() : p_(Params(), Swinging()), enc_(plant::EncoderParams{}) {}

  // The plant through one more PWM period of simulated time.
  void RunPeriod() {
    const long period_end_quanta = (++period_ * kPeriodCycles) / kQuantumCycles;
    while (q_ < period_end_quanta) {
      // The emulator runs to the next wake: the plan's end, or the end of
      // the quantum in which the next edge falls, if that is sooner.
      const long edge_wake = EdgeCycle(edge_) / kQuantumCycles + 1;
      q_ = std::min(plan_end_, edge_wake);
      for (; EdgeCycle(edge_) < q_ * kQuantumCycles; ++edge_) {
        predictor_.Record(cosim::Cycles{std::uint64_t(EdgeCycle(edge_))});
      }
      if (q_ < plan_end_) {
        p_.RewindTo(double(q_ - plan_start_) * kQuantum_s);
        plan_quanta_ = std::max(1L, std::min(plan_quanta_, q_ - plan_start_));
      } else {
        plan_quanta_ = std::min(kPlanAheadQuanta, 2 * plan_quanta_);
      }
      long horizon = q_ + plan_quanta_;
      if (const auto next = predictor_.Next()) {
        const long edge_quantum_end = long(next->count) / kQuantumCycles + 1;
        if (edge_quantum_end > q_) {
          horizon = std::min(q_ + kPlanAheadQuanta, edge_quantum_end);
        } else if (q_ - edge_quantum_end < 2) {
          horizon = q_ + 1;
        }
      }
      const bool forward = (q_ / 2000) % 2 == 0;
      const double measured = DutyIn(q_ - 1);
      const double held = edge_ % 2 == 1 ? 1.0 : 0.0;  // high between a rise and the fall after it
      if (measured == held || horizon == q_ + 1) {
        p_.Advance(double(horizon - q_) * kQuantum_s, plant::AverageBridge{measured, forward, !forward});
      } else {
        p_.Advance(kQuantum_s, plant::AverageBridge{measured, forward, !forward});
        p_.Continue(double(horizon - q_ - 1) * kQuantum_s, plant::AverageBridge{held, forward, !forward});
      }
      enc_.CountChangesInStep(p_.last_step(), edges_);
      total_edges_ += long(edges_.size);
      plan_start_ = q_;
      plan_end_ = horizon;
    }
    benchmark::DoNotOptimize(p_.state_vector());
    benchmark::DoNotOptimize(total_edges_);
  }

 private:
  static constexpr long kHighCycles = 13'056;    // duty 0.4
  static constexpr long kEdgeOffsetCycles = 37;  // where the period starts inside its first quantum
  static constexpr long kPlanAheadQuanta = 100;  // EngineOptions::plan_ahead_quanta

  static plant::PlantParams Params() {
    plant::PlantParams params = plant::Table1();
    params.friction = plant::RigFriction();
    return params;
  }
  static long EdgeCycle(long n) {  // rises even, falls odd
    return (n / 2) * kPeriodCycles + kEdgeOffsetCycles + (n % 2) * kHighCycles;
  }
  static double DutyIn(long quantum) {  // ENA high time over a quantum / its length
    const long a = quantum * kQuantumCycles, b = a + kQuantumCycles;
    const long k = (a - kEdgeOffsetCycles) / kPeriodCycles;
    long high = 0;
    for (long rise : {(k - 1) * kPeriodCycles, k * kPeriodCycles, (k + 1) * kPeriodCycles}) {
      rise += kEdgeOffsetCycles;
      high += std::max(0L, std::min(b, rise + kHighCycles) - std::max(a, rise));
    }
    return double(high) / double(kQuantumCycles);
  }

  plant::Plant p_;
  plant::Encoder enc_;
  plant::EncoderEdges edges_;
  cosim::EdgePredictor predictor_;
  long plan_quanta_ = kPlanAheadQuanta;  // shortened after a cut, as the engine does
  long period_ = 0;
  long q_ = 1;                          // the latest wake, a quantum boundary
  long plan_start_ = 1, plan_end_ = 1;  // in quanta; the first wake plans
  long edge_ = 0;                       // the next edge
  long total_edges_ = 0;
};

std::filesystem::path PaperFirmware() { return cosim::test::FirmwareFile("pendulum/pendulum_firmware.elf"); }
constexpr cosim::Cycles kPastSetup{16'000'000 / 10};

// One iteration is one PWM period; the counter is the cost per 10 us of
// simulated time.
void BM_PlannedQuanta_PaperPwm(benchmark::State& state) {
  PlannedPwmDrive drive;
  for (auto _ : state) drive.RunPeriod();
  state.counters["per_10us_quantum"] = benchmark::Counter(
      double(PlannedPwmDrive::kPeriodCycles / PlannedPwmDrive::kQuantumCycles) * double(state.iterations()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PlannedQuanta_PaperPwm);

// What the patched emulator spends on 10 us (160 cycles) of the paper's
// firmware with no parts attached. Run a millisecond per iteration, as simavr
// runs between the engine's wakes, and counted per quantum (a RunUntil per
// 160 cycles would add its own timer to every quantum).
void BM_Emulator_PaperFirmware(benchmark::State& state) {
  cosim::Avr avr(PaperFirmware());
  avr.RunUntil(kPastSetup);
  for (auto _ : state) {
    avr.RunUntil(avr.cycle() + cosim::Cycles{16'000});
  }
  state.counters["emulated_MHz"] =
      benchmark::Counter(16'000.0 * double(state.iterations()) / 1e6, benchmark::Counter::kIsRate);
  state.counters["per_10us_quantum"] =
      benchmark::Counter(100.0 * double(state.iterations()), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Emulator_PaperFirmware);

// The target's ratio, measured in one run: the emulator and the planned plant
// take turns over the same simulated time (ten PWM periods, 20.4 ms, each),
// so that the shared machine's changes of speed fall on both alike.
// plant_share_percent = plant time / emulator time for equal simulated time.
void BM_PlantShareOfEmulator(benchmark::State& state) {
  constexpr int kPeriodsPerTurn = 10;
  cosim::Avr avr(PaperFirmware());
  avr.RunUntil(kPastSetup);
  PlannedPwmDrive drive;
  std::chrono::steady_clock::duration emulator{}, plant_time{};
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    avr.RunUntil(avr.cycle() + cosim::Cycles{std::uint64_t(kPeriodsPerTurn * PlannedPwmDrive::kPeriodCycles)});
    const auto t1 = std::chrono::steady_clock::now();
    for (int k = 0; k < kPeriodsPerTurn; ++k) drive.RunPeriod();
    const auto t2 = std::chrono::steady_clock::now();
    emulator += t1 - t0;
    plant_time += t2 - t1;
  }
  const double emulator_s = std::chrono::duration<double>(emulator).count();
  const double plant_s = std::chrono::duration<double>(plant_time).count();
  const double simulated_s = double(state.iterations()) * kPeriodsPerTurn * PlannedPwmDrive::kPeriodCycles / 16e6;
  state.counters["plant_share_percent"] = 100.0 * plant_s / emulator_s;
  state.counters["plant_ns_per_10us"] = plant_s / simulated_s * 1e9 * 10e-6;
  state.counters["emulator_ns_per_10us"] = emulator_s / simulated_s * 1e9 * 10e-6;
}
BENCHMARK(BM_PlantShareOfEmulator)->MinTime(5.0);

}  // namespace

BENCHMARK_MAIN();
