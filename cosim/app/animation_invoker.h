#pragma once
// `cosim run --animate` (or `recording: {animation: true}`): a movie of the
// run - cart, track and end stops, pendulum, force, hand, pushes, the angle
// and position traces - drawn by tools/plot/animate_run.py (matplotlib)
// from the run's CSV and a sidecar, <stem>.animation.json, that this writes
// only when animating: what the CSV does not say (pole length, pivot to
// COM, track limits, each disturb step's point). An MP4 with ffmpeg, else a
// GIF; whatever fails is one line on stderr and never changes the run's
// result or exit code.
#include <filesystem>
#include <string>
#include <vector>

#include "sweep_runner.h"

namespace cosim::app {

struct AnimationSettings {
  double speed = 1.0;  // simulated seconds per second of video
  double fps = 25.0;
};

struct AnimationResult {
  std::filesystem::path written;  // the .mp4 or .gif; empty if none
  std::string message;            // why not, or why a GIF: one line
};

// The sidecar for these runs (a sweep's overlaid as ghosts); throws
// InputError naming the file if it cannot be written.
void WriteAnimationSpec(const std::filesystem::path& path, const std::string& title,
                        const std::vector<PlannedRun>& plans, const std::vector<RunOutcome>& outcomes);

// Writes the sidecar and <out_dir>/<stem>.mp4 (or .gif without ffmpeg).
AnimationResult MakeAnimation(const std::filesystem::path& out_dir, const std::string& stem, const std::string& title,
                              const std::vector<PlannedRun>& plans, const std::vector<RunOutcome>& outcomes,
                              const AnimationSettings& settings);

}  // namespace cosim::app
