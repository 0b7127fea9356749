#pragma once
// The lockstep engine: the firmware runs in simavr, wired through the parts
// to the plant, which runs ahead of the CPU with the actuator inputs of each
// quantum held over the next (zero-order hold): the plant over quantum k+1
// sees the ENA duty and IN1/IN2 levels measured over quantum k.
//
// Nothing runs per quantum. The plant is planned ahead, on the guess that
// the bridge pins keep their levels, up to a horizon (EngineOptions::
// plan_ahead_quanta, the next sample, the next scenario step or effect end,
// the end of the quantum in which the motor driver expects the next pin edge
// from the last ones: EdgePredictor), and the encoder's count changes in the
// plan are queued as edges at their exact cycles. The engine wakes (one cycle
// timer; plant time is the timer's scheduled cycle, never avr->cycle) at the
// horizon, or earlier at the end of a quantum in which the motor driver saw a
// pin change: the guess was wrong from there, so the plan is cut at that
// boundary (the plant rewound exactly, the edges queued after it dropped)
// before anything else. At a wake T:
//   1. the plan is cut at T; the quantum that ended at T is read back;
//   2. (nothing for the recording: see below)
//   3. scenario steps due at T run (hand, disturbances, serial input, faults;
//      wait conditions are polled every millisecond on the state at T);
//   4. the plant is planned from T: one quantum on what was measured, then
//      on the pins as they are; its encoder edges are queued; the sonar
//      answers triggers on its own timer, from the plan at the trigger's cycle;
//   5. the fault monitor looks at PC and SP and applies the hang rule.
// The outputs are those of advancing the plant every quantum, to the RK4
// sub-step (integrator.max_substep_s) the plan takes.
// Samples have their own cycle timer and end no plan: a sample at t reads the
// plan holding t (final by then: a cut comes at the end of the quantum the
// CPU is in, or later), so recording, at any period, never moves the plan's
// knots and never changes the trajectory. Its period values are the plant's
// exact integrals between two samples (plant/actuation.h).
// About every millisecond of simulated time the engine leaves simavr's loop
// to check the wall clock, pace to real time (--realtime only), report
// progress and let hooks run. No threads, no sleeping unless pacing.
//
// The engine composes: the plant's schedule (plant_schedule.h: plan, cut,
// rewind, the state at a cycle), the plant's side of the samples
// (plant_sampler.h), the parts, the steps' state (cosim::steps: the stimuli,
// hand, pushes and fall watch, as the model runner has them; the faults'
// clocks), the recorders.
// Its own member functions are in files by job: engine.cpp (the run loop,
// the wake and the timers), engine_assembly.cpp (checking and building the
// run), engine_plan.cpp (a wake's cut and plan, end-stop hits, encoder edges,
// the sonar's echo), engine_sampling.cpp, engine_health.cpp (outcomes from
// the MCU and simavr), engine_recording.cpp (files, serial forwarding) and
// engine_steps.cpp (what each step does to the parts and the plant).
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cosim/avr.h"
#include "cosim/counter_check.h"
#include "cosim/elf_symbols.h"
#include "cosim/fault_monitor.h"
#include "cosim/firmware_variables.h"
#include "cosim/hcsr04.h"
#include "cosim/input_pins.h"
#include "cosim/input_switch.h"
#include "cosim/motor_driver.h"
#include "cosim/plant_config.h"
#include "cosim/plant_sampler.h"
#include "cosim/plant_schedule.h"
#include "cosim/quadrature_encoder.h"
#include "cosim/recording_sink.h"
#include "cosim/run_result.h"
#include "cosim/saturation.h"
#include "cosim/scenario.h"
#include "cosim/serial_port.h"
#include "cosim/step_sequencer.h"
#include "cosim/stimuli.h"
#include "cosim/timed_faults.h"
#include "plant/plant.h"

namespace cosim {

class CsvRecorder;
class SerialLogWriter;
class VcdWriter;
class PinProbe;
class WiringUsage;
class Engine;

struct Progress {
  double simulated_s = 0.0;
  double duration_s = 0.0;
  double wall_s = 0.0;
  double theta_deg = 0.0;
  double cart_position_m = 0.0;
};

// Something that rides along with a run (ISR profiler, TCP serial bridge):
// attaches with the parts, runs outside simavr about every simulated ms.
class EngineHook {
 public:
  virtual ~EngineHook() = default;
  virtual void OnAttach(Engine&) {}
  virtual void OnYield(Engine&, Cycles /*now*/) {}
  virtual void OnMcuReset(Engine&, Cycles /*now*/) {}
  virtual void OnFinish(Engine&, RunResult&) {}
  // Before the VCD header is written (--vcd only): a hook may declare its
  // own signals with AddWire(); they start at 0.
  virtual void OnVcdOpen(Engine&, VcdWriter&) {}
  // simavr returned a stopped or single-stepping CPU (a debugger halted it).
  // A hook that owns the halt serves it (it may block) and returns true;
  // the engine then runs the CPU on. Simulated time does not advance while
  // halted, and the wall time spent here counts neither for pacing nor for
  // the wall-clock limit. Returning false makes it a crash.
  virtual bool OnCpuHalted(Engine&, Cycles /*now*/) { return false; }
};

struct EngineOptions {
  // Where the CSV, VCD and serial log go (created if missing); empty: no files.
  std::filesystem::path out_dir;
  std::string file_stem = "run";  // <out_dir>/<stem>.csv, .vcd, .serial.log
  bool vcd = false;               // also when the scenario asks for it
  bool realtime = false;          // pace simulated time to the wall clock
  double realtime_factor = 1.0;   // simulated seconds per wall second when pacing
  // A pendulum that was up (within this angle of upright, not held) and goes
  // beyond it has fallen: below horizontal by default.
  double fall_angle_rad = std::numbers::pi / 2;
  bool stop_on_fall = false;
  bool stop_on_watchdog_reset = true;
  // A sample with no encoder edge in the last this many cycles is "settled":
  // the firmware's counter must then equal the count sent (the ISR has run).
  std::uint64_t encoder_settle_cycles = 1000;
  bool keep_samples = true;  // RunResult::samples (memory grows with the run)
  bool keep_serial = true;   // RunResult::serial_* and the port's bytes (memory grows with the run)
  // Sees every sample and every byte the firmware sends as the run goes
  // (recording_sink.h); not owned.
  RecordingSink* sink = nullptr;
  // How far the plant is planned ahead of the CPU when nothing else is due
  // [quanta]. Longer: fewer wakes; shorter: less work thrown away when the
  // pins change. Outputs depend on it only through the RK4 sub-steps' ends
  // (FirmwarePlanAhead: at 100, the paper firmware's balance stays within
  // 1.2 mm of waking every quantum; measured 9.3 mm at 128).
  std::uint32_t plan_ahead_quanta = 100;
  // Run the firmware up to the next cycle timer per avr_run instead of one
  // instruction (instruction_batch.h): the same outputs, faster. Off for a
  // run with simavr's GDB stub, which looks for breakpoints between avr_runs.
  bool batch_instructions = true;
  std::function<void(const Progress&)> on_progress;  // about once per wall second
  // Polled where the engine yields: nonzero (the signal's number) ends the
  // run there with outcome kInterrupted, its files complete.
  std::function<int()> stop_requested;
};

class Engine final : private StepTarget, private SonarEchoSource {
 public:
  // Loads the firmware and builds plant and parts. Throws (std::invalid_argument,
  // std::runtime_error) with a one-line message for a bad scenario or firmware.
  explicit Engine(const Scenario& scenario, EngineOptions options = {});
  ~Engine() override;
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  void AddHook(EngineHook* hook) { hooks_.push_back(hook); }
  // A disturbance from outside the scenario (a live view's button, or its
  // replay), applied at the wake at `at` as a `disturb` step would be. `at`
  // must be a quantum boundary no plan has reached yet (EarliestInjectable()
  // or later): the plans before it, and so the run, are then the same
  // whether it was known from the start (a replay) or came mid-run.
  // Throws std::invalid_argument for an `at` a plan has already passed.
  void InjectDisturbance(const DisturbStep& step, Cycles at);
  Cycles EarliestInjectable() const noexcept;
  // Runs once, to the end or to an outcome. Rethrows an engine error (never a
  // firmware fault) after simavr has returned.
  RunResult Run();

  Avr& avr() noexcept { return *avr_; }
  const ElfSymbols& symbols() const noexcept { return symbols_; }
  const plant::Plant& plant() const noexcept { return schedule_->plant(); }
  QuadratureEncoder& encoder() noexcept { return *encoder_; }
  Hcsr04& sonar() noexcept { return *sonar_; }
  MotorDriver& motor() noexcept { return *motor_; }
  SerialPort& serial() noexcept { return *serial_; }
  const Scenario& scenario() const noexcept { return scenario_; }
  Cycles quantum() const noexcept { return quantum_; }
  std::string Describe(std::uint32_t pc_byte_address) const { return symbols_.Describe(pc_byte_address); }

 private:
  // StepTarget
  void Hold(double angle_rad, Cycles now) override;
  void Release(Cycles now) override;
  void Disturb(const DisturbStep& step, Cycles now) override;
  void SerialWrite(const std::string& text, Cycles now) override;
  void Set(const SetStep& step, Cycles now) override;
  void Fault(const FaultStep& step, Cycles now) override;
  void PressPin(const PinStep& step, Cycles now) override;
  bool SerialLineMatches(const std::regex& pattern, std::size_t& cursor) override;
  bool ConditionHolds(const Condition& condition) override;
  // SonarEchoSource
  EchoTiming Ping(Cycles trigger_fall) noexcept override;

  static avr_cycle_count_t OnWakeTimer(avr_t* avr, avr_cycle_count_t when, void* self) noexcept;
  static avr_cycle_count_t OnSampleTimer(avr_t* avr, avr_cycle_count_t when, void* self) noexcept;
  static void OnBridgeChange(void* self, Cycles quantum_end) noexcept;
  static void OnStackAlarm(void* self, const DetectedFault& fault) noexcept;
  void Wake(Cycles now);
  void CutPlan(Cycles at);
  void Plan(Cycles now);
  void TakeSample(Cycles now);
  // The columns of the parts (encoder, sonar, hand) and of the firmware's variables.
  void FillPartColumns(Sample& sample);
  void EmitSaturation(const SaturationSpan& span);
  void CheckEncoderCounter(const Sample& sample, Cycles now);
  void QueueEncoderEdges(Cycles step_start);
  // The steps' side of the run (engine_steps.cpp).
  void PrepareSteps();                  // checks what the steps name, builds the sequencer
  void UpdateStimuli(Cycles now);       // pushes that end, the hand's move
  void UpdateTimedEffects(Cycles now);  // faults that end
  void ApplyFaults(Cycles now);         // after a fault begins or ends
  double SupplyNow_v() const noexcept;
  void ApplyPlantParams(Cycles now);  // the steps' parameters, sag included, from `now`
  Cycles NextEffectEnd() const noexcept { return std::min(stimuli_.next_push_end(), faults_.next_end()); }
  void WatchFall(const Sample& sample, Cycles now);
  void Stop(Outcome outcome, std::string detail, std::optional<FirmwareSite> site) noexcept;
  FirmwareSite SiteHere(Cycles cycle) const;
  void HandleMcuReset();
  void CheckEmulatorLog();
  void OpenRecording();
  void FinishRecording(RunResult& result);
  void Pace(Cycles now, double wall_s);
  void ForwardSerial();
  bool HaltedByHook();
  // The constructor's parts.
  std::int64_t PowerOnCount() const;
  void MakePlant();
  void MakeParts();
  void ResolveFirmwareVariables();
  // Engine::Run's parts, in the order it calls them.
  void AttachParts();
  void StartTimers();
  void RunToYield(avr_cycle_count_t batch_cycles);
  void StopOnCpuState(int state);
  bool BetweenSlices(std::chrono::steady_clock::time_point wall_start, double& last_progress_s);
  void FillPartResults();

  Scenario scenario_;
  EngineOptions options_;
  std::unique_ptr<Avr> avr_;  // first: the parts below unhook from it when destroyed
  ElfSymbols symbols_;
  std::uint32_t f_cpu_hz_;
  Cycles quantum_;
  double quantum_s_;
  Cycles end_;
  Cycles sample_period_;
  Cycles next_sample_{0};

  plant::PlantParams plant_params_;  // as the scenario and its `set` steps have them (no faults)
  SensorParams sensor_params_;
  std::unique_ptr<PlantSchedule> schedule_;  // the plant, planned ahead of the CPU
  std::unique_ptr<PlantSampler> sampler_;    // the plant's columns of the samples
  std::unique_ptr<plant::Encoder> encoder_model_;
  std::unique_ptr<plant::Hcsr04Model> sonar_model_;
  plant::EncoderEdges edges_;
  std::int64_t count_offset_ = 0;  // firmware frame = plant count + offset

  std::unique_ptr<InputPins> pins_;
  std::unique_ptr<InputSwitches> switches_;  // the pins `pin` steps press
  std::unique_ptr<QuadratureEncoder> encoder_;
  std::unique_ptr<Hcsr04> sonar_;
  std::unique_ptr<MotorDriver> motor_;
  std::unique_ptr<WiringUsage> wiring_usage_;
  std::unique_ptr<SerialPort> serial_;
  std::unique_ptr<FaultMonitor> monitor_;
  std::unique_ptr<StepSequencer> sequencer_;
  std::vector<EngineHook*> hooks_;
  std::vector<std::pair<Cycles, DisturbStep>> injected_;  // InjectDisturbance(), by cycle

  std::vector<FirmwareVariable> firmware_vars_;
  int encoder_counter_index_ = -1;               // in firmware_vars_
  std::unique_ptr<CounterCheck> counter_check_;  // writes result_.encoder_check

  std::unique_ptr<CsvRecorder> csv_;
  std::unique_ptr<VcdWriter> vcd_;
  std::unique_ptr<SerialLogWriter> serial_log_;
  std::unique_ptr<PinProbe> probe_;

  // Run state.
  RunResult result_;
  Sample snapshot_;  // the state at the last wake, for wait conditions
  bool have_snapshot_ = false;
  BridgeQuantum last_bridge_;
  Cycles next_wake_{0};
  Cycles changed_quantum_end_{0};  // a pin change the wake does not cover yet
  bool in_wake_ = false;
  Cycles yield_due_{0};
  bool yield_ = false;
  bool stop_ = false;
  bool ran_ = false;
  std::exception_ptr error_;
  void (*normal_run_)(avr_t*) = nullptr;
  std::size_t log_seen_ = 0;
  double halted_wall_s_ = 0.0;  // spent in OnCpuHalted (a debugger holding the CPU)
  // The serial bytes (run indices) given to the sink and the log; the port
  // forgets them unless the result keeps them or a serial wait may read them.
  std::size_t serial_forwarded_ = 0, serial_in_forwarded_ = 0;
  std::size_t serial_cursor_ = 0;  // where the last serial wait left off
  bool serial_waits_ = false;
  Cycles serial_flushed_{0};  // the log holds every line before this

  // The hand, the fall, disturbances and faults with an end time (cosim::steps);
  // their clocks (and the hand's rate) are set once the firmware is loaded.
  Stimuli stimuli_{0.0, std::numbers::pi / 2, 0.0};
  TimedFaults faults_{0.0};
  // Per-consumer random streams (plant::Rng's stream ids); a `set` step that
  // rebuilds a sensor model gives it a stream of its own.
  static constexpr std::uint64_t kEncoderStream = 1;
  static constexpr std::uint64_t kSonarStream = 2;
  bool sonar_dropout_ = false;
  std::uint64_t set_count_ = 0;          // sensor models rebuilt by `set` steps (new noise streams)
  double applied_supply_v_ = 12.0;       // the plant's supply, sag included
  std::optional<bool> stuck_levels_[2];  // encoder A, B: the level a fault holds
};

}  // namespace cosim
