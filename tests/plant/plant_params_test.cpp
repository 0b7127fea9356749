#include "plant/plant_params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "plant/l298n.h"
#include "plant/plant.h"

namespace {

TEST(PlantParams, Table1IsThePapersTableI) {
  const plant::CartPendulumParams p = plant::Table1().cart_pendulum;
  EXPECT_EQ(p.cart_mass_kg, 0.5672);
  EXPECT_EQ(p.pole_mass_kg, 0.0374);
  EXPECT_EQ(p.pole_length_m, 0.38);
  EXPECT_EQ(p.pole_inertia_com_kg_m2, 4.5017e-4);
  // The uniform-rod reading: I = m l^2 / 12 and the COM at l / 2.
  EXPECT_NEAR(p.pole_mass_kg * p.pole_length_m * p.pole_length_m / 12.0 / p.pole_inertia_com_kg_m2, 1.0, 1e-3);
  EXPECT_EQ(p.pivot_to_com_m, p.pole_length_m / 2.0);
  const plant::FrictionParams f = plant::Table1().friction;
  EXPECT_EQ(f.cart_viscous_n_s_per_m + f.cart_coulomb_n + f.pivot_viscous_n_m_s_per_rad + f.pivot_coulomb_n_m, 0.0);
}

TEST(PlantParams, Fig12HeavyIsTheHeavierLongerPendulum) {
  const plant::PlantParams p = plant::Fig12Heavy();
  EXPECT_EQ(p.cart_pendulum.pole_mass_kg, 0.6);
  EXPECT_EQ(p.cart_pendulum.pole_length_m, 0.5);
  EXPECT_EQ(p.cart_pendulum.pivot_to_com_m, 0.25);
  EXPECT_NEAR(p.cart_pendulum.pole_inertia_com_kg_m2, 0.6 * 0.25 / 12.0, 1e-15);
  EXPECT_GE(p.track.max_cart_pos_m - p.track.min_cart_pos_m, 1.6);  // the paper's 160 cm
}

TEST(PlantParams, ValidateNamesTheBadField) {
  plant::PlantParams p = plant::Table1();
  p.cart_pendulum.cart_mass_kg = -1.0;
  try {
    plant::Validate(p);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("plant.cart_pendulum.cart_mass_kg"), std::string::npos) << what;
    EXPECT_NE(what.find("-1"), std::string::npos) << what;
  }
  p = plant::Table1();
  p.track.max_cart_pos_m = p.track.min_cart_pos_m;
  EXPECT_THROW(plant::Plant{p}, std::invalid_argument);
  EXPECT_NO_THROW(plant::Validate(plant::Table1()));
  EXPECT_NO_THROW(plant::Validate(plant::Fig12Heavy()));
}

TEST(PlantParams, StateOutsideTheStopsIsRejected) {
  EXPECT_THROW(plant::Plant(plant::Table1(), plant::HangingAtRest(1.0)), std::invalid_argument);
}

// The current's linear decay is exact in a step (exponential RK4): its shortest
// sub-step is half the time constant of the bridge drop's knee alone.
TEST(PlantParams, DefaultMotorIsDynamicAtHalfItsKneeTimeConstant) {
  const plant::PlantParams params = plant::Table1();
  const plant::Plant p(params);
  EXPECT_FALSE(p.quasi_static_current());
  const double tau_s =
      params.motor.inductance_h / (params.motor.resistance_ohm + plant::BridgeDropMaxSlope_ohm(params.bridge));
  EXPECT_NEAR(tau_s, 72e-6, 1e-6);
  const double knee_ohm = params.bridge.drop_knee_v / params.bridge.drop_knee_current_a;
  EXPECT_DOUBLE_EQ(p.substep_s(), 0.5 * params.motor.inductance_h / knee_ohm);
  EXPECT_NEAR(p.substep_s(), 50e-6, 1e-9);
}

}  // namespace
