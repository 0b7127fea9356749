#include "animation_invoker.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <variant>

#include "cosim/atomic_file.h"
#include "cosim/plant_config.h"
#include "python_tool.h"
#include "cosim/report_text.h"

namespace cosim::app {
namespace {

std::string Quoted(const std::string& raw) {
  std::string out = "\"";
  for (const char c : raw) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      out += buffer;
    } else {
      out += c;  // the loader took only UTF-8
    }
  }
  return out + "\"";
}

// The disturb steps in scenario order: the CSV's disturbance columns say when
// each acts; this says where (the k-th onset of a pendulum force is the k-th
// pendulum step).
std::string PushesJson(const Scenario& s) {
  std::string j = "[";
  for (const TimedStep& step : s.steps) {
    const auto* push = std::get_if<DisturbStep>(&step.action);
    if (push == nullptr) continue;
    j += std::string(j.size() > 1 ? ", " : "") + "{\"point\": \"" + std::string(ForcePointName(push->point)) +
         "\", \"force_n\": " + JsonNumber(push->force_n) + ", \"duration_s\": " + JsonNumber(push->duration_s) + ", \"" +
         (step.anchor == TimedStep::Anchor::kAt ? "at_s" : "after_s") + "\": " + JsonNumber(step.time_s) +
         ", \"line\": " + std::to_string(step.source_line) + "}";
  }
  return j + "]";
}

}  // namespace

void WriteAnimationSpec(const std::filesystem::path& path, const std::string& title,
                        const std::vector<PlannedRun>& plans, const std::vector<RunOutcome>& outcomes) {
  const std::filesystem::path dir = std::filesystem::absolute(path).parent_path();
  std::string j = "{\n  \"title\": " + Quoted(title) + ",\n  \"runs\": [";
  bool first = true;
  for (std::size_t i = 0; i < plans.size() && i < outcomes.size(); ++i) {
    const RunResult& r = outcomes[i].result;
    if (r.csv_path.empty()) continue;
    const Scenario& s = plans[i].scenario;
    // The geometry at the start of the run (a `set` step may change it later).
    const plant::PlantParams p = MakePlantParams(s.plant_preset, s.plant_overrides);
    j += std::string(first ? "\n" : ",\n") + "    {\"label\": " + Quoted(plans[i].label) +
         ", \"csv\": " + Quoted(std::filesystem::absolute(r.csv_path).lexically_relative(dir).string()) +
         ",\n     \"pole_length_m\": " + JsonNumber(p.cart_pendulum.pole_length_m) +
         ", \"pivot_to_com_m\": " + JsonNumber(p.cart_pendulum.pivot_to_com_m) +
         ", \"track_min_m\": " + JsonNumber(p.track.min_cart_pos_m) +
         ", \"track_max_m\": " + JsonNumber(p.track.max_cart_pos_m) + ",\n     \"pushes\": " + PushesJson(s) + "}";
    first = false;
  }
  j += "\n  ]\n}\n";
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  AtomicFile file(path);
  file.Write(j.data(), j.size());
  file.Commit();
}

AnimationResult MakeAnimation(const std::filesystem::path& out_dir, const std::string& stem, const std::string& title,
                              const std::vector<PlannedRun>& plans, const std::vector<RunOutcome>& outcomes,
                              const AnimationSettings& settings) {
  AnimationResult result;
  bool any_csv = false;
  for (const auto& o : outcomes) any_csv = any_csv || !o.result.csv_path.empty();
  if (!any_csv) {
    result.message = "no CSV recorded (recording.csv: false); no animation written";
    return result;
  }
  const auto script = FindToolScript("COSIM_ANIMATE_SCRIPT", "animate_run.py");
  if (script.empty()) {
    result.message =
        "no animation script found (set COSIM_ANIMATE_SCRIPT to tools/plot/animate_run.py); no animation written";
    return result;
  }
  const std::string python = FindMatplotlibPython();
  if (python.empty()) {
    result.message = "animating needs python3 with matplotlib (Debian: python3-matplotlib); no animation written";
    return result;
  }
  const std::filesystem::path spec = out_dir / (stem + ".animation.json");
  try {
    WriteAnimationSpec(spec, title, plans, outcomes);
  } catch (const std::exception& e) {
    result.message = std::string(e.what()) + "; no animation written";
    return result;
  }
  // The script is told which ffmpeg by the same variable, so both agree.
  const char* env = std::getenv("COSIM_FFMPEG");
  const std::string ffmpeg = env != nullptr && *env != '\0' ? env : "ffmpeg";
  const bool mp4 = RunChild({ffmpeg, "-version"}, true) == 0;
  const std::filesystem::path movie = out_dir / (stem + (mp4 ? ".mp4" : ".gif"));
  const int code = RunChild({python, script.string(), spec.string(), "--out", movie.string(), "--fps",
                             JsonNumber(settings.fps), "--speed", JsonNumber(settings.speed)},
                            false);
  if (code != 0) {
    result.message =
        "the animation script " + script.string() + " failed (exit " + std::to_string(code) + "); no animation written";
    return result;
  }
  result.written = movie;
  if (!mp4) result.message = "no ffmpeg (Debian: ffmpeg) for an MP4; wrote a GIF instead";
  return result;
}

}  // namespace cosim::app
