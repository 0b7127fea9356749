#pragma once
// Switches and buttons at MCU input pins, driven by `pin` steps (scenario.h's
// PinStep): a pin named by any pin step is held at its idle level from the
// start of the run; a step presses it (and later releases it) at exact
// cycles, each change optionally followed by contact bounce.
//
// Bounce: after a change at t, the contact flips 2, 4, 6 or 8 more times at
// times drawn uniformly in (t, t + bounce) and so rests at the new level
// from the last flip on. Drawn from the run's seed (plant::Rng, one stream
// per pin), so a run repeats exactly.
#include <cstdint>
#include <map>
#include <vector>

#include "cosim/avr.h"
#include "cosim/input_pins.h"
#include "cosim/scenario.h"
#include "plant/rng.h"

namespace cosim {

class InputSwitches {
 public:
  // Claims every pin the steps press. Throws std::invalid_argument naming the
  // step's line for a pin a rig signal uses (`wiring`) or one pressed at both levels.
  InputSwitches(Avr& avr, InputPins& pins, const Wiring& wiring, const std::vector<TimedStep>& steps,
                std::uint64_t seed);
  ~InputSwitches();
  InputSwitches(const InputSwitches&) = delete;
  InputSwitches& operator=(const InputSwitches&) = delete;

  void Press(const PinStep& step, Cycles now);
  // A reset empties simavr's cycle timers: the next change is armed again.
  void RearmAfterReset() noexcept;
  std::uint64_t changes_driven() const noexcept { return changes_driven_; }

 private:
  struct Switch {
    DrivenPin pin;
    bool idle_level = true;
    plant::Rng rng;
  };
  static avr_cycle_count_t OnTimer(avr_t* avr, avr_cycle_count_t when, void* self) noexcept;
  // The change at `at` to `level`, then its bounce.
  void Schedule(Switch& sw, Cycles at, bool level, double bounce_s);
  void Arm() noexcept;

  Avr& avr_;
  InputPins& pins_;
  std::map<int, Switch> switches_;  // by Arduino pin
  // Pending changes by cycle; for one cycle, the later scheduled wins.
  std::multimap<std::uint64_t, std::pair<Switch*, bool>> changes_;
  std::uint64_t changes_driven_ = 0;
};

}  // namespace cosim
