#pragma once
// Every parameter of the plant, as one aggregate a scenario can override field
// by field, with the two presets of the paper.
#include "plant/cart_pendulum.h"
#include "plant/dc_motor.h"
#include "plant/disturbance.h"
#include "plant/drivetrain.h"
#include "plant/friction.h"
#include "plant/l298n.h"
#include "plant/sonar_mount.h"
#include "plant/track.h"

namespace plant {

/// How the armature current is integrated.
enum class ElectricalModel {
  /// Dynamic (a state, exponential RK4, sub-steps of at most half the time
  /// constant of the bridge drop's knee) unless that would mean sub-steps 8x shorter than the cosim's
  /// 10 us quantum (or max_substep_s if shorter); then quasi-static. With the default motor (L/R_max = 72 us) it is
  /// dynamic.
  kAuto,
  kDynamic,      ///< always a state; sub-steps shortened as needed for stability
  kQuasiStatic,  ///< L taken as 0: the current solves v(i) = R i + emf at every instant
};

struct IntegratorParams {
  /// Longest RK4 sub-step [s], taken wherever the bridge drop's knee does not
  /// stiffen the current: the current's linear decay (R + the drop's linear
  /// part over L) is exact in a step (exponential RK4, Plant::Rk4), so L/R does not
  /// bound it. Near zero current in a driven bridge the step is half the
  /// knee's time constant (Dynamics::StepLimit_s), 50 us with the default
  /// motor. The mechanics' fastest rates, the hand's 126 rad/s (20 Hz) and the
  /// cart's Coulomb band at 220 /s, give h lambda <= 0.22 at 1 ms, where RK4
  /// is accurate to 5e-6 per step. The cosim plans the plant
  /// ahead over many 10 us quanta, so a sub-step spans several.
  double max_substep_s = 1e-3;
  ElectricalModel electrical = ElectricalModel::kAuto;
  /// The shortest time the bridge input is held [s]: the cosim's quantum,
  /// which the engine sets. kAuto compares the current's time constant to it.
  double input_hold_s = 10e-6;
};

struct IdealActuatorParams {
  /// Saturation of the ideal force actuator [N]. Reproduction notes: +-12 N.
  double max_force_n = 12.0;
};

struct PlantParams {
  CartPendulumParams cart_pendulum;
  FrictionParams friction;
  TrackParams track;
  MotorParams motor = DefaultGearmotor();
  BeltDriveParams belt;
  BridgeParams bridge;
  IdealActuatorParams ideal;
  HandParams hand;
  SonarMount sonar;
  IntegratorParams integrator;
};

/// Table I of the paper, frictionless like its simulation.
PlantParams Table1();

/// Fig. 12: pendulum mass 0.6 kg, length 0.5 m (uniform rod: COM 0.25 m,
/// I = m l^2/12 = 0.0125 kg m^2), with a rail long enough (+-3 m) that the
/// stops do not act (the paper: a 160 cm rail would be needed).
PlantParams Fig12Heavy();

/// Throws std::invalid_argument("plant.<field> must be ..., got <value>") for the first bad field.
void Validate(const PlantParams& p);

}  // namespace plant
