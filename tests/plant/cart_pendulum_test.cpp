// Physical facts of the frictionless cart-pendulum: energy and momentum are
// conserved, and the hanging pendulum's small oscillations have the period of
// the two-body (free cart) system.
#include "plant/cart_pendulum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "plant/plant.h"
#include "quantum.h"

namespace {

Eigen::Vector4d Mechanical(const plant::State& s) {
  return {s.cart_pos_m, s.cart_vel_m_per_s, s.theta_rad, s.theta_dot_rad_per_s};
}

// Advanced a quantum at a time, or a whole plan at a time as the engine does
// (128 quanta: two sub-steps at the 1 ms cap).
void ExpectConservedOverTenSeconds(double advance_s) {
  const plant::PlantParams params = plant::Table1();
  // A large swing (2 rad from hanging) with the cart moving slowly: all terms of
  // the mass matrix are exercised, and the cart stays clear of the stops.
  plant::State start = plant::HangingAtRest(0.2);
  start.theta_rad += 2.0;
  start.theta_dot_rad_per_s = 1.0;
  start.cart_vel_m_per_s = 0.01;
  plant::Plant plant(params, start);
  const auto& cp = params.cart_pendulum;
  const double e0 = plant::MechanicalEnergy_j(cp, Mechanical(start));
  auto momentum = [&](const plant::State& s) {
    return (cp.cart_mass_kg + cp.pole_mass_kg) * s.cart_vel_m_per_s -
           cp.pole_mass_kg * cp.pivot_to_com_m * std::cos(s.theta_rad) * s.theta_dot_rad_per_s;
  };
  const double p0 = momentum(start);
  double worst_energy = 0.0, worst_momentum = 0.0;
  const int steps = static_cast<int>(std::lround(10.0 / advance_s));
  for (int i = 0; i < steps; ++i) {
    plant.Advance(advance_s, plant::IdealForce{0.0});
    if (advance_s > kQuantum_s || i % 100 == 0 || i == steps - 1) {
      const plant::State s = plant.state();
      worst_energy = std::max(worst_energy, std::abs(plant::MechanicalEnergy_j(cp, Mechanical(s)) - e0));
      worst_momentum = std::max(worst_momentum, std::abs(momentum(s) - p0));
    }
  }
  ASSERT_TRUE(plant.end_stop_events().empty());
  // Sub-steps as long as the integrator allows (no current to limit them).
  EXPECT_EQ(double(plant.last_step().size()), std::ceil(advance_s / params.integrator.max_substep_s - 1e-9));
  EXPECT_LT(worst_energy / std::abs(e0), 1e-6);
  EXPECT_LT(worst_momentum, 1e-9);
}

TEST(CartPendulum, FrictionlessEnergyAndMomentumAreConservedOverTenSeconds) {
  ExpectConservedOverTenSeconds(kQuantum_s);
}

TEST(CartPendulum, FrictionlessEnergyAndMomentumAreConservedInPlanLongAdvances) {
  ExpectConservedOverTenSeconds(128 * kQuantum_s);
}

// Small oscillations about hanging, cart free: with phi = theta + pi, momentum
// conservation gives x'' = -m d phi''/(M + m), and
//   (I + m d^2 - m^2 d^2/(M + m)) phi'' + m g d phi = 0.
double FreeCartPeriod_s(const plant::CartPendulumParams& p) {
  const double m = p.pole_mass_kg, d = p.pivot_to_com_m;
  const double effective = p.pole_inertia_com_kg_m2 + m * d * d - m * m * d * d / (p.cart_mass_kg + m);
  return 2.0 * std::numbers::pi * std::sqrt(effective / (m * p.gravity_m_per_s2 * d));
}

double FixedPivotPeriod_s(const plant::CartPendulumParams& p) {
  const double m = p.pole_mass_kg, d = p.pivot_to_com_m;
  return 2.0 * std::numbers::pi * std::sqrt((p.pole_inertia_com_kg_m2 + m * d * d) / (m * p.gravity_m_per_s2 * d));
}

double MeasuredPeriod_s(const plant::PlantParams& params) {
  plant::State start = plant::HangingAtRest(0.2);
  start.theta_rad += 0.01;  // amplitude correction (1 + phi0^2/16) is 6e-6
  plant::Plant plant(params, start);
  std::vector<double> upward_crossings;
  double previous_phi = 0.01;
  for (long i = 1; upward_crossings.size() < 6; ++i) {
    plant.Advance(kQuantum_s, plant::IdealForce{0.0});
    const double phi = plant.state().theta_rad + std::numbers::pi;
    if (previous_phi < 0.0 && phi >= 0.0) {
      // Linear interpolation: phi'' ~ 0 at a zero crossing.
      upward_crossings.push_back(kQuantum_s * (double(i - 1) + previous_phi / (previous_phi - phi)));
    }
    previous_phi = phi;
  }
  return (upward_crossings.back() - upward_crossings.front()) / double(upward_crossings.size() - 1);
}

TEST(CartPendulum, SmallOscillationPeriodMatchesTheFreeCartFormula) {
  for (const plant::PlantParams& params : {plant::Table1(), plant::Fig12Heavy()}) {
    const double expected = FreeCartPeriod_s(params.cart_pendulum);
    const double measured = MeasuredPeriod_s(params);
    EXPECT_NEAR(measured / expected, 1.0, 1e-3) << "measured " << measured << " s, expected " << expected << " s";
    // The free-cart correction matters at this tolerance: a fixed pivot would be off.
    EXPECT_GT(std::abs(FixedPivotPeriod_s(params.cart_pendulum) / measured - 1.0), 1e-2);
  }
}

TEST(CartPendulum, ThetaIncreasesWhenTheCartAcceleratesTowardPlusX) {
  const plant::CartPendulumParams p;
  const Eigen::Vector4d upright_at_rest = Eigen::Vector4d::Zero();
  const Eigen::Vector4d rate = plant::Derivative(p, upright_at_rest, 1.0);
  EXPECT_GT(rate[1], 0.0);
  EXPECT_GT(rate[3], 0.0);
}

TEST(CartPendulum, UprightIsAnEquilibriumAndTiltedPendulumFallsAwayFromUpright) {
  const plant::CartPendulumParams p;
  const Eigen::Vector4d rest = plant::Derivative(p, Eigen::Vector4d::Zero(), 0.0);
  EXPECT_EQ(rest.norm(), 0.0);
  const Eigen::Vector4d tilted = plant::Derivative(p, Eigen::Vector4d(0.0, 0.0, 0.1, 0.0), 0.0);
  EXPECT_GT(tilted[3], 0.0);
}

}  // namespace
