#include "cosim/instruction_batch.h"

#include <algorithm>

extern "C" {
#include <simavr/sim_cycle_timers.h>
}

namespace cosim {

int RunBatch(avr_t* avr, avr_cycle_count_t max_cycles) noexcept {
  // Set on every call: avr_reset (a watchdog reset) puts the limit back to 1.
  avr->run_cycle_limit = std::max<avr_cycle_count_t>(1, max_cycles);
  // simavr computes run_cycle_count only when it processes, registers or
  // cancels a timer, with the limit of that moment (1 after a reset or an
  // EndBatch, another caller's end cycle), and the cycles a sleep, a wake-up
  // or an interrupt entry add afterwards are not taken off it (our patched
  // interrupt entry processes the timers again, which recounts). Counted here,
  // from now and with this call's limit, the batch cannot depend on any of that.
  const avr_cycle_timer_slot_p next = avr->cycle_timers.timer;
  avr_cycle_count_t to_next = avr->run_cycle_limit;
  if (next != nullptr) to_next = next->when > avr->cycle ? next->when - avr->cycle : 0;
  avr->run_cycle_count = std::clamp<avr_cycle_count_t>(to_next, 1, avr->run_cycle_limit);
  return avr_run(avr);
}

void EndBatch(avr_t* avr) noexcept {
  // Both: a timer registered later in the same instruction computes the count
  // again, bounded by the limit.
  avr->run_cycle_limit = 1;
  avr->run_cycle_count = 1;
}

}  // namespace cosim
