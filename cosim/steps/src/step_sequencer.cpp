#include "cosim/step_sequencer.h"

#include <stdexcept>
#include <type_traits>

namespace cosim {
namespace {

std::string At(const TimedStep& s) {
  return s.source_line > 0 ? "step at line " + std::to_string(s.source_line) : std::string("step");
}

bool IsWait(const StepAction& a) {
  return std::holds_alternative<WaitSerialStep>(a) || std::holds_alternative<WaitUntilStep>(a);
}

}  // namespace

StepSequencer::StepSequencer(const std::vector<TimedStep>& steps, double f_cpu_hz, Cycles poll_period)
    : f_cpu_hz_(f_cpu_hz), poll_period_(poll_period) {
  for (const TimedStep& s : steps) {
    if (!(s.time_s >= 0.0)) throw std::invalid_argument(At(s) + ": time must be >= 0");
    Prepared p{s, FromSeconds(s.time_s, f_cpu_hz), Cycles{0}, std::nullopt};
    if (const auto* w = std::get_if<WaitSerialStep>(&s.action)) {
      try {
        p.pattern.emplace(w->pattern, std::regex::ECMAScript);
      } catch (const std::regex_error& e) {
        throw std::invalid_argument(At(s) + ": wait_serial pattern '" + w->pattern + "' is not a valid regex");
      }
      p.timeout = FromSeconds(w->timeout_s, f_cpu_hz);
    } else if (const auto* u = std::get_if<WaitUntilStep>(&s.action)) {
      p.timeout = FromSeconds(u->timeout_s, f_cpu_hz);
    }
    steps_.push_back(std::move(p));
  }
  ScheduleCurrent();
}

void StepSequencer::ScheduleCurrent() noexcept {
  if (index_ >= steps_.size()) {
    next_due_ = Cycles{std::numeric_limits<std::uint64_t>::max()};
    return;
  }
  const Prepared& p = steps_[index_];
  due_ = p.step.anchor == TimedStep::Anchor::kAt ? p.offset : previous_end_ + p.offset;
  next_due_ = due_;
}

void StepSequencer::Poll(Cycles now, StepTarget& target, std::vector<std::string>& notes) {
  while (index_ < steps_.size() && now >= next_due_) {
    Prepared& p = steps_[index_];
    const StepAction& action = p.step.action;
    if (IsWait(action)) {
      if (!waiting_) {
        waiting_ = true;
        wait_started_ = now;
      }
      bool done = false;
      if (const auto* w = std::get_if<WaitSerialStep>(&action)) {
        (void)w;
        done = target.SerialLineMatches(*p.pattern, serial_cursor_);
      } else {
        done = target.ConditionHolds(std::get<WaitUntilStep>(action).condition);
      }
      if (!done && now - wait_started_ >= p.timeout) {
        notes.push_back(At(p.step) + ": wait timed out after " +
                        std::to_string(ToSeconds(now - wait_started_, f_cpu_hz_)) + " s");
        done = true;
      }
      if (!done) {
        next_due_ = now + poll_period_;
        return;
      }
      waiting_ = false;
      previous_end_ = now;
    } else {
      std::visit(
          [&](const auto& a) {
            using T = std::decay_t<decltype(a)>;
            if constexpr (std::is_same_v<T, HoldStep>)
              target.Hold(a.angle_rad, now);
            else if constexpr (std::is_same_v<T, ReleaseStep>)
              target.Release(now);
            else if constexpr (std::is_same_v<T, DisturbStep>)
              target.Disturb(a, now);
            else if constexpr (std::is_same_v<T, SerialWriteStep>)
              target.SerialWrite(a.text, now);
            else if constexpr (std::is_same_v<T, SetStep>)
              target.Set(a, now);
            else if constexpr (std::is_same_v<T, FaultStep>)
              target.Fault(a, now);
            else if constexpr (std::is_same_v<T, PinStep>)
              target.PressPin(a, now);
          },
          action);
      // Instant steps end when they were due (not at the quantum boundary
      // that ran them), so a chain of `after` steps does not drift.
      if (due_ > previous_end_) previous_end_ = due_;
    }
    ++index_;
    ScheduleCurrent();
  }
}

}  // namespace cosim
