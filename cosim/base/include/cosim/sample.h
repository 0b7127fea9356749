#pragma once
// One row of the recording: what the plant, the bridge and the firmware
// showed at one instant, and what a meter showed over the sample period
// before it. Plain data (no simavr), so the model-in-the-loop runner records
// with the same Recorder and the verdict reads the same rows.
//
// Columns (CSV header names; units in the names). "instant": the value at
// time_s; "period": over the sample period that ends at time_s (the first
// row: its instant value), from the plant's exact integrals, so a PWM whose
// period divides the sample period cannot alias into it.
//   time_s                 simulated time of the sample
//   cart_position_m        instant; cart position along the rail, +x away from the sonar
//   cart_velocity_m_per_s  instant
//   theta_deg              instant; pendulum angle in [-180, 180), 0 upright,
//                          anticlockwise positive (hanging reads -180)
//   theta_rate_deg_per_s   instant
//   force_n                instant; actuator force on the cart (belt or ideal actuator)
//   force_mean_n           period mean of force_n
//   force_abs_mean_n       period mean of |force_n| (control effort = its integral)
//   force_min_n            period minimum of force_n (at the integrator's knots)
//   force_max_n            period maximum of force_n
//   bridge_v               instant; voltage the bridge puts on the motor terminals
//   bridge_mean_v          period mean of bridge_v
//   motor_current_a        instant; armature current
//   motor_current_mean_a   period mean of motor_current_a
//   duty                   period mean of the bridge's effective duty, [-1, 1]:
//                          (time driving forward - time driving reverse) / time,
//                          in every drive mode (README: "Drive modes")
//   duty_now               instant effective duty, as the plant applies it (the
//                          quantum's average, one quantum after the pins)
//   encoder_count_sent     instant; the count whose phase is on the encoder pins, in the
//                          rig's frame: x4, from the encoder's power-on count (-1200
//                          hanging) + net edges; a firmware's own counter may use
//                          another convention (no_encoder_loss maps between them)
//   encoder_edges_sent     edges sent so far
//   echo_width_us          width of the last ECHO pulse sent
//   disturbance_cart_n     instant; external force on the cart
//   disturbance_pendulum_n instant; external force on the pendulum
//   held                   1 while the hand holds the pendulum
//   fw_<symbol>            instant; firmware variables read from SRAM by ELF symbol
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "cosim/cycles.h"

namespace cosim {

enum SampleColumn : int {
  kColTime_s,
  kColCartPosition_m,
  kColCartVelocity_m_per_s,
  kColTheta_deg,
  kColThetaRate_deg_per_s,
  kColForce_n,
  kColForceMean_n,
  kColForceAbsMean_n,
  kColForceMin_n,
  kColForceMax_n,
  kColBridge_v,
  kColBridgeMean_v,
  kColMotorCurrent_a,
  kColMotorCurrentMean_a,
  kColDuty,
  kColDutyNow,
  kColEncoderCountSent,
  kColEncoderEdgesSent,
  kColEchoWidth_us,
  kColDisturbanceCart_n,
  kColDisturbancePendulum_n,
  kColHeld,
  kSampleColumnCount
};

struct SampleColumnSpec {
  std::string_view name;
  bool integer;  // printed without a fraction
};

inline constexpr std::array<SampleColumnSpec, kSampleColumnCount> kSampleColumns = {{
    {"time_s", false},
    {"cart_position_m", false},
    {"cart_velocity_m_per_s", false},
    {"theta_deg", false},
    {"theta_rate_deg_per_s", false},
    {"force_n", false},
    {"force_mean_n", false},
    {"force_abs_mean_n", false},
    {"force_min_n", false},
    {"force_max_n", false},
    {"bridge_v", false},
    {"bridge_mean_v", false},
    {"motor_current_a", false},
    {"motor_current_mean_a", false},
    {"duty", false},
    {"duty_now", false},
    {"encoder_count_sent", true},
    {"encoder_edges_sent", true},
    {"echo_width_us", false},
    {"disturbance_cart_n", false},
    {"disturbance_pendulum_n", false},
    {"held", true},
}};

// Firmware variables recorded per sample (fixed, so a Sample never allocates).
inline constexpr int kMaxFirmwareColumns = 16;

struct Sample {
  Cycles cycle;
  std::array<double, kSampleColumnCount> values{};
  std::array<double, kMaxFirmwareColumns> firmware{};
  int firmware_count = 0;

  double operator[](SampleColumn c) const noexcept { return values[c]; }
  double& operator[](SampleColumn c) noexcept { return values[c]; }
};

// The fixed column of a CSV header name, if it is one.
std::optional<SampleColumn> FindSampleColumn(std::string_view name) noexcept;

}  // namespace cosim
