#pragma once
// The plant's side of the samples, read off the schedule's plan: the instant
// columns at a cycle, and for a recorded sample the period's values (the
// actuation's exact means from its integrals, the force's extremes at the
// plan's knots and RK4 stages since the last sample); and the bridge's
// full-drive spans, fed from the plan as far as it is final.
//
// The parts' and the firmware's columns are the engine's to fill.
#include <functional>
#include <limits>
#include <optional>

#include "cosim/plant_schedule.h"
#include "cosim/sample.h"
#include "cosim/saturation.h"

namespace cosim {

class PlantSampler {
 public:
  // on_span: a full-drive span that ended (rare: one per saturation).
  PlantSampler(const PlantSchedule& schedule, std::uint32_t f_cpu_hz,
               std::function<void(const SaturationSpan&)> on_span);

  // Whether a sample at `now` would be a new one (not at or before the last).
  bool IsNew(Cycles now) const noexcept { return !last_ || now > last_->cycle; }
  // The plant's columns at `now` (inside the plan), instant values: for a
  // look at the state that is not recorded (a wait condition).
  void FillInstant(Sample& sample, Cycles now) const;
  // The plant's columns of the sample recorded at `now`: means and extremes
  // over the period since the last recorded one.
  void FillPeriod(Sample& sample, Cycles now);
  // `sample` (filled, parts' columns too) is recorded: the next period starts.
  void Recorded(const Sample& sample);
  const std::optional<Sample>& last() const noexcept { return last_; }

  // Before the plan is cut at `now`: the extremes of its pieces up to there
  // join the period's (a cut drops the pieces after it, not those before).
  void FoldWindow(Cycles now);
  // The plan is final up to `upto`: its full-drive spans so far.
  void FeedSaturation(Cycles upto);
  // The end of the run: the open span.
  void CloseSaturation();

 private:
  plant::Observation Fill(Sample& sample, Cycles now) const;

  const PlantSchedule& schedule_;
  std::uint32_t f_cpu_hz_;
  std::function<void(const SaturationSpan&)> on_span_;
  std::optional<Sample> last_;
  plant::ActuationIntegral last_integral_;
  double window_lo_n_ = std::numeric_limits<double>::infinity();
  double window_hi_n_ = -std::numeric_limits<double>::infinity();
  SaturationTracker saturation_;
  Cycles saturation_fed_{0};
};

}  // namespace cosim
