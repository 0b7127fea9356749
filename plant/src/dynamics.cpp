#include "plant/dynamics.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "plant/drivetrain.h"

namespace plant {

namespace {
// Half the time constant L/r, the sub-step at which (exponential) RK4 is
// accurate against a stiffness r; h_max where r does not stiffen anything.
double HalfTimeConstant_s(double inductance_h, double r_ohm, double h_max_s) {
  return r_ohm > 0.0 ? std::min(h_max_s, 0.5 * inductance_h / r_ohm) : h_max_s;
}

// The knee of the bridge drop beyond its linear part [ohm]: what is left to
// stiffen the current once Plant::Rk4 takes the linear decay exactly.
double KneeSlope_ohm(const BridgeParams& b, double slope_ohm) { return slope_ohm - b.drop_resistance_ohm; }

// The shortest sub-step (at the knee's steepest) and the current model. kAuto
// takes the current as quasi-static when its fastest time constant L/R_max
// would mean sub-steps 8x shorter than the input is held (the cosim's
// quantum; at 10 us: L/R below 0.6 us), too fast to matter to anything the
// firmware sees.
void ChooseElectrical(const PlantParams& p, bool& quasi_static, double& substep_s) {
  const double h = p.integrator.max_substep_s;
  const double r_max = p.motor.resistance_ohm + BridgeDropMaxSlope_ohm(p.bridge);
  const double tau_s = p.motor.inductance_h / r_max;
  const double knee_step_s =
      HalfTimeConstant_s(p.motor.inductance_h, KneeSlope_ohm(p.bridge, BridgeDropMaxSlope_ohm(p.bridge)), h);
  switch (p.integrator.electrical) {
    case ElectricalModel::kQuasiStatic:
      quasi_static = true;
      substep_s = h;
      return;
    case ElectricalModel::kDynamic:
      quasi_static = false;
      substep_s = knee_step_s;
      return;
    case ElectricalModel::kAuto:
      quasi_static = tau_s < 0.5 * std::min(h, p.integrator.input_hold_s) / 8.0;
      substep_s = quasi_static ? h : knee_step_s;
      return;
  }
}
}  // namespace

Dynamics::Dynamics(const PlantParams& p) : p_(p) {
  ChooseElectrical(p_, quasi_static_, substep_s_);
  reflected_mass_kg_ = ReflectedRotorMass_kg(p_.motor, p_.belt);
  const MotorParams& m = p_.motor;
  motor_rate_per_cart_vel_ = m.gear_ratio / p_.belt.pulley_radius_m;
  force_per_torque_motoring_ = m.gear_efficiency * motor_rate_per_cart_vel_;
  force_per_torque_back_driven_ = motor_rate_per_cart_vel_ / m.gear_efficiency;
  inv_inductance_ = m.inductance_h > 0.0 ? 1.0 / m.inductance_h : 0.0;
  pivot_inertia_kg_m2_ = PivotInertia_kg_m2(p_.cart_pendulum);
  const double omega = 2.0 * std::numbers::pi * p_.hand.natural_frequency_hz;
  hand_stiffness_n_m_per_rad_ = pivot_inertia_kg_m2_ * omega * omega;
  hand_damping_n_m_s_per_rad_ = 2.0 * p_.hand.damping_ratio * pivot_inertia_kg_m2_ * omega;
}

double Dynamics::CurrentDecayRate_per_s(const Drive& u) const {
  if (quasi_static_ || u.kind == Drive::Kind::kIdealForce) return 0.0;
  const double drop_ohm = u.kind == Drive::Kind::kBridgeDriven ? p_.bridge.drop_resistance_ohm : 0.0;
  const double r_ohm = p_.motor.resistance_ohm + drop_ohm;
  return r_ohm * inv_inductance_;
}

double Dynamics::StepLimit_s(const StateVector& y, double di_dt, const Drive& u) const {
  const double h_max = p_.integrator.max_substep_s;
  // The current's linear decay is exact in the step (CurrentDecayRate_per_s):
  // only the knee of a driven bridge's drop is left to stiffen it. Coasting,
  // the terminal voltage is the diodes' clamp or the floating back-EMF, not a
  // function of the current.
  if (u.kind != Drive::Kind::kBridgeDriven || quasi_static_) return h_max;
  const MotorParams& m = p_.motor;
  const BridgeParams& b = p_.bridge;
  const double i = y[4];
  // Past five knee currents the knee is nearly flat; nearer zero, or on the
  // way there within a step, it is at its steepest.
  const double near_a = 5.0 * b.drop_knee_current_a;
  const double i_end = i + h_max * di_dt;
  const bool through_knee = std::abs(i) < near_a || std::abs(i_end) < near_a || i * i_end < 0.0;
  const double slope_ohm = through_knee ? BridgeDropMaxSlope_ohm(b) : BridgeDropSlope_ohm(b, i);
  return HalfTimeConstant_s(m.inductance_h, KneeSlope_ohm(b, slope_ohm), h_max);
}

double Dynamics::QuasiStaticCurrent_a(double cart_vel_m_per_s, const Drive& u) const {
  const MotorParams& m = p_.motor;
  const double emf = BackEmf_v(m, MotorRate_rad_per_s(m, p_.belt, cart_vel_m_per_s));
  const double r = m.resistance_ohm;
  if (u.kind == Drive::Kind::kTerminalVoltage) return (u.voltage_v - emf) / r;
  if (u.kind == Drive::Kind::kBridgeCoast) {
    const double clamp = CoastClamp_v(p_.bridge);
    if (std::abs(emf) <= clamp) return 0.0;
    return (std::copysign(clamp, emf) - emf) / r;
  }
  // g(i) = source - drop(i) - R i - emf is strictly decreasing; the drop lies
  // within +-knee of its linear part, which brackets the root.
  const BridgeParams& b = p_.bridge;
  const double open = DrivenTerminalVoltage_v(b, u.mode, u.duty, 0.0) - emf;
  const double r_lin = r + b.drop_resistance_ohm;
  double lo = (open - b.drop_knee_v) / r_lin;
  double hi = (open + b.drop_knee_v) / r_lin;
  double i = 0.5 * (lo + hi);
  for (int iter = 0; iter < 60; ++iter) {
    const double g = DrivenTerminalVoltage_v(b, u.mode, u.duty, i) - r * i - emf;
    if (g > 0.0)
      lo = i;
    else
      hi = i;
    const double slope = BridgeDropSlope_ohm(b, i) + r;
    double next = i + g / slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - i) < 1e-13) return next;
    i = next;
  }
  return i;
}

double EffectiveDuty(const Drive& u) {
  if (u.kind != Drive::Kind::kBridgeDriven) return 0.0;
  return u.mode == BridgeMode::kForward ? u.duty : (u.mode == BridgeMode::kReverse ? -u.duty : 0.0);
}

Evaluation Dynamics::Evaluate(const StateVector& y, const Drive& u, Contact contact) const {
  return EvaluateWith(y, u, contact, Surroundings{}, TrigAt(y[2]));
}

Evaluation Dynamics::Evaluate(const StateVector& y, const Drive& u, Contact contact, const Surroundings& around) const {
  return EvaluateWith(y, u, contact, around, TrigAt(y[2]));
}

// sin and cos by angle addition from the nearest multiple of 1 mrad, whose
// own sin and cos are kept from the last call: a sincos only when the angle
// moves to another multiple, and the result a function of theta alone (not of
// the evaluations before it), so that a re-integrated piece is bitwise the same.
Trig Dynamics::TrigAt(double theta_rad) const {
  constexpr double kGrid_rad = 1e-3;
  // Out of the integer range (or NaN, from a run gone wrong) the conversion
  // below is undefined: the library's sin and cos instead.
  if (!(std::abs(theta_rad) < 1e12)) return {theta_rad, std::sin(theta_rad), std::cos(theta_rad)};
  // A truncating conversion rather than std::round, which is a libm call here.
  const auto index = static_cast<std::int64_t>(theta_rad * (1.0 / kGrid_rad) + std::copysign(0.5, theta_rad));
  if (index != anchor_index_) {
    const double grid_rad = double(index) * kGrid_rad;
    anchor_ = {grid_rad, std::sin(grid_rad), std::cos(grid_rad)};
    anchor_index_ = index;
  }
  const double anchor_rad = anchor_.theta_rad;
  // |d| <= 0.5 mrad: Taylor terms up to d^5 and d^4; the first left out,
  // d^7/5040 and d^6/720, are below 3e-23.
  const double d = theta_rad - anchor_rad;
  const double d2 = d * d;
  constexpr double k6 = 1.0 / 6.0, k20 = 1.0 / 20.0, k12 = 1.0 / 12.0;
  const double sin_d = d * (1.0 - d2 * k6 * (1.0 - d2 * k20));
  const double cos_d = 1.0 - 0.5 * d2 * (1.0 - d2 * k12);
  return {theta_rad, anchor_.sin_theta * cos_d + anchor_.cos_theta * sin_d,
          anchor_.cos_theta * cos_d - anchor_.sin_theta * sin_d};
}

Evaluation Dynamics::EvaluateWith(const StateVector& y, const Drive& u, Contact contact, const Surroundings& around,
                                  const Trig& trig) const {
  const Disturbance& disturbance = around.disturbance;
  const HandState& hand = around.hand;
  const CartPendulumParams& cp = p_.cart_pendulum;
  const double v = y[1];
  const double w = y[3];
  const double s = trig.sin_theta;
  const double c = trig.cos_theta;

  const double arm_m = disturbance.pendulum_point == PendulumForcePoint::kTip ? cp.pole_length_m : cp.pivot_to_com_m;
  double q_x = disturbance.cart_force_n + disturbance.pendulum_force_n + CartFriction_n(p_.friction, v);
  double q_th = -disturbance.pendulum_force_n * arm_m * c + PivotFriction_n_m(p_.friction, w);
  if (hand.holding) {
    q_th -= hand_stiffness_n_m_per_rad_ * (y[2] - hand.target_rad) + hand_damping_n_m_s_per_rad_ * w;
  }

  double actuator_n = 0.0;
  double di_dt = 0.0;
  double extra_mass_kg = 0.0;
  double terminal_v = 0.0;
  double current = 0.0;
  double force_per_current = 0.0;
  if (u.kind == Drive::Kind::kIdealForce) {
    actuator_n = u.force_n;
  } else {
    extra_mass_kg = reflected_mass_kg_;
    // BeltForce_n / BackEmf_v with the drivetrain's constant factors folded in.
    const double motor_rate = motor_rate_per_cart_vel_ * v;
    const double emf = p_.motor.torque_constant_n_m_per_a * motor_rate;
    current = quasi_static_ ? QuasiStaticCurrent_a(v, u) : y[4];
    switch (u.kind) {
      case Drive::Kind::kBridgeDriven:
        terminal_v = DrivenTerminalVoltage_v(p_.bridge, u.mode, u.duty, current);
        break;
      case Drive::Kind::kBridgeCoast:
        terminal_v = u.freewheel_sign != 0 ? -u.freewheel_sign * CoastClamp_v(p_.bridge)
                                           : CoastTerminalVoltage_v(p_.bridge, current, emf);
        break;
      default:
        terminal_v = u.voltage_v;
        break;
    }
    if (!quasi_static_) di_dt = (terminal_v - p_.motor.resistance_ohm * current - emf) * inv_inductance_;
    const double net = MotorNetTorque_n_m(p_.motor, current, motor_rate);
    const double per_torque = net * motor_rate >= 0.0 ? force_per_torque_motoring_ : force_per_torque_back_driven_;
    actuator_n = net * per_torque;
    force_per_current = p_.motor.torque_constant_n_m_per_a * per_torque;
  }
  q_x += actuator_n;

  Evaluation e;
  e.trig = trig;
  e.actuator_force_n = actuator_n;
  e.terminal_v = terminal_v;
  e.current_a = current;
  e.force_per_current_n_per_a = force_per_current;
  if (contact == Contact::kNone) {
    const Accelerations a = SolveAccelerations(cp, extra_mass_kg, s, c, w, q_x, q_th);
    e.dydt << v, a.cart_m_per_s2, w, a.theta_rad_per_s2, di_dt;
    e.wall_force_n = 0.0;
  } else {
    // Cart pinned (x'' = 0): the theta equation alone, the x equation gives the wall force.
    const double md = cp.pole_mass_kg * cp.pivot_to_com_m;
    const double th_acc = (q_th + md * cp.gravity_m_per_s2 * s) / pivot_inertia_kg_m2_;
    e.dydt << 0.0, 0.0, w, th_acc, di_dt;
    e.wall_force_n = -md * c * th_acc + md * s * w * w - q_x;
  }
  return e;
}

}  // namespace plant
