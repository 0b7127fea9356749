// Emulated MHz of the paper's firmware over 10 simulated seconds in the full
// co-simulation (cosim::Engine: parts, plant, recorder in memory; the hand
// holds the pendulum near upright and lets go at 2 s, and the firmware
// balances it until the undamped position loop lets it fall at about 8 s:
// scenarios/firmware/release_table3_gains.yaml) against the same ELF
// in the same patched simavr with nothing attached (cosim::Avr::RunUntil),
// in one run, per CPU second of this process.
//
// The machine is shared, and back-to-back runs of one case differ by up to
// 50% with the other agents' load. So by default the two run interleaved:
// an engine hook advances the bare MCU to the engine's simulated time every
// `--slice-ms` of simulated time and times that part alone; load then hits
// both cases alike. `--sequential` runs them one after the other instead
// (best of `--repeats`), `--only` runs one case (for a profiler).
//   engine_speed_bench [--seconds S] [--slice-ms MS] [--quantum CYCLES] [--plan-ahead QUANTA] [--held]
//                      [--bare-echo] [--bare-walk] [--bare-load timer|advance|plant] [--max-substep-us US]
//                      [--sequential [--repeats N]] [--only bare|engine [--sample]] [--single]
// --single runs both one instruction per avr_run, as before batching
// (EngineOptions/AvrOptions::batch_instructions off).
// --sample prints a statistical profile (SIGPROF, 1 per ms of CPU time) of
// the case --only runs.
// --bare-echo, --bare-walk, --bare-load and --max-substep-us are diagnostics,
// not the benchmark: the first two give the bare MCU changing inputs so that
// its firmware runs the code paths it runs in the cosim (InputStub), the
// third adds a per-quantum load to the bare MCU, the last changes the plant's
// RK4 step.
#include <time.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>
#include <string>

#include "cosim/avr.h"
#include "cosim/engine.h"
#include "cosim/scenario.h"
#include "paper_release_steps.h"
#include "pc_sampler.h"
#include "plant/encoder.h"
#include "plant/plant.h"
#include "plant/plant_params.h"

extern "C" {
#include <simavr/sim_cycle_timers.h>
}

namespace {

constexpr double kFcpuHz = 16e6;

double ProcessCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + double(t.tv_nsec) * 1e-9;
}

struct Options {
  double seconds = 10.0;
  double slice_ms = 10.0;
  int repeats = 1;
  bool sequential = false;
  bool held = false;                    // the hand never lets go
  bool bare_echo = false;               // diagnostic: the bare MCU gets sonar echoes (InputStub)
  bool bare_walk = false;               // diagnostic: ... and an encoder random walk
  double max_substep_us = 0.0;          // diagnostic: the plant's RK4 step (0: the preset's 10 us)
  bool sample = false;                  // with --only: a statistical profile of the run (PcSampler)
  std::string bare_load;                // diagnostic: "timer", "advance" or "plant" on the bare MCU (QuantumLoad)
  std::uint32_t quantum_cycles = 160;   // the scenario default; larger ones show the per-quantum cost
  std::uint32_t plan_ahead_quanta = 0;  // diagnostic: EngineOptions::plan_ahead_quanta (0: its default)
  std::string only;
  bool single = false;  // one instruction per avr_run in both cases
};

cosim::Scenario PendulumScenario(const Options& o) {
  cosim::Scenario s;
  s.name = "engine_speed";
  s.firmware = ENGINE_SPEED_ELF;
  s.duration_s = o.seconds;
  s.recording.serial_log = false;
  s.wall_clock_limit_s = 3600;
  s.quantum_cycles = o.quantum_cycles;
  if (o.max_substep_us > 0.0) s.plant_overrides["integrator.max_substep_s"] = o.max_substep_us * 1e-6;
  cosim::bench::AddPaperReleaseSteps(s, o.held);
  return s;
}

std::string Summary(const cosim::RunResult& r) {
  char text[256];
  std::snprintf(text, sizeof text,
                "outcome %s, max |angle| %.2f deg after release, final x %.3f m, edges sent %llu, "
                "%.0f wakes/s of which %.0f cut the plan",
                std::string(cosim::OutcomeName(r.outcome)).c_str(), r.max_abs_theta_deg, r.final_cart_position_m,
                static_cast<unsigned long long>(r.encoder_edges_sent), double(r.engine_wakes) / r.simulated_s,
                double(r.plan_cuts) / r.simulated_s);
  return text;
}

cosim::EngineOptions RunOptions(const Options& o) {
  cosim::EngineOptions options;
  options.keep_samples = true;  // as `cosim run` does: the verdict reads them
  options.batch_instructions = !o.single;
  if (o.plan_ahead_quanta > 0) options.plan_ahead_quanta = o.plan_ahead_quanta;
  return options;
}

// Diagnostic only (--bare-echo): answers each sonar trigger of the bare MCU
// with an echo (0.5 ms burst delay, then 580..3480 us, i.e. 10..60 cm, from a
// fixed pseudo-random sequence), so that its firmware spends its time as it
// does in the co-simulation (pulseIn counts a real echo instead of timing
// out) without any other part or the plant. With --bare-walk, the encoder
// lines also take a pseudo-random walk at 1000 edges/s, so that the control
// law sees changing inputs (with constant ones the host's branch predictors
// learn the firmware's one path).
class InputStub {
 public:
  InputStub(cosim::Avr& avr, bool walk)
      : avr_(avr.raw()),
        trig_(avr.PinIrq('A', 2)),
        echo_(avr.PinIrq('A', 3)),
        a_(avr.PinIrq('E', 4)),
        b_(avr.PinIrq('E', 5)) {
    avr_raise_irq(echo_, 0);
    avr_irq_register_notify(trig_, &InputStub::OnTrig, this);
    if (walk) {
      avr_raise_irq(a_, 0);
      avr_raise_irq(b_, 0);
      avr_cycle_timer_register(avr_, kWalkCycles, &InputStub::OnWalk, this);
    }
  }
  ~InputStub() {
    avr_irq_unregister_notify(trig_, &InputStub::OnTrig, this);
    avr_cycle_timer_cancel(avr_, &InputStub::OnEcho, this);
    avr_cycle_timer_cancel(avr_, &InputStub::OnWalk, this);
  }
  InputStub(const InputStub&) = delete;
  InputStub& operator=(const InputStub&) = delete;

 private:
  static constexpr std::uint64_t kDelayCycles = 8000, kWalkCycles = 16000;
  std::uint32_t Next() {  // xorshift32: the same sequence on every run
    state_ ^= state_ << 13;
    state_ ^= state_ >> 17;
    state_ ^= state_ << 5;
    return state_;
  }
  static void OnTrig(avr_irq_t* irq, std::uint32_t value, void* self) {
    auto* e = static_cast<InputStub*>(self);
    if (irq->value == 1 && value == 0 && !e->busy_) {  // trigger's falling edge
      e->busy_ = true;
      avr_cycle_timer_register(e->avr_, kDelayCycles, &InputStub::OnEcho, e);
    }
  }
  static avr_cycle_count_t OnEcho(avr_t*, avr_cycle_count_t when, void* self) {
    auto* e = static_cast<InputStub*>(self);
    const bool rising = e->echo_->value == 0;
    avr_raise_irq(e->echo_, rising ? 1 : 0);
    if (rising) return when + 16 * (580 + e->Next() % 2900);
    e->busy_ = false;
    return 0;
  }
  static avr_cycle_count_t OnWalk(avr_t*, avr_cycle_count_t when, void* self) {
    auto* e = static_cast<InputStub*>(self);
    e->phase_ = (e->phase_ + ((e->Next() & 1) ? 1 : 3)) & 3;  // Gray code (A, B) = 00, 10, 11, 01
    avr_raise_irq(e->a_, (e->phase_ == 1 || e->phase_ == 2) ? 1 : 0);
    avr_raise_irq(e->b_, (e->phase_ == 2 || e->phase_ == 3) ? 1 : 0);
    return when + kWalkCycles;
  }
  avr_t* avr_;
  avr_irq_t* trig_;
  avr_irq_t* echo_;
  avr_irq_t* a_;
  avr_irq_t* b_;
  bool busy_ = false;
  int phase_ = 0;
  std::uint32_t state_ = 2463534242u;
};

// Diagnostic only (--bare-load): a cycle timer on the bare MCU every
// quantum, doing nothing ("timer"), the plant's Advance() with the bridge
// input ("advance") or that and the encoder's edge search as the engine does
// each quantum ("plant"), so that the cost of each share is measured in the emulator's own
// loop, with the caches and branch predictors it disturbs.
class QuantumLoad {
 public:
  QuantumLoad(cosim::Avr& avr, std::uint32_t quantum_cycles, const std::string& kind)
      : avr_(avr.raw()), quantum_cycles_(quantum_cycles), search_edges_(kind == "plant") {
    if (kind != "timer") {
      plant::State hanging;
      hanging.theta_rad = -3.14159265358979323846;
      plant_ = std::make_unique<plant::Plant>(plant::Table1(), hanging);
      encoder_ = std::make_unique<plant::Encoder>(plant::EncoderParams{});
    }
    avr_cycle_timer_register(avr_, quantum_cycles_, &QuantumLoad::OnQuantum, this);
  }
  ~QuantumLoad() { avr_cycle_timer_cancel(avr_, &QuantumLoad::OnQuantum, this); }
  QuantumLoad(const QuantumLoad&) = delete;
  QuantumLoad& operator=(const QuantumLoad&) = delete;

 private:
  static avr_cycle_count_t OnQuantum(avr_t*, avr_cycle_count_t when, void* self) {
    auto* load = static_cast<QuantumLoad*>(self);
    if (load->plant_) {
      load->plant_->Advance(double(load->quantum_cycles_) / kFcpuHz, plant::AverageBridge{0.3, true, false});
      if (load->search_edges_) load->encoder_->CountChangesInStep(load->plant_->last_step(), load->edges_);
    }
    return when + load->quantum_cycles_;
  }
  avr_t* avr_;
  std::uint32_t quantum_cycles_;
  bool search_edges_;
  std::unique_ptr<plant::Plant> plant_;
  std::unique_ptr<plant::Encoder> encoder_;
  plant::EncoderEdges edges_;
};

cosim::AvrOptions BareOptions(bool single) {
  cosim::AvrOptions options;
  options.batch_instructions = !single;
  return options;
}

// The bare MCU, advanced from inside the engine's run.
class BareAlongside final : public cosim::EngineHook {
 public:
  BareAlongside(std::uint64_t slice_cycles, bool echo, bool walk, const std::string& load, std::uint32_t quantum_cycles,
                bool single)
      : bare_(ENGINE_SPEED_ELF, BareOptions(single)), slice_cycles_(slice_cycles) {
    if (echo || walk) inputs_ = std::make_unique<InputStub>(bare_, walk);
    if (!load.empty()) load_ = std::make_unique<QuantumLoad>(bare_, quantum_cycles, load);
  }
  void OnYield(cosim::Engine&, cosim::Cycles now) override {
    if (now.count < bare_.cycle().count + slice_cycles_) return;
    Advance(now);
  }
  void OnFinish(cosim::Engine&, cosim::RunResult& result) override { Advance(result.simulated); }
  std::uint64_t cycles() const { return bare_.cycle().count; }
  double cpu_s() const { return cpu_s_; }

 private:
  void Advance(cosim::Cycles to) {
    const double start = ProcessCpuSeconds();
    bare_.RunUntil(to);
    cpu_s_ += ProcessCpuSeconds() - start;
  }
  cosim::Avr bare_;
  std::unique_ptr<InputStub> inputs_;
  std::unique_ptr<QuantumLoad> load_;
  std::uint64_t slice_cycles_;
  double cpu_s_ = 0.0;
};

struct Figures {
  double bare_mhz = 0.0, engine_mhz = 0.0;
  std::string summary;
};

Figures Interleaved(const Options& o) {
  cosim::Engine engine(PendulumScenario(o), RunOptions(o));
  BareAlongside bare(std::uint64_t(o.slice_ms * 1e-3 * kFcpuHz), o.bare_echo, o.bare_walk, o.bare_load,
                     o.quantum_cycles, o.single);
  engine.AddHook(&bare);
  const double start = ProcessCpuSeconds();
  const cosim::RunResult r = engine.Run();
  const double total_s = ProcessCpuSeconds() - start;
  return {double(bare.cycles()) / bare.cpu_s() / 1e6, double(r.simulated.count) / (total_s - bare.cpu_s()) / 1e6,
          Summary(r)};
}

double BareMhz(const Options& o) {
  cosim::Avr avr(ENGINE_SPEED_ELF, BareOptions(o.single));
  const cosim::Cycles end{std::uint64_t(std::llround(o.seconds * kFcpuHz))};
  engine_speed::PcSampler sampler;
  if (o.sample) sampler.Start();
  const double start = ProcessCpuSeconds();
  avr.RunUntil(end);
  const double cpu_s = ProcessCpuSeconds() - start;
  sampler.Stop();
  if (o.sample) sampler.Print("where the bare run's CPU time goes");
  return double(avr.cycle().count) / cpu_s / 1e6;
}

double EngineMhz(const Options& o, std::string& summary) {
  cosim::Engine engine(PendulumScenario(o), RunOptions(o));
  engine_speed::PcSampler sampler;
  if (o.sample) sampler.Start();
  const double start = ProcessCpuSeconds();
  const cosim::RunResult r = engine.Run();
  const double cpu_s = ProcessCpuSeconds() - start;
  sampler.Stop();
  if (o.sample) sampler.Print("where the cosim run's CPU time goes");
  summary = Summary(r);
  return double(r.simulated.count) / cpu_s / 1e6;
}

Figures Sequential(const Options& o) {
  Figures f;
  for (int i = 0; i < o.repeats; ++i) {
    if (o.only != "engine") f.bare_mhz = std::max(f.bare_mhz, BareMhz(o));
    if (o.only != "bare") f.engine_mhz = std::max(f.engine_mhz, EngineMhz(o, f.summary));
  }
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (std::strcmp(argv[i], "--seconds") == 0 && has_value) {
      o.seconds = std::atof(argv[++i]);
    } else if (std::strcmp(argv[i], "--slice-ms") == 0 && has_value) {
      o.slice_ms = std::max(1.0, std::atof(argv[++i]));
    } else if (std::strcmp(argv[i], "--repeats") == 0 && has_value) {
      o.repeats = std::max(1, std::atoi(argv[++i]));
    } else if (std::strcmp(argv[i], "--plan-ahead") == 0 && has_value) {
      o.plan_ahead_quanta = std::uint32_t(std::atoi(argv[++i]));
    } else if (std::strcmp(argv[i], "--quantum") == 0 && has_value) {
      o.quantum_cycles = std::uint32_t(std::max(1, std::atoi(argv[++i])));
    } else if (std::strcmp(argv[i], "--sequential") == 0) {
      o.sequential = true;
    } else if (std::strcmp(argv[i], "--max-substep-us") == 0 && has_value) {
      o.max_substep_us = std::atof(argv[++i]);
    } else if (std::strcmp(argv[i], "--bare-load") == 0 && has_value) {
      o.bare_load = argv[++i];
      if (o.bare_load != "timer" && o.bare_load != "advance" && o.bare_load != "plant") {
        std::fprintf(stderr, "engine_speed_bench: --bare-load takes timer, advance or plant, not %s\n",
                     o.bare_load.c_str());
        return 2;
      }
    } else if (std::strcmp(argv[i], "--sample") == 0) {
      o.sample = true;
    } else if (std::strcmp(argv[i], "--bare-echo") == 0) {
      o.bare_echo = true;
    } else if (std::strcmp(argv[i], "--bare-walk") == 0) {
      o.bare_echo = o.bare_walk = true;
    } else if (std::strcmp(argv[i], "--single") == 0) {
      o.single = true;
    } else if (std::strcmp(argv[i], "--held") == 0) {
      o.held = true;
    } else if (std::strcmp(argv[i], "--only") == 0 && has_value) {
      o.only = argv[++i];
      o.sequential = true;
    } else {
      std::fprintf(stderr,
                   "usage: %s [--seconds S] [--slice-ms MS] [--quantum CYCLES] [--plan-ahead QUANTA] [--held] "
                   "[--bare-echo] [--bare-walk]\n"
                   "          [--bare-load timer|advance|plant] [--max-substep-us US] [--sequential [--repeats N]]\n"
                   "          [--only bare|engine [--sample]] [--single]\n",
                   argv[0]);
      return 2;
    }
  }
  try {
    const Figures f = o.sequential ? Sequential(o) : Interleaved(o);
    std::printf("engine_speed: %.1f simulated s of %s, quantum %u cycles, plant step %s, %s, %s\n", o.seconds,
                ENGINE_SPEED_ELF, o.quantum_cycles,
                o.max_substep_us > 0.0 ? (std::to_string(o.max_substep_us) + " us").c_str() : "preset",
                o.sequential ? ("sequential, best of " + std::to_string(o.repeats)).c_str()
                             : ("interleaved every " + std::to_string(int(o.slice_ms)) + " ms simulated").c_str(),
                o.single ? "one instruction per avr_run" : "batched to the next cycle timer");
    if (o.only != "engine") {
      std::printf("engine_speed bare simavr (%s): %.1f emulated MHz\n",
                  o.bare_echo || !o.bare_load.empty()
                      ? ("diagnostic:" + std::string(o.bare_echo ? " sonar echo stub" : "") +
                         (o.bare_walk ? " + encoder walk" : "") +
                         (o.bare_load.empty() ? "" : " per-quantum " + o.bare_load + " load"))
                            .c_str()
                      : "no parts",
                  f.bare_mhz);
    }
    if (o.only != "bare") {
      std::printf("engine_speed full cosim (%s): %.1f emulated MHz\n", f.summary.c_str(), f.engine_mhz);
    }
    if (o.only.empty()) std::printf("engine_speed ratio cosim/bare: %.3f (target >= 0.9)\n", f.engine_mhz / f.bare_mhz);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "engine_speed_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
