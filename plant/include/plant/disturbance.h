#pragma once
// External forces on the plant, held constant until changed (the engine turns
// them on and off at quantum boundaries, from integer-cycle scenario events),
// and the "hand" that holds the pendulum at an angle until it lets go.
namespace plant {

/// Where a horizontal force on the pendulum acts.
enum class PendulumForcePoint {
  kTip,  ///< at pole_length_m from the pivot (the MathWorks example, ref. [31])
  kCom,  ///< at pivot_to_com_m from the pivot
};

struct Disturbance {
  /// Horizontal force on the cart, +x positive [N].
  double cart_force_n = 0.0;
  /// Horizontal force on the pendulum, +x positive [N] (Fig. 12: 1 N from 6 s to 7 s).
  double pendulum_force_n = 0.0;
  PendulumForcePoint pendulum_point = PendulumForcePoint::kTip;
};

/// The hand: a stiff, critically damped torsional spring between the world and
/// the pendulum, acting only on theta (the cart stays free, as in Section V.B
/// where the pendulum was held near upright while the controller ran). A pure
/// torque: the small horizontal reaction a real hand exerts on the cart is neglected.
struct HandParams {
  /// Natural frequency of the held pendulum [Hz]. Assumed 20 Hz: stiff against the
  /// controller, far below the 100 kHz step rate.
  double natural_frequency_hz = 20.0;
  /// Damping ratio [-]. 1 = critically damped.
  double damping_ratio = 1.0;
};

/// Whether the hand holds the pendulum, and at which angle.
struct HandState {
  bool holding = false;
  double target_rad = 0.0;
};

/// What acts on the plant from outside it at an instant: the scenario's
/// forces and the hand. Part of a run's data, not of the model: a plant whose
/// parameters change (a `set` step) keeps them.
struct Surroundings {
  Disturbance disturbance;
  HandState hand;
};

}  // namespace plant
