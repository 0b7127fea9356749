#pragma once
// Runs a scenario's timed steps in order at quantum boundaries. `at` steps
// are due at an absolute time, `after` steps at a delay after the end of the
// previous step; a wait step ends when its condition holds (checked at each
// sample) or when its timeout passes (noted, and the sequence goes on).
#include <cstdint>
#include <limits>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "cosim/cycles.h"
#include "cosim/scenario.h"

namespace cosim {

// What the steps act on (the engine).
class StepTarget {
 public:
  virtual ~StepTarget() = default;
  virtual void Hold(double angle_rad, Cycles now) = 0;
  virtual void Release(Cycles now) = 0;
  virtual void Disturb(const DisturbStep& step, Cycles now) = 0;
  virtual void SerialWrite(const std::string& text, Cycles now) = 0;
  virtual void Set(const SetStep& step, Cycles now) = 0;
  virtual void Fault(const FaultStep& step, Cycles now) = 0;
  virtual void PressPin(const PinStep& step, Cycles now) = 0;
  // A line received since `cursor` (a byte index, advanced) matches.
  virtual bool SerialLineMatches(const std::regex& pattern, std::size_t& cursor) = 0;
  virtual bool ConditionHolds(const Condition& condition) = 0;
};

class StepSequencer {
 public:
  // Throws std::invalid_argument for a step it cannot run (bad regex, ...),
  // naming the scenario line.
  StepSequencer(const std::vector<TimedStep>& steps, double f_cpu_hz, Cycles poll_period);

  // The first boundary at which Poll has anything to do.
  Cycles next_due() const noexcept { return next_due_; }
  // Runs every step due at `now`; notes (timeouts) are appended to `notes`.
  void Poll(Cycles now, StepTarget& target, std::vector<std::string>& notes);
  bool finished() const noexcept { return index_ >= steps_.size(); }

 private:
  struct Prepared {
    TimedStep step;
    Cycles offset;   // time_s in cycles
    Cycles timeout;  // wait steps
    std::optional<std::regex> pattern;
  };
  void ScheduleCurrent() noexcept;

  std::vector<Prepared> steps_;
  double f_cpu_hz_;
  Cycles poll_period_;
  std::size_t index_ = 0;
  Cycles previous_end_{0};
  Cycles due_{0};
  bool waiting_ = false;
  Cycles wait_started_{0};
  std::size_t serial_cursor_ = 0;
  Cycles next_due_{std::numeric_limits<std::uint64_t>::max()};
};

}  // namespace cosim
