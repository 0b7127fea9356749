#pragma once
// The plant's schedule: the plant planned ahead of the CPU in whole quanta,
// from a wake to a horizon, on the bridge as measured over the quantum before
// and then as it is held; cut back where a pin changed inside the plan (the
// plant rewound exactly). Everything the engine reads of the plant between
// two wakes reads the plan: the state at a cycle, its pieces, its hits.
//
//   PlantSchedule schedule(std::move(plant), quantum, f_cpu_hz, 100);
//   schedule.Plan(now, schedule.Horizon(now, motor.PredictedEdge(), limit), measured, held);
//   ... the CPU runs ...
//   if (schedule.CutAt(wake)) encoder.DropAfter(wake);
#include <cstdint>
#include <memory>
#include <optional>

#include "cosim/cycles.h"
#include "cosim/motor_driver.h"
#include "plant/plant.h"

namespace cosim {

class PlantSchedule {
 public:
  // plan_ahead_quanta: the longest plan while no pin edge is expected (> 0).
  PlantSchedule(std::unique_ptr<plant::Plant> plant, Cycles quantum, std::uint32_t f_cpu_hz,
                std::uint64_t plan_ahead_quanta);

  // Ends the plan at `at` (a quantum boundary at or after its start). A plan
  // that went past `at` is cut there and the next plan is shorter; returns
  // whether it was cut. The plant's end_stop_events() are then final.
  bool CutAt(Cycles at);
  // Where a plan from `now` ends: the plan length (halved towards what a cut
  // plan lasted, doubled back after one that was not cut), the end of the
  // quantum the predicted pin edge falls in, `limit` (the next step, effect
  // end or the run's end; rounded up to a quantum), what the plant's trace
  // holds; at least one quantum.
  Cycles Horizon(Cycles now, std::optional<Cycles> predicted_edge, Cycles limit) const;
  // Plans from `now` to `horizon`: one quantum on `measured`, then on `held`.
  void Plan(Cycles now, Cycles horizon, const BridgeQuantum& measured, const BridgeQuantum& held);
  // New plant parameters from `now`, where the plan ends (after CutAt(now)):
  // the plan is then empty at `now`, the state there readable until the next Plan.
  void SetParams(const plant::PlantParams& params, Cycles now);

  // The state at `cycle`, clamped to the plan.
  plant::State StateAt(Cycles cycle) const noexcept { return plant_->StateAt(Seconds(Clamp(cycle))); }
  // Plant time of `cycle`: seconds since the plan's start.
  double Seconds(Cycles cycle) const noexcept { return double((cycle - start_).count) / double(f_cpu_hz_); }
  Cycles CeilToQuantum(Cycles c) const noexcept;

  Cycles start() const noexcept { return start_; }
  Cycles end() const noexcept { return end_; }
  Cycles farthest_end() const noexcept { return farthest_end_; }  // over all plans, cut or not
  Cycles quantum() const noexcept { return quantum_; }
  plant::Plant& plant() noexcept { return *plant_; }
  const plant::Plant& plant() const noexcept { return *plant_; }

 private:
  Cycles Clamp(Cycles c) const noexcept { return c < start_ ? start_ : (c > end_ ? end_ : c); }

  std::unique_ptr<plant::Plant> plant_;
  Cycles quantum_;
  double quantum_s_;
  std::uint32_t f_cpu_hz_;
  std::uint64_t plan_ahead_quanta_;
  // The next plan's length [quanta] while no edge is expected. Pins changing
  // with no pattern would otherwise throw away nearly a whole plan at every edge.
  std::uint64_t plan_quanta_;
  Cycles start_{0};  // the plan's start: the plant's last step begins here
  Cycles end_{0};
  Cycles farthest_end_{0};
};

}  // namespace cosim
