#pragma once
// Running simavr a batch of instructions per avr_run: every instruction up to
// the next cycle timer, where one avr_run is otherwise one instruction.
//
// simavr's core (avr_run_one) keeps executing while the CPU runs, no interrupt
// is to be looked at (interrupt_state == 0) and run_cycle_count cycles are
// left; avr_run then processes the cycle timers and services interrupts as it
// does after a single instruction. Every timer therefore still fires at the
// first instruction boundary at or after its cycle, and everything between
// two timers is what single steps would do: batching moves nothing as long as
// whatever must see an instruction boundary is a cycle timer (the engine's
// wakes, the parts' edges, the profiler's after-instruction timers) or stops
// the CPU (a crash, a sleep), or calls EndBatch.
extern "C" {
#include <simavr/sim_avr.h>
}

namespace cosim {

// Cycles one avr_run may run for when batching; a timer always comes first.
inline constexpr avr_cycle_count_t kMaxBatchCycles = avr_cycle_count_t{1} << 20;

// One avr_run of at most `max_cycles` cycles (1: a single instruction, as
// simavr does by default), ending at the next cycle timer. Returns the state.
int RunBatch(avr_t* avr, avr_cycle_count_t max_cycles) noexcept;

// Ends the current batch after the instruction executing now: for a callback
// from inside an instruction that stops the run (a fault, an engine stop).
void EndBatch(avr_t* avr) noexcept;

}  // namespace cosim
