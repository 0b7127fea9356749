#pragma once
// HC-SR04 ultrasonic ranger, as the cosim part needs it: after a trigger pulse
// the module sends its burst, then raises ECHO for the round-trip time of
// flight; with nothing in range ECHO stays high for a fixed timeout instead.
// Sources: the HC-SR04 datasheet (Elec Freaks): 10 us trigger, 8 x 40 kHz burst,
// 2-400 cm, "range = high level time x velocity (340 m/s) / 2", 60 ms cycle;
// speed of sound in air c = 331.3 + 0.606 T m/s (T in deg C).
#include "plant/rng.h"

namespace plant {

struct Hcsr04Params {
  /// Shortest trigger high time the module accepts [s]. Datasheet: 10 us.
  double min_trigger_high_s = 10e-6;
  /// Trigger's falling edge to ECHO rising [s]: the 8-cycle 40 kHz burst (datasheet), 200 us.
  /// Modules measured in the wild show 0.3-0.5 ms; a scenario can set that.
  double echo_delay_s = 8.0 / 40e3;
  /// Closest distance measured [m]. Datasheet: 2 cm.
  double min_range_m = 0.02;
  /// Farthest distance measured [m]. Datasheet: 400 cm.
  double max_range_m = 4.0;
  /// ECHO high time when no echo is heard [s]. Commonly measured ~38 ms.
  double no_echo_width_s = 38e-3;
  /// Air temperature [deg C]. Default 20 deg C.
  double air_temperature_c = 20.0;
  /// Quantisation of the echo width [s]; 0 = continuous (default; the cosim then
  /// quantises to one CPU cycle, 62.5 ns). The datasheet's 0.3 cm resolution is ~17 us.
  double width_resolution_s = 0.0;
  /// Standard deviation of Gaussian jitter on the echo width [s] (beam noise). Default 0.
  double jitter_sigma_s = 0.0;
  /// Probability that a reading is an outlier: a spurious echo from a uniformly random
  /// distance within range [-]. Default 0.
  double outlier_probability = 0.0;
  /// Probability that the echo is lost (no-echo pulse) [-]. Default 0.
  double dropout_probability = 0.0;
  /// The module's echo cycle [s]: the shortest trigger-to-trigger period. Datasheet
  /// (Elec Freaks HC-SR04): "we suggest to use over 60ms measurement cycle, in order to
  /// prevent trigger signal to the echo signal": 60 ms. Advice, not a lockout: the cosim
  /// counts and notes the triggers sooner than this (cosim/hcsr04.h); 0: none counted.
  double min_cycle_s = 60e-3;
  /// A trigger sooner than this after the last answered one gets no answer [s] (a module
  /// that keeps a cycle). Default 0: the module answers whenever its ECHO is low.
  double lockout_s = 0.0;
};

/// Noise for a rig on a bench: 10 us jitter (~1.7 mm), 1 % outliers, 0.5 % dropouts (assumed).
Hcsr04Params Hcsr04TypicalNoise();

/// Speed of sound in air [m/s] at a temperature [deg C].
constexpr double SpeedOfSound_m_per_s(double temperature_c) { return 331.3 + 0.606 * temperature_c; }

/// Round-trip time of flight [s] to a target at distance_m.
constexpr double RoundTrip_s(double distance_m, double temperature_c) {
  return 2.0 * distance_m / SpeedOfSound_m_per_s(temperature_c);
}

/// The ECHO pulse answering one trigger.
struct Echo {
  /// Trigger's falling edge to ECHO rising [s].
  double delay_s;
  /// ECHO high time [s].
  double width_s;
  /// false: nothing heard (out of range or a dropout), width_s is the timeout.
  bool received;
};

class Hcsr04Model {
 public:
  /// Throws std::invalid_argument for bad parameters. The Rng drives the noise.
  explicit Hcsr04Model(const Hcsr04Params& params, Rng rng = Rng(0));

  bool InRange(double distance_m) const {
    return distance_m >= params_.min_range_m && distance_m <= params_.max_range_m;
  }
  /// The answer to a trigger with the target at distance_m (sampled when the burst leaves).
  Echo Measure(double distance_m);

  const Hcsr04Params& params() const { return params_; }

 private:
  double Quantise(double width_s) const;

  Hcsr04Params params_;
  Rng rng_;
};

}  // namespace plant
