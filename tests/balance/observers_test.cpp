// Observing a run never changes it: the recorder at any sample period, the
// VCD, and what --profile attaches (the ISR profiler and the call tracker,
// whose cycle timer fires after every instruction) leave the firmware's
// serial output and the encoder edges it is sent byte-identical, and the
// trajectory at the instants two recordings share equal to 1e-9 relative.
// Run on the paper's fig08 (490 Hz PWM, its own loop) and on a firmware
// unlike ours (4 kHz Timer1 PWM, a 200 Hz timer-driven control law).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cosim/call_tracker.h"
#include "cosim/engine.h"
#include "cosim/isr_profiler.h"
#include "cosim/scenario_loader.h"
#include "fixture_path.h"
#include "foreign_rig.h"

extern "C" {
#include <simavr/avr_ioport.h>
}

namespace cosim {
namespace {

// Every change of the encoder pins, from the pins' own IRQs (what a logic
// analyser on the encoder cable would see).
class EdgeRecorder final : public EngineHook {
 public:
  struct Edge {
    std::uint64_t cycle;
    int channel;
    std::uint32_t level;
    friend bool operator==(const Edge&, const Edge&) = default;
  };

  ~EdgeRecorder() override {
    for (Listener& l : listeners_) {
      if (l.irq != nullptr) avr_irq_unregister_notify(l.irq, &EdgeRecorder::OnChange, &l);
    }
  }
  void OnAttach(Engine& engine) override {
    const Wiring& w = engine.scenario().wiring;
    const PinRef pins[2] = {w.encoder_a, w.encoder_b};
    for (int i = 0; i < 2; ++i) {
      Listener& l = listeners_[i];
      l.self = this;
      l.channel = i;
      l.avr = engine.avr().raw();
      l.irq = avr_io_getirq(l.avr, AVR_IOCTL_IOPORT_GETIRQ(pins[i].port), pins[i].bit);
      avr_irq_register_notify(l.irq, &EdgeRecorder::OnChange, &l);
    }
  }
  const std::vector<Edge>& edges() const { return edges_; }

 private:
  struct Listener {
    EdgeRecorder* self = nullptr;
    int channel = 0;
    avr_t* avr = nullptr;
    avr_irq_t* irq = nullptr;
  };
  static void OnChange(avr_irq_t*, std::uint32_t value, void* param) {
    auto* l = static_cast<Listener*>(param);
    l->self->edges_.push_back({l->avr->cycle, l->channel, value});
  }
  Listener listeners_[2];
  std::vector<Edge> edges_;
};

struct Observers {
  double sample_period_s = 1e-3;
  bool vcd = false;
  bool profile = false;
};

struct Observed {
  RunResult result;
  std::string serial;
  std::vector<EdgeRecorder::Edge> edges;
};

Observed RunObserved(Scenario scenario, const Observers& o) {
  scenario.recording.sample_period_s = o.sample_period_s;
  EngineOptions options;
  if (o.vcd) {
    options.vcd = true;
    options.out_dir = std::filesystem::temp_directory_path() / ("cosim_observers_" + scenario.name);
  }
  Engine engine(scenario, options);
  EdgeRecorder edges;
  engine.AddHook(&edges);
  std::optional<IsrProfiler> profiler;
  std::optional<CallTracker> calls;
  if (o.profile) {
    profiler.emplace(engine.avr(), &engine.symbols());
    calls.emplace(engine.avr(), engine.symbols(), std::nullopt, true);
  }
  Observed run;
  run.result = engine.Run();
  for (const SerialByte& b : run.result.serial_from_firmware) run.serial.push_back(char(b.value));
  run.edges = edges.edges();
  if (o.vcd) std::filesystem::remove_all(options.out_dir);
  return run;
}

void ExpectSameTrajectory(const Observed& a, const Observed& b, const std::string& what) {
  std::map<std::uint64_t, const Sample*> at;
  for (const Sample& s : a.result.samples) at[s.cycle.count] = &s;
  int common = 0;
  for (const Sample& s : b.result.samples) {
    const auto it = at.find(s.cycle.count);
    if (it == at.end()) continue;
    ++common;
    for (const SampleColumn c : {kColCartPosition_m, kColCartVelocity_m_per_s, kColTheta_deg, kColThetaRate_deg_per_s,
                                 kColMotorCurrent_a, kColForce_n}) {
      const double x = (*it->second)[c];
      const double y = s[c];
      ASSERT_LE(std::abs(x - y), 1e-9 * std::max({std::abs(x), std::abs(y), 1e-12}))
          << what << ": " << kSampleColumns[c].name << " at t = " << s[kColTime_s] << " s";
    }
  }
  EXPECT_GE(common, 10) << what;
}

void ExpectObserversChangeNothing(const Scenario& scenario) {
  const Observed base = RunObserved(scenario, {});
  ASSERT_EQ(base.result.outcome, Outcome::kCompleted) << base.result.detail;
  ASSERT_GT(base.edges.size(), 100u);
  const std::vector<std::pair<std::string, Observers>> variants = {
      {"0.5 ms samples", {0.5e-3}},
      {"1.1 ms samples", {1.1e-3}},
      {"10 ms samples", {10e-3}},
      {"--vcd --profile", {1e-3, true, true}},
  };
  for (const auto& [what, observers] : variants) {
    const Observed run = RunObserved(scenario, observers);
    EXPECT_EQ(run.result.outcome, base.result.outcome) << what;
    EXPECT_EQ(run.serial, base.serial) << what;
    ASSERT_EQ(run.edges.size(), base.edges.size()) << what;
    EXPECT_TRUE(run.edges == base.edges) << what << ": the encoder edges differ";
    EXPECT_EQ(run.result.simulated.count, base.result.simulated.count) << what;
    ExpectSameTrajectory(base, run, what);
  }
}

TEST(Observers, ChangeNothingInThePaperFirmwaresFig08) {
  LoadOptions load;
  load.variables["COSIM_FIRMWARE_DIR"] = test::FirmwareFile("").string();
  const Scenario s = LoadScenario(test::SourceFile("scenarios/paper/fig08_release.yaml"), load);
  ExpectObserversChangeNothing(s);
}

TEST(Observers, ChangeNothingInATimerDrivenFirmwareAt4kHz) {
  ExpectObserversChangeNothing(test::ForeignRigScenario(1.5));
}

}  // namespace
}  // namespace cosim
