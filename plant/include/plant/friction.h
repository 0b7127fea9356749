#pragma once
// Viscous + Coulomb friction on the cart (against the rail and belt) and at the
// pivot. Coulomb friction is regularised as F_c k(v / v_s), k(x) = x / sqrt(1 +
// x^2): smooth and odd, so RK4 stays accurate, with slope 1 at zero like tanh
// but a sqrt instead of an exponential (tanh was a third of the plant's cost,
// balancing keeps both rates inside the band most of the time). v_s is small
// enough that the stiffness F_c/(v_s M) is far below 1/step (it acts like a very
// stiff viscous band around v = 0; there is no true stiction, a body under a
// small force creeps at v ~ v_s F/F_c). The algebraic tail is slower than
// tanh's: 1 - k(x) = 1/(2 x^2) far out, 1e-3 of F_c at 22 v_s.
#include <cmath>

namespace plant {

struct FrictionParams {
  /// Cart viscous friction [N s/m]. Paper's simulation: 0 (frictionless).
  double cart_viscous_n_s_per_m = 0.0;
  /// Cart Coulomb friction force [N]. Paper's simulation: 0.
  double cart_coulomb_n = 0.0;
  /// Pivot viscous friction [N m s/rad]. Paper's simulation: 0.
  double pivot_viscous_n_m_s_per_rad = 0.0;
  /// Pivot Coulomb friction torque [N m]. Paper's simulation: 0.
  double pivot_coulomb_n_m = 0.0;
  /// Regularisation speed of the cart's Coulomb term [m/s] (numerical choice).
  double cart_coulomb_speed_m_per_s = 1e-3;
  /// Regularisation rate of the pivot's Coulomb term [rad/s] (numerical choice).
  double pivot_coulomb_rate_rad_per_s = 1e-2;
};

/// The rig's friction (Section IV: "unmodeled friction" among cart, rail and
/// timing belt). Not measured in the paper: assumed orders of magnitude for a
/// belt-driven cart on a linear rail and a ball-bearing encoder shaft.
constexpr FrictionParams RigFriction() {
  FrictionParams f;
  f.cart_viscous_n_s_per_m = 0.5;
  f.cart_coulomb_n = 0.4;
  f.pivot_viscous_n_m_s_per_rad = 2e-5;
  f.pivot_coulomb_n_m = 2e-4;
  return f;
}

/// The regularised sign: k(x) above.
inline double CoulombShape(double x) { return x / std::sqrt(1.0 + x * x); }

/// Friction force on the cart [N], opposing its velocity.
inline double CartFriction_n(const FrictionParams& f, double cart_vel_m_per_s) {
  double force = -f.cart_viscous_n_s_per_m * cart_vel_m_per_s;
  if (f.cart_coulomb_n != 0.0) {
    // Times the reciprocal: it does not wait for the speed, a division would.
    force -= f.cart_coulomb_n * CoulombShape(cart_vel_m_per_s * (1.0 / f.cart_coulomb_speed_m_per_s));
  }
  return force;
}

/// Friction torque on the pendulum at the pivot [N m], opposing its rate.
inline double PivotFriction_n_m(const FrictionParams& f, double theta_dot_rad_per_s) {
  double torque = -f.pivot_viscous_n_m_s_per_rad * theta_dot_rad_per_s;
  if (f.pivot_coulomb_n_m != 0.0) {
    torque -= f.pivot_coulomb_n_m * CoulombShape(theta_dot_rad_per_s * (1.0 / f.pivot_coulomb_rate_rad_per_s));
  }
  return torque;
}

}  // namespace plant
