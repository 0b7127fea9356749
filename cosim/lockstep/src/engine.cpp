#include "cosim/engine.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include "cosim/csv_recorder.h"
#include "cosim/eeprom_image.h"
#include "cosim/firmware_image.h"
#include "cosim/instruction_batch.h"
#include "cosim/pin_probe.h"
#include "cosim/refused_access.h"
#include "cosim/serial_log.h"
#include "cosim/vcd_writer.h"
#include "cosim/wiring_usage.h"
#include "plant/drivetrain.h"
#include "plant/l298n.h"
#include "plant/sonar_mount.h"

extern "C" {
#include <simavr/sim_cycle_timers.h>
}

namespace cosim {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// The angle from upright in [-pi, pi): what a person calls the angle. The
// hanging pendulum (the plant's -pi) reads -180 from the first sample on.
double WrapAngle(double theta_rad) {
  double wrapped = std::remainder(theta_rad, 2.0 * std::numbers::pi);
  if (wrapped >= std::numbers::pi) wrapped -= 2.0 * std::numbers::pi;
  return wrapped;
}

// The slowest arrival at an end stop that counts as a hit [m/s].
constexpr double kEndStopHitSpeed_m_per_s = 0.01;

std::uint64_t SecondsToCycles(double seconds, std::uint32_t f_cpu_hz) {
  return std::uint64_t(std::llround(seconds * double(f_cpu_hz)));
}

// How often the engine leaves simavr's loop (wall clock, pacing, progress,
// hooks): every 100 quanta, 1 ms at the default quantum.
constexpr std::uint64_t kYieldQuanta = 100;

// Where a static variable ends: no stack may grow below it.
std::uint16_t StaticDataEnd(const ElfSymbols& symbols, std::uint32_t ramend) {
  std::uint32_t end = 0;
  for (const ElfSymbol& s : symbols.all()) {
    if (s.is_function || s.address < 0x200 || s.address > ramend) continue;
    end = std::max(end, s.address + s.size_bytes);
  }
  return std::uint16_t(end);
}

}  // namespace

std::string_view OutcomeName(Outcome outcome) noexcept {
  switch (outcome) {
    case Outcome::kCompleted:
      return "completed";
    case Outcome::kFell:
      return "fell";
    case Outcome::kCrashed:
      return "crashed";
    case Outcome::kHung:
      return "hung";
    case Outcome::kWatchdogReset:
      return "watchdog_reset";
    case Outcome::kWallClockLimit:
      return "wall_clock_limit";
    case Outcome::kEmulatorError:
      return "emulator_error";
    case Outcome::kInterrupted:
      return "interrupted";
  }
  return "unknown";
}

// The encoder's count at power-on, in the rig's x4 frame.
std::int64_t Engine::PowerOnCount() const { return std::int64_t(std::llround(sensor_params_.encoder_power_on_count)); }

// The plant and its sensor models, from the scenario's preset, overrides and seed.
void Engine::MakePlant() {
  plant_params_ = MakePlantParams(scenario_.plant_preset, scenario_.plant_overrides);
  sensor_params_ = MakeSensorParams(scenario_.sensor_overrides);
  nominal_supply_v_ = plant_params_.bridge.supply_voltage_v;
  plant::State initial;
  initial.cart_pos_m = scenario_.initial.cart_position_m;
  initial.cart_vel_m_per_s = scenario_.initial.cart_velocity_m_per_s;
  initial.theta_rad = WrapAngle(scenario_.initial.theta_rad);  // hanging is -pi: the encoder reads -1200
  initial.theta_dot_rad_per_s = scenario_.initial.theta_rate_rad_per_s;
  plant_ = std::make_unique<plant::Plant>(plant_params_, initial);
  encoder_model_ = std::make_unique<plant::Encoder>(sensor_params_.encoder, plant::Rng(scenario_.seed, kEncoderStream));
  sonar_model_ = std::make_unique<plant::Hcsr04Model>(sensor_params_.sonar, plant::Rng(scenario_.seed, kSonarStream));
  count_offset_ = PowerOnCount() - encoder_model_->Count(initial.theta_rad);
}

// The parts on the MCU's pins, as the scenario wires them.
void Engine::MakeParts() {
  const std::int64_t power_on_count = PowerOnCount();
  const Wiring& w = scenario_.wiring;
  pins_ = std::make_unique<InputPins>(*avr_);
  encoder_ = std::make_unique<QuadratureEncoder>(*avr_, *pins_,
                                                 QuadratureEncoderConfig{w.encoder_a, w.encoder_b, power_on_count});
  Hcsr04Config sonar_config{w.sonar_trig, w.sonar_echo, sensor_params_.sonar.min_trigger_high_s,
                            sensor_params_.sonar.min_cycle_s, sensor_params_.sonar.lockout_s};
  SonarEchoSource& echo_source = *this;
  sonar_ = std::make_unique<Hcsr04>(*avr_, *pins_, echo_source, sonar_config);
  motor_ = std::make_unique<MotorDriver>(
      *avr_, MotorDriverConfig{w.motor_ena, w.motor_in1, w.motor_in2, w.ena_connected, w.ena_jumpered}, quantum_);
  motor_->Listen(&Engine::OnBridgeChange, this);
  wiring_usage_ = std::make_unique<WiringUsage>(*avr_, w);
  serial_ = std::make_unique<SerialPort>(*avr_);
  switches_ = std::make_unique<InputSwitches>(*avr_, *pins_, w, scenario_.steps, scenario_.seed);
}

// Firmware variables: the listed ones, then the encoder counter if the ELF has it.
void Engine::ResolveFirmwareVariables() {
  const std::int64_t power_on_count = PowerOnCount();
  for (const std::string& spec : scenario_.recording.firmware_symbols) {
    firmware_vars_.push_back(ResolveFirmwareVariable(symbols_, spec));
  }
  const EncoderCounterVariable counter =
      ResolveEncoderCounter(symbols_, scenario_.recording.encoder_counter_symbol, scenario_.recording.encoder_counter);
  result_.encoder_check.unavailable_reason = counter.unusable;
  if (!result_.needs_elf.empty())
    result_.encoder_check.unavailable_reason = "a HEX has no symbols: the counter needs the ELF";
  if (counter.variable) {
    for (std::size_t i = 0; i < firmware_vars_.size(); ++i) {
      if (firmware_vars_[i].name == counter.variable->name) encoder_counter_index_ = int(i);
    }
    if (encoder_counter_index_ < 0) {
      encoder_counter_index_ = int(firmware_vars_.size());
      firmware_vars_.push_back(*counter.variable);
    }
    const FirmwareVariable& v = firmware_vars_[std::size_t(encoder_counter_index_)];
    const double at_reset =
        ReadFirmwareVariable(v, avr_->raw()->data, std::uint32_t(avr_->raw()->ramend) + 1).value_or(0.0);
    counter_check_ = std::make_unique<CounterCheck>(scenario_.recording.encoder_counter, power_on_count,
                                                    std::int64_t(at_reset), counter.wrap_bits, result_.encoder_check);
    encoder_->RecordTurns();  // the check follows the count's path, turn by turn
  }
  if (firmware_vars_.size() > std::size_t(kMaxFirmwareColumns)) {
    throw std::invalid_argument("at most " + std::to_string(kMaxFirmwareColumns) +
                                " firmware variables can be recorded");
  }
  for (const FirmwareVariable& v : firmware_vars_) result_.firmware_columns.push_back("fw_" + v.name);
}

Engine::Engine(const Scenario& scenario, EngineOptions options) : scenario_(scenario), options_(std::move(options)) {
  if (scenario_.controller != Scenario::Controller::kFirmware) {
    throw std::invalid_argument(scenario_.source_file.string() +
                                ": the lockstep engine runs firmware; 'controller: model' is the model runner's");
  }
  if (scenario_.quantum_cycles == 0) throw std::invalid_argument("quantum_cycles must be > 0");
  if (!(scenario_.duration_s > 0.0)) throw std::invalid_argument("duration_s must be > 0");
  if (!(scenario_.recording.sample_period_s > 0.0)) throw std::invalid_argument("sample_period_s must be > 0");

  avr_ = std::make_unique<Avr>(scenario_.firmware);
  LoadInitialEeprom(scenario_.eeprom, *avr_, "atmega2560");
  if (CheckFirmwareFile(scenario_.firmware, "atmega2560") == FirmwareFormat::kElf) {
    symbols_ = ElfSymbols::Read(scenario_.firmware);
  } else {
    result_.needs_elf = HexModeLimits();
  }
  f_cpu_hz_ = avr_->f_cpu_hz();
  quantum_ = Cycles{scenario_.quantum_cycles};
  quantum_s_ = double(quantum_.count) / double(f_cpu_hz_);
  end_ = Cycles{SecondsToCycles(scenario_.duration_s, f_cpu_hz_)};
  sample_period_ = Cycles{std::max<std::uint64_t>(1, SecondsToCycles(scenario_.recording.sample_period_s, f_cpu_hz_))};

  MakePlant();
  MakeParts();
  FaultMonitorConfig monitor;
  monitor.hang_timeout_cycles = SecondsToCycles(scenario_.hang_timeout_s, f_cpu_hz_);
  monitor.code_end_byte = avr_->raw()->codeend;
  monitor.static_data_end = StaticDataEnd(symbols_, avr_->raw()->ramend);
  monitor_ = std::make_unique<FaultMonitor>(avr_->raw(), monitor);

  ResolveFirmwareVariables();
  PrepareSteps();
}

Engine::~Engine() {
  if (avr_) {
    avr_cycle_timer_cancel(avr_->raw(), &Engine::OnWakeTimer, this);
    avr_cycle_timer_cancel(avr_->raw(), &Engine::OnSampleTimer, this);
  }
}

// ---------------------------------------------------------------------------
// The run loop.

void Engine::AttachParts() {
  if (scenario_.wiring.rig_attached) {  // `wiring: none`: the MCU alone, the plant coasts
    encoder_->Attach();
    sonar_->Attach();
    motor_->Attach();
  }
  wiring_usage_->Attach();
  serial_->Attach();
  for (EngineHook* hook : hooks_) hook->OnAttach(*this);
  OpenRecording();
}

// The first wake (it plans) and the wake and sample timers.
void Engine::StartTimers() {
  avr_t* avr = avr_->raw();
  normal_run_ = avr->run;
  if (options_.plan_ahead_quanta == 0) throw std::invalid_argument("plan_ahead_quanta must be > 0");
  monitor_->ArmStackFloor(&Engine::OnStackAlarm, this);
  yield_due_ = Cycles{kYieldQuanta * quantum_.count};
  plan_quanta_ = options_.plan_ahead_quanta;
  in_wake_ = true;
  Wake(Cycles{0});
  in_wake_ = false;
  if (!stop_) avr_cycle_timer_register(avr, next_wake_.count - avr->cycle, &Engine::OnWakeTimer, this);
  if (!stop_ && next_sample_ < end_) {
    avr_cycle_timer_register(avr, next_sample_.count - avr->cycle, &Engine::OnSampleTimer, this);
  }
}

// The CPU left its run state: why, as the run's outcome.
void Engine::StopOnCpuState(int state) {
  avr_t* avr = avr_->raw();
  const Cycles now{avr->cycle};
  if (state == cpu_Done) {
    Stop(Outcome::kHung, "asleep with interrupts disabled", SiteHere(now));
  } else if (auto refused = RefusedAccessOf(*avr)) {
    FirmwareSite site{now, refused->pc_byte_address, Describe(refused->pc_byte_address)};
    Stop(Outcome::kCrashed, std::move(refused->detail), std::move(site));
  } else {
    std::string detail = "simavr stopped the CPU";
    for (auto it = avr_->log().rbegin(); it != avr_->log().rend(); ++it) {
      if (it->level <= LOG_ERROR && it->text.find("avr_sadly_crashed") == std::string::npos) {
        detail = it->text;
        break;
      }
    }
    Stop(Outcome::kCrashed, detail, SiteHere(now));
  }
}

// Runs the MCU until the engine asks for a yield (a wake, a sample, a stop).
void Engine::RunToYield(avr_cycle_count_t batch_cycles) {
  avr_t* avr = avr_->raw();
  while (!yield_) {
    if (avr->run != normal_run_) {
      HandleMcuReset();
      if (stop_) break;
      continue;
    }
    ++result_.simavr_runs;
    const int state = RunBatch(avr, batch_cycles);
    if (state == cpu_Running || state == cpu_Sleeping) continue;
    if ((state == cpu_Stopped || state == cpu_Step || state == cpu_StepDone) && HaltedByHook()) continue;
    StopOnCpuState(state);
    break;
  }
}

// Between two slices: the emulator's log, the wall-clock limit, the serial
// bridge, signals, pacing, hooks and progress; false when the run stops.
bool Engine::BetweenSlices(std::chrono::steady_clock::time_point wall_start, double& last_progress_s) {
  avr_t* avr = avr_->raw();
  CheckEmulatorLog();
  if (stop_) return false;
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count() - halted_wall_s_;
  if (wall_s > scenario_.wall_clock_limit_s) {
    Stop(Outcome::kWallClockLimit,
         "the run took more than " + std::to_string(scenario_.wall_clock_limit_s) + " s of wall-clock time",
         SiteHere(Cycles{avr->cycle}));
    return false;
  }
  ForwardSerial();
  if (options_.stop_requested) {
    if (const int signal_number = options_.stop_requested()) {
      result_.stop_signal = signal_number;
      Stop(Outcome::kInterrupted, "stopped by signal " + std::to_string(signal_number), std::nullopt);
      return false;
    }
  }
  if (options_.realtime) Pace(step_start_, wall_s);
  wiring_usage_->Poll();
  for (EngineHook* hook : hooks_) hook->OnYield(*this, step_start_);
  if (options_.on_progress && wall_s - last_progress_s >= 1.0) {
    last_progress_s = wall_s;
    options_.on_progress({ToSeconds(step_start_, f_cpu_hz_), scenario_.duration_s, wall_s, last_sample_[kColTheta_deg],
                          last_sample_[kColCartPosition_m]});
  }
  return true;
}

// The plant's, encoder's and sonar's share of the result.
void Engine::FillPartResults() {
  avr_t* avr = avr_->raw();
  const plant::State final_state = plant_->state();
  result_.final_cart_position_m = final_state.cart_pos_m;
  result_.final_theta_deg = WrapAngle(final_state.theta_rad) * kRadToDeg;
  result_.encoder_edges_sent = encoder_->edges_sent();
  result_.encoder_count_sent = encoder_->count_sent();
  result_.encoder_changes_dropped = encoder_->dropped_changes();
  if (encoder_counter_index_ >= 0) {
    if (auto v = ReadFirmwareVariable(firmware_vars_[std::size_t(encoder_counter_index_)], avr->data,
                                      std::uint32_t(avr->ramend) + 1)) {
      result_.encoder_count_firmware = std::int64_t(*v);
    }
  }
  result_.sonar_measurements = sonar_->measurements();
  result_.sonar_ignored_triggers = sonar_->ignored_triggers();
  result_.sonar_early_triggers = sonar_->early_triggers();
  result_.sonar_lockout_ignored_triggers = sonar_->lockout_ignored_triggers();
  result_.sonar_min_cycle_s = sensor_params_.sonar.min_cycle_s;
  if (const auto shortest = sonar_->shortest_trigger_interval()) {
    result_.sonar_shortest_trigger_interval_s = ToSeconds(*shortest, f_cpu_hz_);
  }
}

RunResult Engine::Run() {
  if (ran_) throw std::logic_error("Engine::Run called twice");
  ran_ = true;
  avr_t* avr = avr_->raw();

  AttachParts();
  StartTimers();
  // The GDB stub checks breakpoints between avr_runs: one instruction each.
  const avr_cycle_count_t batch_cycles = options_.batch_instructions && avr->gdb == nullptr ? kMaxBatchCycles : 1;
  const auto wall_start = std::chrono::steady_clock::now();
  double last_progress_s = 0.0;
  while (!stop_) {
    yield_ = false;
    RunToYield(batch_cycles);
    if (error_) break;
    if (!BetweenSlices(wall_start, last_progress_s)) break;
  }
  avr_cycle_timer_cancel(avr, &Engine::OnWakeTimer, this);
  avr_cycle_timer_cancel(avr, &Engine::OnSampleTimer, this);
  if (error_) std::rethrow_exception(error_);
  FeedSaturation(std::min(plan_end_, result_.simulated.count > 0 ? result_.simulated : Cycles{avr->cycle}));
  EmitSaturation(saturation_.Close());

  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result_.wall_s = wall_s;
  if (result_.simulated.count == 0) result_.simulated = Cycles{avr->cycle};
  result_.simulated_s = ToSeconds(result_.simulated, f_cpu_hz_);
  result_.realtime_factor = wall_s > 0.0 ? result_.simulated_s / wall_s : 0.0;
  if (result_.outcome == Outcome::kCompleted && result_.fell_at_s) {
    result_.outcome = Outcome::kFell;
    result_.detail = "the pendulum fell at t = " + std::to_string(*result_.fell_at_s) + " s";
  }
  FillPartResults();
  wiring_usage_->Poll();
  result_.wiring_warnings = wiring_usage_->Warnings();
  for (EngineHook* hook : hooks_) hook->OnFinish(*this, result_);
  FinishRecording(result_);
  KeepEeprom(scenario_.eeprom, *avr_);  // whatever the outcome: a board keeps it too
  return std::move(result_);
}

avr_cycle_count_t Engine::OnWakeTimer(avr_t*, avr_cycle_count_t when, void* self) noexcept {
  auto* engine = static_cast<Engine*>(self);
  engine->in_wake_ = true;
  try {
    engine->Wake(Cycles{when});
  } catch (...) {
    engine->error_ = std::current_exception();
    engine->stop_ = true;
  }
  engine->in_wake_ = false;
  if (engine->stop_) {
    engine->yield_ = true;
    return 0;
  }
  return engine->next_wake_.count;
}

avr_cycle_count_t Engine::OnSampleTimer(avr_t*, avr_cycle_count_t when, void* self) noexcept {
  auto* engine = static_cast<Engine*>(self);
  try {
    engine->TakeSample(Cycles{when});
  } catch (...) {
    engine->error_ = std::current_exception();
    engine->stop_ = true;
  }
  if (engine->stop_) {
    engine->yield_ = true;
    EndBatch(engine->avr_->raw());
    return 0;
  }
  engine->next_sample_ += engine->sample_period_;
  return engine->next_sample_ < engine->end_ ? engine->next_sample_.count : 0;  // the end wake takes the last
}

// From inside simavr: a bridge pin changed in the quantum ending at
// quantum_end, so the plan is wrong after it.
void Engine::OnBridgeChange(void* self, Cycles quantum_end) noexcept {
  auto* engine = static_cast<Engine*>(self);
  if (quantum_end >= engine->next_wake_) {
    // Past the wake already set (an instruction ran over it): that wake plans
    // past it and then wakes here.
    if (quantum_end > engine->next_wake_) engine->changed_quantum_end_ = quantum_end;
    return;
  }
  engine->next_wake_ = quantum_end;
  if (engine->in_wake_) return;  // the timer returns next_wake_
  avr_t* avr = engine->avr_->raw();
  avr_cycle_timer_register(avr, quantum_end.count > avr->cycle ? quantum_end.count - avr->cycle : 0,
                           &Engine::OnWakeTimer, engine);
}

void Engine::OnStackAlarm(void* self, const DetectedFault& fault) noexcept {
  auto* engine = static_cast<Engine*>(self);
  std::optional<FirmwareSite> site;
  try {
    site = FirmwareSite{fault.cycle, fault.pc_byte_address, engine->Describe(fault.pc_byte_address)};
  } catch (...) {
  }
  engine->Stop(fault.outcome, fault.what, std::move(site));
}

Cycles Engine::CeilToQuantum(Cycles c) const noexcept {
  const std::uint64_t q = quantum_.count;
  if (c.count > ~std::uint64_t{0} - q) return Cycles{~std::uint64_t{0} / q * q};
  return Cycles{(c.count + q - 1) / q * q};
}

void Engine::Wake(Cycles now) {
  ++result_.engine_wakes;
  CutPlan(now);
  if (now.count > 0) last_bridge_ = motor_->Quantum(now.count / quantum_.count - 1);
  if (now >= end_) FeedSaturation(now);
  if (now.count == 0 || now >= end_) {
    TakeSample(now);
    if (now.count == 0) next_sample_ = sample_period_;
    if (stop_) return;
    if (now >= end_) {
      result_.simulated = now;
      Stop(Outcome::kCompleted, "reached the end time", std::nullopt);
      return;
    }
  }
  FoldWindow(now);
  FeedSaturation(now);
  have_snapshot_ = false;
  snapshot_.cycle = now;
  if (now >= sequencer_->next_due()) sequencer_->Poll(now, *this, result_.step_notes);
  while (!injected_.empty() && injected_.front().first <= now) {
    Disturb(injected_.front().second, now);
    injected_.erase(injected_.begin());
  }
  if (now >= NextEffectEnd()) UpdateTimedEffects(now);
  if (hand_.holding()) UpdateHand(now);

  Plan(now);

  if (auto fault = monitor_->Check(now)) {
    FirmwareSite site{fault->cycle, fault->pc_byte_address, Describe(fault->pc_byte_address)};
    Stop(fault->outcome, fault->what, site);
  }
  if (now >= yield_due_) {
    yield_due_ = now + Cycles{kYieldQuanta * quantum_.count};
    yield_ = true;
  }
}

void Engine::CutPlan(Cycles at) {
  if (at < plan_end_) {
    ++result_.plan_cuts;
    const std::uint64_t lasted = (at - step_start_).count / quantum_.count;
    plan_quanta_ = std::max<std::uint64_t>(1, std::min(plan_quanta_, lasted));
    plant_->RewindTo(double((at - step_start_).count) / double(f_cpu_hz_));
    encoder_->DropAfter(at);
  } else {
    plan_quanta_ = std::min<std::uint64_t>(options_.plan_ahead_quanta, 2 * plan_quanta_);
  }
  // The plan is final up to here: its hits stay. A cart the motor presses
  // against a stop touches it again and again at a fraction of a mm/s: those
  // touches are it resting there, not hits.
  for (const plant::EndStopEvent& event : plant_->end_stop_events()) {
    if (event.impact_speed_m_per_s < kEndStopHitSpeed_m_per_s) continue;
    const EndStopHit hit{ToSeconds(step_start_, f_cpu_hz_) + event.t_s, event.stop == plant::EndStop::kMax,
                         event.impact_speed_m_per_s};
    result_.end_stops.Add(hit, options_.keep_samples);
    if (options_.sink != nullptr) options_.sink->OnEndStopHit(hit);
  }
}

void Engine::Plan(Cycles now) {
  Cycles horizon = now + Cycles{plan_quanta_ * quantum_.count};
  if (const std::optional<Cycles> edge = motor_->PredictedEdge()) {
    // End with the quantum the next edge is expected in: its wake then finds
    // the edge measured, and nothing planned past it is thrown away. An edge
    // late by up to two quanta is waited for a quantum at a time.
    const Cycles edge_quantum_end = CeilToQuantum(*edge + Cycles{1});
    const Cycles full = now + Cycles{options_.plan_ahead_quanta * quantum_.count};
    if (edge_quantum_end > now) {
      horizon = std::min(full, edge_quantum_end);
    } else if ((now - edge_quantum_end).count < 2 * quantum_.count) {
      horizon = now + quantum_;
    }
  }
  horizon = std::min(horizon, CeilToQuantum(sequencer_->next_due()));
  if (!injected_.empty()) horizon = std::min(horizon, injected_.front().first);
  horizon = std::min(horizon, CeilToQuantum(NextEffectEnd()));
  horizon = std::min(horizon, CeilToQuantum(end_));
  // Half the plant's trace for sub-steps, the rest for splits at end-stop impacts.
  const double max_plan_s = double(plant::StepTrace::kMaxPieces / 2) * plant_->substep_s();
  const std::uint64_t max_plan_quanta = std::uint64_t(max_plan_s / quantum_s_);
  horizon = std::min(horizon, now + Cycles{max_plan_quanta * quantum_.count});
  horizon = std::max(horizon, now + quantum_);

  const auto input = [](const BridgeQuantum& b) { return ToPlantInput(b); };
  const BridgeQuantum held = motor_->Held();
  const double span_s = double((horizon - now).count) / double(f_cpu_hz_);
  if (last_bridge_ == held || horizon == now + quantum_) {
    plant_->Advance(span_s, input(last_bridge_));
  } else {
    plant_->Advance(quantum_s_, input(last_bridge_));
    plant_->Continue(span_s - quantum_s_, input(held));
  }
  step_start_ = now;
  plan_end_ = horizon;
  farthest_plan_end_ = std::max(farthest_plan_end_, horizon);
  QueueEncoderEdges(now);

  // A pin that changed after `now` but before this wake ran (OnBridgeChange).
  next_wake_ = changed_quantum_end_ > now ? std::min(horizon, changed_quantum_end_) : horizon;
}

void Engine::QueueEncoderEdges(Cycles step_start) {
  if (!scenario_.wiring.rig_attached) return;
  encoder_model_->CountChangesInStep(plant_->last_step(), edges_);
  for (const plant::EncoderEdge& e : edges_) {
    const Cycles when = step_start + Cycles{SecondsToCycles(e.t_s, f_cpu_hz_)};
    encoder_->QueueCount(when, std::int64_t(e.count) + count_offset_);
  }
}

double Engine::PlanSeconds(Cycles cycle) const noexcept {
  return double((cycle - step_start_).count) / double(f_cpu_hz_);
}

void Engine::FeedSaturation(Cycles upto) {
  const Cycles from = std::max(step_start_, saturation_fed_);
  if (upto <= from) return;
  const double base_s = ToSeconds(step_start_, f_cpu_hz_);
  plant_->ForEachDuty(PlanSeconds(from), PlanSeconds(upto), [&](double a_s, double b_s, double duty) {
    const int direction = duty == 1.0 ? 1 : (duty == -1.0 ? -1 : 0);
    EmitSaturation(saturation_.Feed(base_s + a_s, base_s + b_s, direction));
  });
  saturation_fed_ = upto;
}

void Engine::EmitSaturation(const std::optional<SaturationSpan>& span) {
  if (!span) return;
  if (options_.keep_samples) result_.saturation_spans.push_back(*span);
  if (options_.sink != nullptr) options_.sink->OnSaturationSpan(*span);
}

void Engine::FoldWindow(Cycles now) {
  if (!have_sample_) return;
  const Cycles from = std::max(step_start_, last_sample_.cycle);
  if (now > from) plant_->ForceRangeOfPieces(PlanSeconds(from), PlanSeconds(now), window_lo_n_, window_hi_n_);
}

void Engine::FillPlantColumns(Sample& sample, Cycles now, bool period) {
  const plant::Observation o = plant_->ObserveAt(PlanSeconds(now));
  const plant::State& s = o.state;
  const plant::Actuation& a = o.actuation;
  const plant::Disturbance& d = plant_->disturbance();
  sample.cycle = now;
  sample[kColTime_s] = ToSeconds(now, f_cpu_hz_);
  sample[kColCartPosition_m] = s.cart_pos_m;
  sample[kColCartVelocity_m_per_s] = s.cart_vel_m_per_s;
  sample[kColTheta_deg] = WrapAngle(s.theta_rad) * kRadToDeg;
  sample[kColThetaRate_deg_per_s] = s.theta_dot_rad_per_s * kRadToDeg;
  sample[kColForce_n] = a.force_n;
  sample[kColBridge_v] = a.terminal_v;
  sample[kColMotorCurrent_a] = a.current_a;
  sample[kColDutyNow] = a.duty;
  plant::Actuation mean = a;
  double abs_force_mean_n = std::fabs(a.force_n);
  double lo_n = a.force_n, hi_n = a.force_n;
  if (period && have_sample_ && now > last_sample_.cycle) {
    mean =
        plant::MeanOver(last_integral_, o.integral, ToSeconds(now - last_sample_.cycle, f_cpu_hz_), abs_force_mean_n);
    const Cycles from = std::max(step_start_, last_sample_.cycle);
    plant_->ForceRangeOfPieces(PlanSeconds(from), PlanSeconds(now), window_lo_n_, window_hi_n_);
    // The stages estimate the force inside a sub-step; the true extremes
    // bound the mean, so the mean widens them where the estimate fell short.
    lo_n = std::min({lo_n, window_lo_n_, last_sample_[kColForce_n], mean.force_n});
    hi_n = std::max({hi_n, window_hi_n_, last_sample_[kColForce_n], mean.force_n});
  }
  if (period) last_integral_ = o.integral;
  sample[kColForceMean_n] = mean.force_n;
  sample[kColForceAbsMean_n] = abs_force_mean_n;
  sample[kColForceMin_n] = lo_n;
  sample[kColForceMax_n] = hi_n;
  sample[kColBridgeMean_v] = mean.terminal_v;
  sample[kColMotorCurrentMean_a] = mean.current_a;
  sample[kColDuty] = mean.duty;
  sample[kColEncoderCountSent] = double(encoder_->count_sent());
  sample[kColEncoderEdgesSent] = double(encoder_->edges_sent());
  sample[kColEchoWidth_us] = ToSeconds(sonar_->last_echo_width(), f_cpu_hz_) * 1e6;
  sample[kColDisturbanceCart_n] = d.cart_force_n;
  sample[kColDisturbancePendulum_n] = d.pendulum_force_n;
  sample[kColHeld] = hand_.holding() ? 1.0 : 0.0;
  const avr_t* avr = avr_->raw();
  sample.firmware_count = int(firmware_vars_.size());
  for (std::size_t i = 0; i < firmware_vars_.size(); ++i) {
    sample.firmware[i] =
        ReadFirmwareVariable(firmware_vars_[i], avr->data, std::uint32_t(avr->ramend) + 1).value_or(0.0);
  }
}

// The firmware's counter against the count sent, once no edge is in flight.
void Engine::CheckEncoderCounter(const Sample& sample, Cycles now) {
  if (!counter_check_) return;
  const bool settled =
      encoder_->edges_sent() == 0 || (now - encoder_->last_edge()).count >= options_.encoder_settle_cycles;
  const auto firmware = std::int64_t(sample.firmware[std::size_t(encoder_counter_index_)]);
  for (const std::int64_t turn : encoder_->turns()) counter_check_->Moved(turn);
  encoder_->ClearTurns();
  counter_check_->Observe(now, firmware, encoder_->count_sent(), settled);
}

void Engine::TakeSample(Cycles now) {
  if (have_sample_ && now <= last_sample_.cycle) return;  // the end wake and a sample timer at one cycle
  Sample sample;
  FillPlantColumns(sample, now, true);
  last_sample_ = sample;
  window_lo_n_ = std::numeric_limits<double>::infinity();
  window_hi_n_ = -std::numeric_limits<double>::infinity();
  have_sample_ = true;
  CheckEncoderCounter(sample, now);
  WatchFall(sample, now);

  if (csv_) csv_->Add(sample);
  if (options_.keep_samples) result_.samples.push_back(sample);
  if (options_.sink != nullptr) options_.sink->OnSample(sample);
}

void Engine::ForwardSerial() {
  const auto& out = serial_->from_firmware();
  const std::size_t out_base = serial_->from_firmware_dropped();
  for (; serial_forwarded_ < out_base + out.size(); ++serial_forwarded_) {
    const SerialByte& b = out[serial_forwarded_ - out_base];
    if (options_.sink != nullptr) options_.sink->OnSerialFromFirmware(b);
    if (serial_log_) serial_log_->FromFirmware(b);
  }
  const auto& in = serial_->to_firmware();
  const std::size_t in_base = serial_->to_firmware_dropped();
  for (; serial_in_forwarded_ < in_base + in.size(); ++serial_in_forwarded_) {
    if (serial_log_) serial_log_->ToFirmware(in[serial_in_forwarded_ - in_base]);
  }
  // A byte fed to the firmware is stamped with its timer's cycle, which may
  // trail the CPU a little: lines are placed up to the previous yield.
  if (serial_log_) serial_log_->Flush(serial_flushed_);
  serial_flushed_ = Cycles{avr_->raw()->cycle};
  if (!options_.keep_serial) {
    serial_->DropBefore(serial_waits_ ? std::min(serial_forwarded_, serial_cursor_) : serial_forwarded_,
                        serial_in_forwarded_);
  }
}

void Engine::Stop(Outcome outcome, std::string detail, std::optional<FirmwareSite> site) noexcept {
  if (stop_) return;
  stop_ = true;
  yield_ = true;
  EndBatch(avr_->raw());  // called from inside an instruction (a stack alarm): stop after it
  result_.outcome = outcome;
  try {
    result_.detail = std::move(detail);
  } catch (...) {
  }
  result_.site = std::move(site);
  if (outcome != Outcome::kCompleted && outcome != Outcome::kFell && result_.simulated.count == 0) {
    result_.simulated = Cycles{avr_->raw()->cycle};
  }
}

FirmwareSite Engine::SiteHere(Cycles cycle) const {
  const std::uint32_t pc = avr_->raw()->pc;
  return FirmwareSite{cycle, pc, Describe(pc)};
}

plant::State Engine::StateAtCycle(Cycles cycle) const noexcept {
  const Cycles end = plan_end_;
  const Cycles c = cycle < step_start_ ? step_start_ : (cycle > end ? end : cycle);
  return plant_->StateAt(double((c - step_start_).count) / double(f_cpu_hz_));
}

EchoTiming Engine::Ping(Cycles trigger_fall) noexcept {
  const auto& p = sensor_params_.sonar;
  plant::Echo echo{p.echo_delay_s, p.no_echo_width_s, false};
  try {
    const plant::State s = StateAtCycle(trigger_fall);
    echo = sonar_model_->Measure(plant::DistanceToCart_m(plant_params_.sonar, s.cart_pos_m));
  } catch (...) {
    if (!error_) error_ = std::current_exception();
    stop_ = yield_ = true;
    EndBatch(avr_->raw());
  }
  // A dropout fault silences the echo; the noise stream still advances, so
  // the rest of the run sees the same numbers as without the fault.
  if (sonar_dropout_) echo = {p.echo_delay_s, p.no_echo_width_s, false};
  return {Cycles{SecondsToCycles(echo.delay_s, f_cpu_hz_)}, Cycles{SecondsToCycles(echo.width_s, f_cpu_hz_)}};
}

// ---------------------------------------------------------------------------
// Watchdog resets and simavr's log.

void Engine::HandleMcuReset() {
  avr_t* avr = avr_->raw();
  const Cycles now{avr->cycle};
  ++result_.watchdog_resets;
  result_.watchdog_reset_sites.push_back(SiteHere(now));
  if (options_.stop_on_watchdog_reset) {
    Stop(Outcome::kWatchdogReset, "the watchdog reset the MCU", SiteHere(now));
    return;
  }
  avr_run(avr);  // performs the reset, which empties every cycle timer (and RunBatch sets the limit again)
  const Cycles next = next_wake_;
  avr_cycle_timer_register(avr, next.count > avr->cycle ? next.count - avr->cycle : 0, &Engine::OnWakeTimer, this);
  if (next_sample_ < end_) {
    avr_cycle_timer_register(avr, next_sample_.count > avr->cycle ? next_sample_.count - avr->cycle : 0,
                             &Engine::OnSampleTimer, this);
  }
  encoder_->RearmAfterReset();
  sonar_->RearmAfterReset();
  serial_->RearmAfterReset();
  switches_->RearmAfterReset();
  monitor_->Restart(now);
  normal_run_ = avr->run;
  for (EngineHook* hook : hooks_) hook->OnMcuReset(*this, now);
}

void Engine::CheckEmulatorLog() {
  const auto& log = avr_->log();
  for (; log_seen_ < log.size(); ++log_seen_) {
    const AvrLogLine& line = log[log_seen_];
    const std::string& t = line.text;
    if (t.find("Invalid Opcode") != std::string::npos) {
      // "CORE: *** 1a2b: Invalid Opcode SP=..." carries the exact PC.
      FirmwareSite site = SiteHere(Cycles{avr_->raw()->cycle});
      const auto stars = t.find("*** ");
      if (stars != std::string::npos) {
        site.pc_byte_address = std::uint32_t(std::strtoul(t.c_str() + stars + 4, nullptr, 16));
        site.symbol = Describe(site.pc_byte_address);
      }
      Stop(Outcome::kCrashed, "invalid opcode", site);
      return;
    }
    const bool fidelity = line.level <= LOG_ERROR || t.find("UNSUPPORTED") != std::string::npos ||
                          t.find("unsupported") != std::string::npos || t.find("pool") != std::string::npos;
    if (!fidelity) continue;
    result_.emulator_messages.push_back(t);
    // A UART overrun is the firmware's doing (it read too slowly), not the emulator's.
    if (t.find("overrun") != std::string::npos) continue;
    Stop(Outcome::kEmulatorError, "simavr: " + t, SiteHere(Cycles{avr_->raw()->cycle}));
    return;
  }
}

bool Engine::HaltedByHook() {
  const auto start = std::chrono::steady_clock::now();
  bool held = false;
  for (EngineHook* hook : hooks_) {
    if (hook->OnCpuHalted(*this, Cycles{avr_->raw()->cycle})) {
      held = true;
      break;
    }
  }
  halted_wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return held;
}

void Engine::Pace(Cycles now, double wall_s) {
  const double target_wall_s = ToSeconds(now, f_cpu_hz_) / options_.realtime_factor;
  if (target_wall_s > wall_s) std::this_thread::sleep_for(std::chrono::duration<double>(target_wall_s - wall_s));
}

// ---------------------------------------------------------------------------
// Files.

void Engine::OpenRecording() {
  if (options_.out_dir.empty()) return;
  std::filesystem::create_directories(options_.out_dir);
  const auto base = options_.out_dir / options_.file_stem;
  if (scenario_.recording.serial_log) {
    serial_log_ = std::make_unique<SerialLogWriter>(std::filesystem::path(base.string() + ".serial.log"), f_cpu_hz_);
  }
  if (scenario_.recording.csv) {
    csv_ = std::make_unique<CsvRecorder>(std::filesystem::path(base.string() + ".csv"), result_.firmware_columns);
  }
  if (options_.vcd || scenario_.recording.vcd) {
    vcd_ = std::make_unique<VcdWriter>(std::filesystem::path(base.string() + ".vcd"), f_cpu_hz_);
    const Wiring& w = scenario_.wiring;
    std::vector<PinProbe::Signal> signals = {
        {"encoder_a", w.encoder_a},   {"encoder_b", w.encoder_b}, {"sonar_trig", w.sonar_trig},
        {"sonar_echo", w.sonar_echo}, {"motor_ena", w.motor_ena}, {"motor_in1", w.motor_in1},
        {"motor_in2", w.motor_in2},
    };
    probe_ = std::make_unique<PinProbe>(*avr_, *vcd_, signals);
    for (EngineHook* hook : hooks_) hook->OnVcdOpen(*this, *vcd_);
    vcd_->Begin(Cycles{avr_->raw()->cycle}, probe_->CurrentValues());
  }
}

void Engine::FinishRecording(RunResult& result) {
  ForwardSerial();
  if (options_.keep_serial) {
    result.serial_from_firmware = serial_->from_firmware();
    result.serial_to_firmware = serial_->to_firmware();
  }
  if (options_.out_dir.empty()) return;
  const auto base = options_.out_dir / options_.file_stem;
  if (csv_) {
    csv_->Commit();
    result.csv_path = csv_->path();
  }
  if (vcd_) {
    probe_.reset();  // no more changes
    vcd_->Commit(result.simulated);
    result.vcd_path = base.string() + ".vcd";
  }
  if (serial_log_) {
    serial_log_->Commit();
    result.serial_log_path = base.string() + ".serial.log";
  }
}

}  // namespace cosim
