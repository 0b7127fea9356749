#pragma once
// The paper firmware's benchmark run, as scenarios/firmware/release_table3_gains.yaml:
// the rig, lifted from hanging, held on the side from which the firmware's
// loops engage (-10 deg, then -3 deg at 1.75 s) and let go at 2 s (unless
// `held`). Shared by the benchmarks that time that run.
#include <numbers>
#include <utility>

#include "cosim/scenario.h"

namespace cosim::bench {

inline void AddPaperReleaseSteps(Scenario& s, bool held = false) {
  constexpr double kDegToRad = std::numbers::pi / 180.0;
  s.plant_preset = "rig";
  s.seed = 1;
  const auto at = [&](double time_s, StepAction action) {
    TimedStep step;
    step.time_s = time_s;
    step.action = std::move(action);
    s.steps.push_back(std::move(step));
  };
  at(0.0, HoldStep{-10.0 * kDegToRad});
  at(1.75, HoldStep{-3.0 * kDegToRad});
  if (!held) at(2.0, ReleaseStep{});
}

}  // namespace cosim::bench
