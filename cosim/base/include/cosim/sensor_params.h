#pragma once
#include "plant/encoder.h"
#include "plant/hcsr04.h"

namespace cosim {

// The sensors' settings a scenario can change, with the engine's own knobs.
struct SensorParams {
  plant::EncoderParams encoder;
  plant::Hcsr04Params sonar;
  // The firmware's count at power-on, i.e. the count of the starting angle in
  // its frame (the paper: hanging = -1200). "encoder.power_on_count".
  double encoder_power_on_count = -1200;
  // How fast the "hand" moves the pendulum to a held angle [rad/s];
  // "hand.max_rate_rad_per_s". A person: about half a turn per second.
  double hand_max_rate_rad_per_s = 3.14159265358979323846;
};

}  // namespace cosim
