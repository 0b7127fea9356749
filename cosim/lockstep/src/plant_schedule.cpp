#include "cosim/plant_schedule.h"

#include <algorithm>
#include <stdexcept>

namespace cosim {

PlantSchedule::PlantSchedule(std::unique_ptr<plant::Plant> plant, Cycles quantum, std::uint32_t f_cpu_hz,
                             std::uint64_t plan_ahead_quanta)
    : plant_(std::move(plant)),
      quantum_(quantum),
      quantum_s_(double(quantum.count) / double(f_cpu_hz)),
      f_cpu_hz_(f_cpu_hz),
      plan_ahead_quanta_(plan_ahead_quanta),
      plan_quanta_(plan_ahead_quanta) {
  if (plan_ahead_quanta == 0) throw std::invalid_argument("plan_ahead_quanta must be > 0");
}

Cycles PlantSchedule::CeilToQuantum(Cycles c) const noexcept {
  const std::uint64_t q = quantum_.count;
  if (c.count > ~std::uint64_t{0} - q) return Cycles{~std::uint64_t{0} / q * q};
  return Cycles{(c.count + q - 1) / q * q};
}

bool PlantSchedule::CutAt(Cycles at) {
  if (at >= end_) {
    plan_quanta_ = std::min<std::uint64_t>(plan_ahead_quanta_, 2 * plan_quanta_);
    return false;
  }
  const std::uint64_t lasted = (at - start_).count / quantum_.count;
  plan_quanta_ = std::max<std::uint64_t>(1, std::min(plan_quanta_, lasted));
  plant_->RewindTo(Seconds(at));
  end_ = at;
  return true;
}

Cycles PlantSchedule::Horizon(Cycles now, std::optional<Cycles> predicted_edge, Cycles limit) const {
  Cycles horizon = now + Cycles{plan_quanta_ * quantum_.count};
  if (predicted_edge) {
    // End with the quantum the next edge is expected in: its wake then finds
    // the edge measured, and nothing planned past it is thrown away. An edge
    // late by up to two quanta is waited for a quantum at a time.
    const Cycles edge_quantum_end = CeilToQuantum(*predicted_edge + Cycles{1});
    const Cycles full = now + Cycles{plan_ahead_quanta_ * quantum_.count};
    if (edge_quantum_end > now) {
      horizon = std::min(full, edge_quantum_end);
    } else if ((now - edge_quantum_end).count < 2 * quantum_.count) {
      horizon = now + quantum_;
    }
  }
  horizon = std::min(horizon, CeilToQuantum(limit));
  // Half the plant's trace for sub-steps, the rest for splits at end-stop impacts.
  const double max_plan_s = double(plant::StepTrace::kMaxPieces / 2) * plant_->substep_s();
  const auto max_plan_quanta = std::uint64_t(max_plan_s / quantum_s_);
  horizon = std::min(horizon, now + Cycles{max_plan_quanta * quantum_.count});
  return std::max(horizon, now + quantum_);
}

void PlantSchedule::Plan(Cycles now, Cycles horizon, const BridgeQuantum& measured, const BridgeQuantum& held) {
  const double span_s = double((horizon - now).count) / double(f_cpu_hz_);
  if (measured == held || horizon == now + quantum_) {
    plant_->Advance(span_s, ToPlantInput(measured));
  } else {
    plant_->Advance(quantum_s_, ToPlantInput(measured));
    plant_->Continue(span_s - quantum_s_, ToPlantInput(held));
  }
  start_ = now;
  end_ = horizon;
  farthest_end_ = std::max(farthest_end_, horizon);
}

void PlantSchedule::SetParams(const plant::PlantParams& params, Cycles now) {
  if (now != end_) throw std::logic_error("PlantSchedule::SetParams: not at the plan's end");
  plant_->SetParams(params);
  start_ = end_ = now;
}

}  // namespace cosim
