#include "plant/linearize.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "plant/drivetrain.h"

namespace {

struct Analytic {
  double pole_per_s;  // unstable pole of the upright
  double b_cart;      // x'' per newton
  double b_theta;     // theta'' per newton
};

// Linearised at upright (cos = 1, sin = theta) with extra cart mass e:
//   (M + e + m) x'' - m d th'' = F,   -m d x'' + J th'' - m g d th = 0.
Analytic UprightAnalytic(const plant::CartPendulumParams& p, double extra_mass_kg) {
  const double m = p.pole_mass_kg, d = p.pivot_to_com_m;
  const double j = p.pole_inertia_com_kg_m2 + m * d * d;
  const double mx = p.cart_mass_kg + extra_mass_kg + m;
  const double det = mx * j - m * m * d * d;
  return {std::sqrt(m * p.gravity_m_per_s2 * d * mx / det), j / det, m * d / det};
}

TEST(Linearize, UprightForceModelHasTheAnalyticUnstablePoleAndInputGains) {
  for (const plant::PlantParams& params : {plant::Table1(), plant::Fig12Heavy()}) {
    const plant::LinearModel lin = plant::LinearizeUprightForce(params);
    const Analytic expected = UprightAnalytic(params.cart_pendulum, 0.0);
    EXPECT_NEAR(plant::UnstablePole_per_s(lin.a) / expected.pole_per_s, 1.0, 1e-6);
    EXPECT_NEAR(lin.b[1] / expected.b_cart, 1.0, 1e-6);
    EXPECT_NEAR(lin.b[3] / expected.b_theta, 1.0, 1e-6);
    EXPECT_NEAR(lin.b[0], 0.0, 1e-9);
    EXPECT_NEAR(lin.a(0, 1), 1.0, 1e-9);
    EXPECT_NEAR(lin.a(2, 3), 1.0, 1e-9);
  }
}

TEST(Linearize, UprightPolesAreSymmetricPairAndDoubleZero) {
  const plant::LinearModel lin = plant::LinearizeUprightForce(plant::Table1());
  const Eigen::Vector4cd poles = plant::Poles(lin.a);
  const double pole = UprightAnalytic(plant::Table1().cart_pendulum, 0.0).pole_per_s;
  int near_plus = 0, near_minus = 0, near_zero = 0;
  for (int i = 0; i < 4; ++i) {
    const auto e = poles[i];
    near_plus += std::abs(e - pole) < 1e-4 * pole;
    near_minus += std::abs(e + pole) < 1e-4 * pole;
    near_zero += std::abs(e) < 1e-3;
  }
  EXPECT_EQ(near_plus, 1);
  EXPECT_EQ(near_minus, 1);
  EXPECT_EQ(near_zero, 2);
}

TEST(Linearize, VoltageModelAddsRotorInertiaMotorGainAndBackEmfDamping) {
  const plant::PlantParams params = plant::Table1();
  const plant::MotorParams& m = params.motor;
  const double r = params.belt.pulley_radius_m;
  const double extra = plant::ReflectedRotorMass_kg(m, params.belt);
  const Analytic with_rotor = UprightAnalytic(params.cart_pendulum, extra);
  const plant::LinearModel lin = plant::LinearizeUprightVoltage(params);
  // Force per volt with the rotor stalled: eta G K / (R r).
  const double newton_per_volt =
      m.gear_efficiency * m.gear_ratio * m.torque_constant_n_m_per_a / (m.resistance_ohm * r);
  EXPECT_NEAR(lin.b[1] / (with_rotor.b_cart * newton_per_volt), 1.0, 1e-6);
  // Damping (N per m/s) when back-driven: G^2 (K^2/R + b) / (eta r^2).
  const double k = m.torque_constant_n_m_per_a;
  const double damping = m.gear_ratio * m.gear_ratio * (k * k / m.resistance_ohm + m.viscous_friction_n_m_s_per_rad) /
                         (m.gear_efficiency * r * r);
  EXPECT_NEAR(-lin.a(1, 1) / (with_rotor.b_cart * damping), 1.0, 1e-5);
  EXPECT_GT(plant::UnstablePole_per_s(lin.a), 0.0);  // still unstable
}

}  // namespace
