// cosim describe's figures for the `rig` preset against values worked out
// here from the datasheet-style numbers (not by the code under test); its
// linear models against a finite-difference Jacobian of the plant with the
// current as a state, and their unstable pole against the growth of a tilt in
// the nonlinear plant.
#include "cosim/rig_description.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "plant/dynamics.h"
#include "plant/plant.h"

namespace cosim {
namespace {

// Relative closeness.
void ExpectNear(double actual, double expected, double relative, const char* what) {
  EXPECT_NEAR(actual, expected, relative * std::abs(expected)) << what;
}

TEST(RigDescription, FiguresOfTheRigPresetMatchTheHandWorkedValues) {
  const RigDescription d = DescribePreset("rig");
  // The datasheet (plant/dc_motor.h, plant/drivetrain.h, the paper's Table I).
  const double supply_v = 12.0, stall_current_a = 1.8, no_load_rpm = 800.0;
  const double stall_torque_n_m = 1.8 * 0.0980665;  // 1.8 kgf cm at the output
  const double gear = 10.0, rotor_kg_m2 = 5e-7, inductance_h = 2e-3;
  const double pulley_m = 20 * 2e-3 / std::numbers::pi / 2;  // GT2, 20 teeth
  const double cart_kg = 0.5672, pole_kg = 0.0374, com_m = 0.19, pole_i_kg_m2 = 4.5017e-4, g = 9.81;
  const double resistance_ohm = supply_v / stall_current_a;

  const DerivedFigures& f = d.derived;
  const double reflected = rotor_kg_m2 * (gear / pulley_m) * (gear / pulley_m);
  ExpectNear(f.reflected_rotor_mass_kg, reflected, 1e-12, "reflected rotor mass");
  ExpectNear(f.reflected_rotor_mass_kg, 1.2337, 1e-4, "the issue's 1.23 kg");
  ExpectNear(f.effective_cart_mass_kg, cart_kg + reflected, 1e-12, "effective cart mass");
  // At stall the output gives its rated torque: the belt force is that over r.
  ExpectNear(f.stall_force_n, stall_torque_n_m / pulley_m, 1e-9, "stall force");
  ExpectNear(f.stall_force_n, 27.73, 1e-3, "the issue's 27.7 N");
  ExpectNear(f.no_load_speed_m_per_s, no_load_rpm * 2 * std::numbers::pi / 60 * pulley_m, 1e-9, "no-load speed");
  ExpectNear(f.electrical_time_constant_s, inductance_h / resistance_ohm, 1e-12, "L/R");
  const double j_pivot = pole_i_kg_m2 + pole_kg * com_m * com_m;
  const double omega = std::sqrt(pole_kg * g * com_m / j_pivot);
  ExpectNear(f.pendulum_natural_frequency_hz, omega / (2 * std::numbers::pi), 1e-12, "hanging frequency");
  ExpectNear(f.pendulum_unstable_pole_per_s, omega, 1e-12, "upright pole, pivot held");
  ExpectNear(f.encoder_counts_per_rad, 2400 / (2 * std::numbers::pi), 1e-12, "counts per rad");
  EXPECT_EQ(f.encoder_power_on_count, -1200);
  ExpectNear(f.sonar_echo_us_per_cm, 2 * 0.01 / (331.3 + 0.606 * 20) * 1e6, 1e-12, "echo us per cm");
  EXPECT_EQ(f.track_min_m, -0.05);
  EXPECT_EQ(f.track_max_m, 0.45);
  ExpectNear(f.sonar_distance_at_track_min_m, -0.05 - 0.05 + 0.12, 1e-12, "sonar distance at the lower stop");

  // Every parameter with its source and unit.
  ASSERT_FALSE(d.parameters.empty());
  EXPECT_EQ(d.parameters[0].name, "plant.cart_mass");
  EXPECT_EQ(d.parameters[0].value_si, cart_kg);
  EXPECT_EQ(d.parameters[0].source, "preset rig");
  const std::string text = DescriptionText(d);
  EXPECT_NE(text.find("plant.motor_inductance             0.002 H"), std::string::npos) << text;
  EXPECT_NE(text.find("encoder.ppr                        600                    default"), std::string::npos);
  EXPECT_NE(DescriptionJson(d).find("\"effective_cart_mass\": {\"value\": 1.8009"), std::string::npos);
}

// The rig's viscous friction, no Coulomb (which has no linearisation).
plant::PlantParams ViscousRig() {
  plant::PlantParams p = MakePlantParams("rig", {});
  p.friction.cart_coulomb_n = 0.0;
  p.friction.pivot_coulomb_n_m = 0.0;
  return p;
}

using Vector5d = Eigen::Matrix<double, 5, 1>;

plant::Drive DriveOf(plant::Drive::Kind kind, double u) {
  plant::Drive d;
  d.kind = kind;
  d.voltage_v = u;
  d.mode = u >= 0 ? plant::BridgeMode::kForward : plant::BridgeMode::kReverse;
  d.duty = std::abs(u);
  return d;
}

// The plant's own right-hand side with the current as a state (the dynamic
// electrical model), differentiated at y0 by central differences of 1e-9 (SI)
// and the current then eliminated (di/dt = 0): an independent route to the
// quasi-static linear models.
plant::LinearModel ReducedJacobian(const plant::Dynamics& dyn, plant::Drive::Kind kind, const Vector5d& y0) {
  auto f = [&](const Vector5d& y, double u) -> Vector5d {
    return dyn.Evaluate(y, DriveOf(kind, u), plant::Contact::kNone).dydt;
  };
  Eigen::Matrix<double, 5, 5> a;
  const double h = 1e-9;
  for (int k = 0; k < 5; ++k) {
    Vector5d up = y0, down = y0;
    up[k] += h;
    down[k] -= h;
    a.col(k) = (f(up, 0.0) - f(down, 0.0)) / (2 * h);
  }
  const Vector5d b = (f(y0, h) - f(y0, -h)) / (2 * h);
  plant::LinearModel reduced;
  reduced.a = a.topLeftCorner<4, 4>() - a.topRightCorner<4, 1>() * a.bottomLeftCorner<1, 4>() / a(4, 4);
  reduced.b = b.head<4>() - a.topRightCorner<4, 1>() * b[4] / a(4, 4);
  return reduced;
}

// The gearbox makes the right-hand side kinked at rest: torque passes with
// eta when the motor drives, 1/eta when the load back-drives it. The linear
// models take A on the back-driven branch (the cart moving, the motor braking
// it: what a falling pendulum meets) and B on the driving one (the drive
// pushing from rest). So A is differentiated a hair off rest on that branch
// (the cart at 10 um/s with the current the drive gives there; 1e-9 steps do
// not change the branch) and B at rest.
plant::LinearModel ReferenceModel(const plant::PlantParams& params, plant::Drive::Kind kind) {
  plant::PlantParams p = params;
  p.integrator.electrical = plant::ElectricalModel::kDynamic;
  const plant::Dynamics dyn(p);
  Vector5d moving = Vector5d::Zero();
  moving[1] = 1e-5;
  moving[4] = dyn.QuasiStaticCurrent_a(moving[1], DriveOf(kind, 0.0));
  EXPECT_LT(moving[4], 0.0);  // braking: the current opposes the motion
  plant::LinearModel reference;
  reference.a = ReducedJacobian(dyn, kind, moving).a;
  reference.b = ReducedJacobian(dyn, kind, Vector5d::Zero()).b;
  return reference;
}

void ExpectModelsMatch(const plant::LinearModel& model, const plant::LinearModel& reference) {
  const double scale_a = reference.a.cwiseAbs().maxCoeff();
  const double scale_b = reference.b.cwiseAbs().maxCoeff();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(model.a(i, j), reference.a(i, j), 1e-5 * scale_a) << i << "," << j;
    EXPECT_NEAR(model.b[i], reference.b[i], 1e-5 * scale_b) << i;
  }
}

TEST(RigDescription, VoltageModelIsTheJacobianOfThePlant) {
  const plant::PlantParams p = ViscousRig();
  const RigDescription d = DescribePreset("rig");
  ExpectModelsMatch(d.voltage_model, ReferenceModel(p, plant::Drive::Kind::kTerminalVoltage));
  // The cart's equation: a volt pushes (N eta K_t / R) / r newtons into the effective mass (+ pole).
  EXPECT_GT(d.voltage_model.b[1], 0.0);
}

TEST(RigDescription, DutyModelIsTheJacobianOfThePlant) {
  const RigDescription d = DescribePreset("rig");
  ExpectModelsMatch(d.duty_model, ReferenceModel(ViscousRig(), plant::Drive::Kind::kBridgeDriven));
}

// ln|theta| of the nonlinear plant from a 1 urad tilt, fitted where the stable
// modes have died out and the angle is still small (1e-4..1e-2 rad).
double GrowthRate_per_s(const plant::PlantParams& p, const plant::ActuatorInput& input) {
  plant::Plant plant(p, plant::NearUpright(1e-6));
  double sum_t = 0, sum_y = 0, sum_tt = 0, sum_ty = 0;
  int n = 0;
  for (double t = 0; t < 10.0; t += 1e-3) {
    plant.Advance(1e-3, input);
    const double theta = std::abs(plant.state().theta_rad);
    if (theta > 1e-2) break;
    if (theta < 1e-4) continue;
    const double y = std::log(theta);
    sum_t += t;
    sum_y += y;
    sum_tt += t * t;
    sum_ty += t * y;
    ++n;
  }
  EXPECT_GT(n, 100);
  return (n * sum_ty - sum_t * sum_y) / (n * sum_tt - sum_t * sum_t);
}

TEST(RigDescription, DutyModelsUnstablePoleIsTheNonlinearPlantsGrowthRate) {
  // Duty 0 with the enable high is the bridge braking: ENA high, IN1 = IN2.
  const plant::PlantParams p = ViscousRig();
  const double pole = plant::UnstablePole_per_s(plant::LinearizeUprightDuty(p).a);
  const double growth = GrowthRate_per_s(p, plant::AverageBridge{1.0, false, false});
  EXPECT_NEAR(growth, pole, 0.01 * pole);
  EXPECT_NEAR(pole, DescribePreset("rig").derived.duty_unstable_pole_per_s, 1e-9);  // Coulomb left out
}

TEST(RigDescription, VoltageModelsUnstablePoleIsTheNonlinearPlantsGrowthRate) {
  // 0 V on the terminals is a brake whose switches drop nothing.
  plant::PlantParams p = ViscousRig();
  p.bridge.drop_knee_v = 0.0;
  p.bridge.drop_resistance_ohm = 0.0;
  const double pole = plant::UnstablePole_per_s(plant::LinearizeUprightVoltage(p).a);
  const double growth = GrowthRate_per_s(p, plant::AverageBridge{1.0, false, false});
  EXPECT_NEAR(growth, pole, 0.01 * pole);
}

TEST(RigDescription, AFileDescribesWhereEachValueCameFrom) {
  RigFile rig;
  rig.path = "my_rig.yaml";
  rig.plant = {{"cart_pendulum.cart_mass_kg", 0.8}};
  const RigDescription d = DescribeRigFile(rig);
  EXPECT_EQ(d.parameters[0].source, "file my_rig.yaml");
  EXPECT_EQ(d.parameters[0].value_si, 0.8);
  EXPECT_EQ(d.parameters[1].source, "default");
  ExpectNear(d.derived.effective_cart_mass_kg, 0.8 + d.derived.reflected_rotor_mass_kg, 1e-12, "own cart");
}

TEST(RigDescription, JsonEscapesWhatAPathMayHold) {
  RigFile rig;
  rig.path = "my \"rig\"\x1b.yaml";
  const std::string json = DescriptionJson(DescribeRigFile(rig));
  EXPECT_NE(json.find("\"subject\": \"rig file my \\\"rig\\\"\\u001b.yaml\""), std::string::npos) << json.substr(0, 80);
}

}  // namespace
}  // namespace cosim
