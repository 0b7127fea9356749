#include "cosim/engine.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include "cosim/eeprom_image.h"
#include "cosim/instruction_batch.h"
#include "cosim/wiring_usage.h"
#include "engine_units.h"

extern "C" {
#include <simavr/sim_cycle_timers.h>
}

namespace cosim {

using engine_units::WrapAngle;
namespace {

// How often the engine leaves simavr's loop (wall clock, pacing, progress,
// hooks): every 100 quanta, 1 ms at the default quantum.
constexpr std::uint64_t kYieldQuanta = 100;

}  // namespace

// The run loop: the engine's own job. Its other jobs are in engine_*.cpp:
// assembly, plan, sampling, health, recording, steps.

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
  monitor_->ArmStackFloor(&Engine::OnStackAlarm, this);
  yield_due_ = Cycles{kYieldQuanta * quantum_.count};
  in_wake_ = true;
  Wake(Cycles{0});
  in_wake_ = false;
  if (!stop_) avr_cycle_timer_register(avr, next_wake_.count - avr->cycle, &Engine::OnWakeTimer, this);
  if (!stop_ && next_sample_ < end_) {
    avr_cycle_timer_register(avr, next_sample_.count - avr->cycle, &Engine::OnSampleTimer, this);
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
  if (options_.realtime) Pace(schedule_->start(), wall_s);
  wiring_usage_->Poll();
  for (EngineHook* hook : hooks_) hook->OnYield(*this, schedule_->start());
  if (options_.on_progress && wall_s - last_progress_s >= 1.0) {
    last_progress_s = wall_s;
    const Sample last = sampler_->last().value_or(Sample{});
    options_.on_progress({ToSeconds(schedule_->start(), f_cpu_hz_), scenario_.duration_s, wall_s, last[kColTheta_deg],
                          last[kColCartPosition_m]});
  }
  return true;
}

// The plant's, encoder's and sonar's share of the result.
void Engine::FillPartResults() {
  const plant::State final_state = schedule_->plant().state();
  result_.final_cart_position_m = final_state.cart_pos_m;
  result_.final_theta_deg = WrapAngle(final_state.theta_rad) * kRadToDeg;
  result_.encoder_edges_sent = encoder_->edges_sent();
  result_.encoder_count_sent = encoder_->count_sent();
  result_.encoder_changes_dropped = encoder_->dropped_changes();
  if (encoder_counter_index_ >= 0) {
    if (auto v = avr_->Read(firmware_vars_[std::size_t(encoder_counter_index_)])) {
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
  // simavr's GDB run calls its interpreter itself, whatever core is installed.
  result_.core = avr->gdb == nullptr ? avr_->core() : ExecutionCore::kReference;
  if (avr->gdb != nullptr && avr_->core() == ExecutionCore::kFast) {
    result_.core_note = "not the fast core: simavr's GDB stub runs its own interpreter";
  }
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
  sampler_->FeedSaturation(
      std::min(schedule_->end(), result_.simulated.count > 0 ? result_.simulated : Cycles{avr->cycle}));
  sampler_->CloseSaturation();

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

void Engine::Wake(Cycles now) {
  ++result_.engine_wakes;
  CutPlan(now);
  if (now.count > 0) last_bridge_ = motor_->Quantum(now.count / quantum_.count - 1);
  if (now >= end_) sampler_->FeedSaturation(now);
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
  sampler_->FoldWindow(now);
  sampler_->FeedSaturation(now);
  have_snapshot_ = false;
  snapshot_.cycle = now;
  if (now >= sequencer_->next_due()) sequencer_->Poll(now, *this, result_.step_notes);
  while (!injected_.empty() && injected_.front().first <= now) {
    Disturb(injected_.front().second, now);
    injected_.erase(injected_.begin());
  }
  if (now >= faults_.next_end()) UpdateTimedEffects(now);
  UpdateStimuli(now);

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

// ---------------------------------------------------------------------------
// A debugger holding the CPU, and pacing to the wall clock.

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

}  // namespace cosim
