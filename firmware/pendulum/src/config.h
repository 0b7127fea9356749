#pragma once
// Every pin, sample time, limit and gain of the pendulum sketch, with its unit.
// Plain constants (no Arduino headers) so the host unit tests see the same values.
//
// Sign conventions used throughout (this firmware also runs in the co-simulator,
// whose defaults assume the same):
//  - x: cart distance from the HC-SR04, in cm; "+x" is away from the sensor.
//  - angle: encoder pulses from upright, anticlockwise positive (paper, Sec. III),
//    2400 pulses/rev, hanging down = -1200. A positive angle means the pendulum's
//    top leans towards -x (towards the sensor), i.e. the angle grows when the cart
//    accelerates towards +x.
//  - motor output > 0 drives the cart towards +x: IN1 HIGH, IN2 LOW.
#include <stdint.h>

#include "pid.h"

namespace fw {
namespace config {

// ---- Identity ----------------------------------------------------------------
static const char kFirmwareName[] = "pendulum-cascade-pid";
static const char kFirmwareVersion[] = "1.0.0";

// ---- Pins (Arduino Mega 2560 pin numbers) -----------------------------------
// Encoder channels must be on PE4/PE5: the ISR reads both from PINE in one read.
static const uint8_t kPinEncoderA = 2;    // PE4, INT4 (Omron E6B2-CWZ6C phase A, open collector)
static const uint8_t kPinEncoderB = 3;    // PE5, INT5 (phase B, open collector)
static const uint8_t kEncoderPinMaskA = 1u << 4;  // A = PINE bit 4
static const uint8_t kEncoderPinMaskB = 1u << 5;  // B = PINE bit 5
static const uint8_t kPinMotorEnable = 5;  // PE3, OC3A: analogWrite, Timer3 phase-correct 490.2 Hz -> L298N ENA
static const uint8_t kPinMotorIn1 = 22;    // PA0 -> L298N IN1
static const uint8_t kPinMotorIn2 = 23;    // PA1 -> L298N IN2
static const uint8_t kPinSonarTrigger = 24;  // PA2 -> HC-SR04 TRIG
static const uint8_t kPinSonarEcho = 25;     // PA3 <- HC-SR04 ECHO

// ---- Serial -------------------------------------------------------------------
static const uint32_t kSerialBaud = 115200;   // UART0, 8N1
static const uint32_t kTelemetryPeriod_ms = 20;  // 50 lines/s, ~45 chars each: ~20% of the link

// ---- Encoder --------------------------------------------------------------------
static const int32_t kEncoderPulsesPerRev = 2400;  // 600 ppr, x4 decoding
static const int32_t kEncoderCountAtPowerOn = -1200;  // the pendulum hangs down at power-on

// ---- HC-SR04 ---------------------------------------------------------------------
static const uint32_t kSonarPeriod_ms = 60;   // datasheet: >= 60 ms between measurements
static const uint16_t kSonarTriggerPulse_us = 10;  // datasheet: >= 10 us TRIG high
static const float kAirTemperature_C = 20.0f;  // speed of sound 331.3 + 0.606 T = 343.4 m/s
static const float kSonarMinDistance_cm = 2.0f;   // datasheet minimum range
static const float kSonarMaxDistance_cm = 60.0f;  // past the 50 cm travel limit: an echo from elsewhere
// pulseIn's timeout covers the wait for the echo to rise plus its width, and the
// loop is blocked that long: the round trip of kSonarMaxDistance_cm (3.5 ms) plus
// the module's ~0.5 ms burst delay, with margin. A lost echo (the HC-SR04 then
// holds ECHO for ~38 ms) thus delays one angle sample by at most 5 ms.
static const uint32_t kSonarTimeout_us = 5000;
// This many failed pings in a row (0.6 s) and the position is considered lost:
// the controller stops, since the travel limit cannot be enforced blind.
static const uint8_t kSonarLostAfterFailures = 10;

// ---- Motor / L298N ------------------------------------------------------------------
static const uint8_t kMotorMinPwm = 50;   // paper Sec. IV: non-zero demand maps to 50..255
static const uint8_t kMotorMaxPwm = 255;

// ---- Supervisor ---------------------------------------------------------------------------
static const bool kEnabledAtPowerOn = true;
static const int32_t kCatchWindow_pulses = 33;   // +-5.0 deg: arm when held this close to upright
static const uint32_t kCatchHold_ms = 200;       // ...for this long (not a swing through upright)
static const int32_t kFallAngle_pulses = 200;    // +-30 deg: give up, motor off
static const float kTravelMin_cm = 3.0f;   // never drive further towards the sensor than this
static const float kTravelMax_cm = 50.0f;  // ...nor further away than this

// ---- Angle PID (inner loop): input pulses, output PWM demand -255..255 ----------
// Table III, experimental column ("exact values"), as entered into PID_v1's SetTunings:
// kp in PWM/pulse, ki in PWM/(pulse s), kd in PWM s/pulse.
// PENDULUM_ANGLE_KP: a build may set another with -D (a gain variant for
// `cosim compare`; firmware/pendulum/CMakeLists.txt builds one).
#ifndef PENDULUM_ANGLE_KP
#define PENDULUM_ANGLE_KP 30.0f
#endif
static const float kAngleKp = PENDULUM_ANGLE_KP;
static const float kAngleKi = 28.6f;
static const float kAngleKd = 0.1f;
static const PidDirection kAngleDirection = PidDirection::kDirect;  // angle > 0 -> drive towards -x
// 5 ms (200 Hz), not PID_v1's default 100 ms: the upright pendulum diverges at
// ~6.2 rad/s (e-folding 160 ms) and kp = 30 PWM/pulse saturates the motor 1.3 deg
// from upright, so a 100 ms sample is a bang-bang limit cycle that falls. 5 ms also
// leaves room for the sonar's blocking pulseIn (0.6 ms per 10 cm) between samples.
static const uint32_t kAngleSampleTime_ms = 5;
static const float kAngleOutputMin = -255.0f;
static const float kAngleOutputMax = 255.0f;

// ---- Position PID (outer loop): input cm, output angle setpoint in pulses -------
// Table III experimental column: kp in pulses/cm, ki in pulses/(cm s), kd in pulses s/cm.
static const float kPositionKp = 0.1945f;
static const float kPositionKi = 0.0f;
static const float kPositionKd = 0.000357f;
// REVERSE: to move towards +x the pendulum must lean towards +x, which is a
// negative angle. The paper ran it DIRECT (PID_v1 takes no negative gains, Sec. V.C)
// and pushed the cart by hand instead; "dir p d" restores that.
static const PidDirection kPositionDirection = PidDirection::kReverse;
// One new position per ping, so the outer loop samples at the ping rate.
static const uint32_t kPositionSampleTime_ms = kSonarPeriod_ms;
static const float kPositionOutputMin = -20.0f;  // angle setpoint limit, pulses (+-3 deg)
static const float kPositionOutputMax = 20.0f;
static const float kPositionSetpoint_cm = 10.0f;  // the paper's reference input

}  // namespace config
}  // namespace fw
