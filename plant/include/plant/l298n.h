#pragma once
// L298N dual H-bridge (one channel): truth table and output voltage.
//
//   ENA IN1 IN2 | mode
//    H   H   L  | forward: +supply on the motor (pushes the cart toward +x)
//    H   L   H  | reverse: -supply
//    H   =   =  | brake ("fast motor stop"): terminals shorted through the bridge
//    L   x   x  | coast ("free running motor stop"): all switches off
// (L298 datasheet, ST, "Bidirectional DC motor control" truth table.)
//
// The Darlington switches drop V_sat(i) = V_knee k(i/i_knee) + R_sat i, with
// the knee k(u) = u / sqrt(1 + u^2) (smooth, odd, cheaper than tanh): a fit of
// the datasheet's "total drop" (1.8 V typ / 3.2 V max at 1 A) tuned to about
// 2 V at 1 A. The same curve serves reverse current (through
// the flyback diodes). In coast the current freewheels through the flyback
// diodes into the supply, clamping the terminals to +-(supply + 2 V_diode)
// until it reaches zero; then the terminals float at the back-EMF.
#include <cmath>

namespace plant {

struct BridgeParams {
  /// Motor supply voltage [V]. Paper, Table II / DESIGN.md: 12 V.
  double supply_voltage_v = 12.0;
  /// Saturation-drop knee voltage [V] (two switches in series). Fit: 1.0 V.
  double drop_knee_v = 1.0;
  /// Current scale of the knee [A] (numerical smoothing of the drop at i = 0). 0.05 A.
  double drop_knee_current_a = 0.05;
  /// Incremental resistance of the drop [ohm]. Fit: 1.0 ohm (2.0 V at 1 A, 3.0 V at 2 A).
  double drop_resistance_ohm = 1.0;
  /// Flyback diode forward voltage [V]. Typical 1N4007 at ~1 A: 1.0 V.
  double diode_forward_v = 1.0;
};

struct BridgePins {
  bool ena = false;
  bool in1 = false;
  bool in2 = false;
  friend constexpr bool operator==(BridgePins, BridgePins) = default;
};

enum class BridgeMode { kForward, kReverse, kBrake, kCoast };

constexpr BridgeMode Decode(BridgePins p) {
  if (!p.ena) return BridgeMode::kCoast;
  if (p.in1 == p.in2) return BridgeMode::kBrake;
  return p.in1 ? BridgeMode::kForward : BridgeMode::kReverse;
}

/// The switches' voltage drop [V] for a motor current [A]; odd in the current.
inline double BridgeDrop_v(const BridgeParams& b, double current_a) {
  const double u = current_a * (1.0 / b.drop_knee_current_a);  // the reciprocal does not wait for the current
  return b.drop_knee_v * u / std::sqrt(1.0 + u * u) + b.drop_resistance_ohm * current_a;
}

/// d(BridgeDrop_v)/di [ohm].
inline double BridgeDropSlope_ohm(const BridgeParams& b, double current_a) {
  const double u = current_a / b.drop_knee_current_a;
  const double root = std::sqrt(1.0 + u * u);
  return b.drop_knee_v / (b.drop_knee_current_a * root * root * root) + b.drop_resistance_ohm;
}

/// Steepest slope of BridgeDrop_v (at i = 0) [ohm]: sets the electrical time constant.
inline double BridgeDropMaxSlope_ohm(const BridgeParams& b) {
  return b.drop_knee_v / b.drop_knee_current_a + b.drop_resistance_ohm;
}

/// Terminal voltage [V] with the bridge conducting (forward/reverse/brake) and
/// the enable held high for a fraction `duty` of the time, the rest treated as
/// a lossless freewheel (the usual "duty x supply" averaged model).
inline double DrivenTerminalVoltage_v(const BridgeParams& b, BridgeMode mode, double duty, double current_a) {
  const double source = mode == BridgeMode::kForward   ? duty * b.supply_voltage_v
                        : mode == BridgeMode::kReverse ? -duty * b.supply_voltage_v
                                                       : 0.0;
  return source - BridgeDrop_v(b, current_a);
}

/// Diode clamp magnitude in coast [V]: supply + two diode drops.
inline double CoastClamp_v(const BridgeParams& b) { return b.supply_voltage_v + 2.0 * b.diode_forward_v; }

/// Terminal voltage [V] in coast: clamped while current flows, else floating at the back-EMF
/// (or clamped if the back-EMF exceeds the clamp, when current starts to flow back).
inline double CoastTerminalVoltage_v(const BridgeParams& b, double current_a, double back_emf_v) {
  const double clamp = CoastClamp_v(b);
  if (current_a > 0.0) return -clamp;
  if (current_a < 0.0) return clamp;
  return back_emf_v > clamp ? clamp : (back_emf_v < -clamp ? -clamp : back_emf_v);
}

}  // namespace plant
