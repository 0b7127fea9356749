#pragma once
// HC-SR04 ultrasonic module: watches TRIG, answers on ECHO.
//
// A TRIG pulse of at least 10 us (datasheet) starts a measurement when its
// falling edge arrives; ECHO rises after the burst delay and stays high for
// the round trip to the target at that moment, or for the no-echo pulse
// (~38 ms) when nothing is in range. While a measurement runs the module
// ignores TRIG, as the real module does.
//
// Its echo cycle: the datasheet asks for "over 60ms measurement cycle, in
// order to prevent trigger signal to the echo signal" - the last burst may
// still ring in the room. That is advice, not a lockout: the module's own
// MCU is ready again when ECHO falls, so a sketch that times its pings with
// millis() (59-61 ms apart, as the paper's firmware does) is answered every
// time. So the module answers a trigger it gets while idle, however soon,
// with the target's echo (the model has no room to ring: a real module may
// instead end such an echo early on the last burst's reverberation, a nearer
// reading), and counts every trigger sooner than min_cycle_s after the last
// answered one, for the run's note. lockout_s > 0 models a module that keeps
// its cycle: a trigger sooner than that after the last answered one gets no
// answer at all (no burst, ECHO stays low; pulseIn() times out and reads 0).
#include <cstdint>
#include <optional>

#include "cosim/avr.h"
#include "cosim/input_pins.h"
#include "cosim/scenario.h"

namespace cosim {

// The module's answer to one trigger, in cycles.
struct EchoTiming {
  Cycles delay;  // TRIG falling -> ECHO rising (the burst)
  Cycles width;  // ECHO high time: the round trip, or the no-echo pulse
};

// Where the echo timing comes from (the plant's sonar model in the engine,
// fixed numbers in tests). The burst leaves when TRIG falls, so that is when
// the target's distance is sampled. Called from simavr callbacks: must not throw.
class SonarEchoSource {
 public:
  virtual ~SonarEchoSource() = default;
  virtual EchoTiming Ping(Cycles trigger_fall) noexcept = 0;
};

struct Hcsr04Config {
  PinRef trig;
  PinRef echo;
  double min_trigger_s = 10e-6;  // datasheet: 10 us TTL pulse
  double min_cycle_s = 0.0;      // trigger to trigger, for the count of early pings; 0: none counted
  double lockout_s = 0.0;        // trigger to trigger, else no answer; 0: none
};

class Hcsr04 {
 public:
  Hcsr04(Avr& avr, InputPins& pins, SonarEchoSource& source, const Hcsr04Config& config);
  ~Hcsr04();
  Hcsr04(const Hcsr04&) = delete;
  Hcsr04& operator=(const Hcsr04&) = delete;

  void Attach();
  // After an MCU reset: the module itself was not reset; re-arm its timer.
  void RearmAfterReset() noexcept;
  // A `set` step changed the module's timing: from the next trigger on.
  void SetTiming(double min_trigger_s, double min_cycle_s, double lockout_s);

  std::uint64_t measurements() const noexcept { return measurements_; }
  std::uint64_t ignored_triggers() const noexcept { return ignored_triggers_; }  // while busy (ECHO high)
  // Triggers sooner than min_cycle_s after the last answered one, answered or not.
  std::uint64_t early_triggers() const noexcept { return early_triggers_; }
  // Triggers the idle module got inside its lockout: not answered.
  std::uint64_t lockout_ignored_triggers() const noexcept { return lockout_ignored_triggers_; }
  // The shortest time from one answered trigger to the next trigger, answered or not (none: fewer than two).
  std::optional<Cycles> shortest_trigger_interval() const noexcept { return shortest_interval_; }
  Cycles last_echo_width() const noexcept { return last_width_; }
  bool echo_high() const noexcept { return phase_ == Phase::kEcho; }

 private:
  enum class Phase { kIdle, kBurst, kEcho };
  static void OnTrig(avr_irq_t* irq, std::uint32_t value, void* self) noexcept;
  static avr_cycle_count_t OnTimer(avr_t* avr, avr_cycle_count_t when, void* self) noexcept;
  void Arm(Cycles when) noexcept;

  avr_t* avr_;
  double f_cpu_hz_;
  InputPins& pins_;
  SonarEchoSource& source_;
  Hcsr04Config config_;
  avr_irq_t* trig_irq_ = nullptr;
  DrivenPin echo_;
  std::uint64_t min_trigger_cycles_ = 0;
  std::uint64_t min_cycle_cycles_ = 0;
  std::uint64_t lockout_cycles_ = 0;
  std::optional<Cycles> last_answered_;  // the falling edge of the last answered trigger
  Phase phase_ = Phase::kIdle;
  bool trig_high_ = false;
  Cycles trig_rise_{0};
  Cycles next_event_{0};
  Cycles pending_width_{0};
  Cycles last_width_{0};
  std::uint64_t measurements_ = 0;
  std::uint64_t ignored_triggers_ = 0;
  std::uint64_t early_triggers_ = 0;
  std::uint64_t lockout_ignored_triggers_ = 0;
  std::optional<Cycles> shortest_interval_;
};

}  // namespace cosim
