#pragma once
// Linear models about the upright equilibrium (x = x' = theta = theta' = 0),
// for LQR and pole checks: numerical Jacobians (central differences) of the
// same nonlinear right-hand side the plant integrates.
// State [cart_pos_m, cart_vel_m_per_s, theta_rad, theta_dot_rad_per_s].
// Coulomb friction has no linearisation and is left out; viscous terms stay.
#include <Eigen/Core>
#include <cmath>

#include "plant/plant_params.h"

namespace plant {

struct LinearModel {
  Eigen::Matrix4d a;
  Eigen::Vector4d b;
};

/// Input: the force on the cart [N] (the ideal actuator: no motor, as in the paper's simulation).
LinearModel LinearizeUprightForce(const PlantParams& params);

/// Input: the motor's terminal voltage [V] (bridge losses excluded), with the
/// current eliminated quasi-statically (L/R is far below the mechanical time
/// scales) and the rotor inertia and back-EMF damping included. Near rest the
/// back-EMF damping is seen through the back-driven gearbox (1/eta).
LinearModel LinearizeUprightVoltage(const PlantParams& params);

/// Input: the bridge's signed duty [-1, 1] (+: forward at that duty, -: reverse),
/// with the enable driven (a firmware's PWM): the supply and the bridge's
/// voltage drop included, the drop taken at its slope at zero current
/// (BridgeDropMaxSlope_ohm), where a balancing firmware works. Duty 0 is the
/// bridge braking the motor, which is what the voltage model's 0 V is without
/// the drop. Current quasi-static as above.
LinearModel LinearizeUprightDuty(const PlantParams& params);

/// The eigenvalues of a state matrix: the poles of x' = A x [1/s].
Eigen::Vector4cd Poles(const Eigen::Matrix4d& a);
/// The largest real part among them (at upright, the unstable pole) [1/s].
/// One place solves eigenvalues: Eigen's solver is slow to compile.
double UnstablePole_per_s(const Eigen::Matrix4d& a);

/// The Jacobians of dy/dt = f(y, u) at (y0, u0) by central differences: the
/// tool behind both of the above, for other operating points and inputs.
template <class F>
LinearModel NumericalJacobian(F&& f, const Eigen::Vector4d& y0, double u0) {
  LinearModel lin;
  for (int k = 0; k < 4; ++k) {
    const double h = 1e-6 * (1.0 + std::abs(y0[k]));
    Eigen::Vector4d up = y0, down = y0;
    up[k] += h;
    down[k] -= h;
    lin.a.col(k) = (f(up, u0) - f(down, u0)) / (2.0 * h);
  }
  const double hu = 1e-6 * (1.0 + std::abs(u0));
  lin.b = (f(y0, u0 + hu) - f(y0, u0 - hu)) / (2.0 * hu);
  return lin;
}

}  // namespace plant
