#pragma once
// The plant's right-hand side: cart-pendulum + friction + drivetrain + bridge +
// disturbances + hand + end-stop contact. Used by Plant, the model runner and
// the linearisation. Immutable once built: what acts from outside (forces, the
// hand) is the caller's and comes with each evaluation.
// Drive::Kind::kTerminalVoltage (an ideal voltage source on the motor) exists
// for the linearisation and bench tests; the engine uses ActuatorInput.
#include <cstdint>

#include "plant/disturbance.h"
#include "plant/plant_params.h"
#include "plant/state.h"

namespace plant {

/// The input resolved for one stretch of time with constant bridge/force command.
struct Drive {
  enum class Kind { kIdealForce, kBridgeDriven, kBridgeCoast, kTerminalVoltage };
  Kind kind = Kind::kBridgeCoast;
  double force_n = 0.0;                  ///< kIdealForce (already saturated)
  BridgeMode mode = BridgeMode::kCoast;  ///< kBridgeDriven: forward/reverse/brake
  double duty = 0.0;                     ///< kBridgeDriven
  double voltage_v = 0.0;                ///< kTerminalVoltage: ideal source on the motor (linearisation)
  /// kBridgeCoast: +1/-1 holds the diodes' clamp at the polarity of a current
  /// of that sign whatever the current is (one RK4 step through the freewheel,
  /// so its stages do not see the clamp flip where the current would cross
  /// zero); 0: from the current, as the diodes do.
  int freewheel_sign = 0;
  friend bool operator==(const Drive&, const Drive&) = default;
};

enum class Contact { kNone, kMin, kMax };

/// sin and cos of the angle an evaluation used.
struct Trig {
  double theta_rad = 0.0;
  double sin_theta = 0.0;
  double cos_theta = 1.0;
};

struct Evaluation {
  StateVector dydt;
  Trig trig;
  double actuator_force_n;  ///< belt or ideal force on the cart
  double wall_force_n;      ///< force the stop puts on the cart (0 when free)
  double terminal_v;        ///< voltage the bridge puts on the motor terminals (0: ideal actuator)
  double current_a;         ///< the armature current used (the quasi-static one where it is not a state)
  /// d(actuator_force_n)/d(current_a) at fixed speed: how a better estimate
  /// of the current's integral corrects the force's.
  double force_per_current_n_per_a;
};

/// The effective duty a drive applies (actuation.h): +duty forward, -duty reverse, else 0.
double EffectiveDuty(const Drive& u);

class Dynamics {
 public:
  explicit Dynamics(const PlantParams& p);

  /// dy/dt at y under u, with nothing acting from outside.
  Evaluation Evaluate(const StateVector& y, const Drive& u, Contact contact) const;
  Evaluation Evaluate(const StateVector& y, const Drive& u, Contact contact, const Surroundings& around) const;
  /// The current that the quasi-static electrical model assigns [A].
  double QuasiStaticCurrent_a(double cart_vel_m_per_s, const Drive& u) const;

  bool quasi_static() const { return quasi_static_; }
  /// The shortest sub-step the model ever takes [s] (at the bridge drop's knee).
  double substep_s() const { return substep_s_; }
  /// The sub-step to take from y [s]: half the time constant of the knee of a
  /// driven bridge's drop (its slope at y[4], or at its steepest if the
  /// current is near zero or heading there within the step),
  /// integrator.max_substep_s otherwise.
  double StepLimit_s(const StateVector& y, double di_dt, const Drive& u) const;
  /// The current's linear decay rate under u [1/s]: (R + the drop's linear
  /// part) / L; 0 where the current is not a state.
  double CurrentDecayRate_per_s(const Drive& u) const;
  const PlantParams& params() const { return p_; }

 private:
  Evaluation EvaluateWith(const StateVector& y, const Drive& u, Contact contact, const Surroundings& around,
                          const Trig& trig) const;
  Trig TrigAt(double theta_rad) const;

  PlantParams p_;
  bool quasi_static_ = false;
  double substep_s_ = 0.0;
  double reflected_mass_kg_ = 0.0;
  double motor_rate_per_cart_vel_ = 0.0;       // G / r [rad/m]
  double force_per_torque_motoring_ = 0.0;     // eta G / r [1/m]
  double force_per_torque_back_driven_ = 0.0;  // G / (eta r) [1/m]
  double inv_inductance_ = 0.0;                // [1/H]
  double pivot_inertia_kg_m2_ = 0.0;
  double hand_stiffness_n_m_per_rad_ = 0.0;
  double hand_damping_n_m_s_per_rad_ = 0.0;
  // TrigAt's last grid angle (index times 1 mrad), starting at 0 exactly: a
  // memo, TrigAt's result depends on theta alone.
  mutable Trig anchor_{0.0, 0.0, 1.0};
  mutable std::int64_t anchor_index_ = 0;
};

}  // namespace plant
