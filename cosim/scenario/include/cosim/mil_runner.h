#pragma once
// Model-in-the-loop: the scenario's plant driven by the model controller
// (model_controller.h) instead of firmware, as the paper's Simulink
// simulation was: ideal force actuator, exact sensors, no rail end stops
// (the Simscape model has no rail: a track too short shows as a cart travel
// beyond it, see the expectations; the run counts as an end-stop hit each
// time the cart crosses plant.track_min/track_max from inside, so
// `max_end_stop_hits` asks whether the rig's cart would have hit one). The closed loop - plant, PID filter and
// integrator states - is one ODE integrated by fixed-step RK4 (Simulink's
// ode4) at model.integration_step_s; with model.sample_time_s > 0 the
// controller instead samples every that long (rounded to whole steps) and
// holds its force in between.
//
// Time is integer CPU cycles of the 16 MHz Mega, as in the engine, so the
// scenario's steps run through the same StepSequencer; the recording is the
// engine's Sample rows (plus a `setpoint_m` column), so metrics, verdict,
// CSV and plots are shared.
#include <filesystem>
#include <functional>
#include <string>

#include "cosim/recording_sink.h"
#include "cosim/run_result.h"
#include "cosim/scenario.h"

namespace cosim {

struct MilOptions {
  std::filesystem::path out_dir;  // empty: no CSV
  std::string file_stem = "run";  // <out_dir>/<stem>.csv
  bool keep_samples = true;       // RunResult::samples (memory grows with the run)
  RecordingSink* sink = nullptr;  // sees every sample as it is made (recording_sink.h); not owned
  bool stop_on_fall = false;      // end the run at the sample where the pendulum has fallen
  // Polled every simulated ms: nonzero (the signal's number) ends the run with outcome kInterrupted.
  std::function<int()> stop_requested;
};

// Throws std::invalid_argument for a scenario that is not `controller: model`
// or whose plant/controller parameters are invalid.
RunResult RunModelInTheLoop(const Scenario& scenario, const MilOptions& options = {});

}  // namespace cosim
