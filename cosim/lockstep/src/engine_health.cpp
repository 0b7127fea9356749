// The MCU's health as the run's outcome: a stopped CPU, a stack alarm, a
// watchdog reset (the run goes on through it unless asked not to), simavr's
// log.
#include "cosim/engine.h"

#include <cstdlib>

#include "cosim/instruction_batch.h"
#include "cosim/refused_access.h"

extern "C" {
#include <simavr/sim_cycle_timers.h>
}

namespace cosim {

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

void Engine::OnStackAlarm(void* self, const DetectedFault& fault) noexcept {
  auto* engine = static_cast<Engine*>(self);
  std::optional<FirmwareSite> site;
  try {
    site = FirmwareSite{fault.cycle, fault.pc_byte_address, engine->Describe(fault.pc_byte_address)};
  } catch (...) {
  }
  engine->Stop(fault.outcome, fault.what, std::move(site));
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

}  // namespace cosim
