#pragma once
// What a number in a scenario measures; cosim/units.h parses and names the
// units of each.

namespace cosim {

enum class Dimension {
  kDimensionless,    // plain number, no unit allowed
  kLength,           // m
  kTime,             // s
  kForce,            // N
  kAngle,            // rad
  kVoltage,          // V
  kCurrent,          // A
  kTemperature,      // degC (not K: the speed-of-sound formula is in degC)
  kMass,             // kg
  kVelocity,         // m/s
  kAngularVelocity,  // rad/s
  kFrequency,        // Hz
  kInertia,          // kg m^2
  kTorque,           // N m
  kResistance,       // ohm
  kInductance,       // H
  kLinearDamping,    // N s/m
  kRotaryDamping,    // N m s/rad
  kImpulse,          // N s
  kPercent,          // %, kept in percent
  kAcceleration,     // m/s^2
  kTorqueConstant,   // N m/A (= V s/rad)
};

}  // namespace cosim
