#include "plant/linearize.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "plant/dynamics.h"

namespace plant {

namespace {
PlantParams WithoutCoulomb(PlantParams p) {
  p.friction.cart_coulomb_n = 0.0;
  p.friction.pivot_coulomb_n_m = 0.0;
  return p;
}

LinearModel LinearizeUpright(PlantParams p, Drive::Kind kind) {
  p = WithoutCoulomb(p);
  p.integrator.electrical = ElectricalModel::kQuasiStatic;
  const Dynamics dyn(p);
  auto f = [&](const Eigen::Vector4d& y, double u) -> Eigen::Vector4d {
    Drive d;
    d.kind = kind;
    d.force_n = u;
    d.voltage_v = u;
    d.mode = u >= 0.0 ? BridgeMode::kForward : BridgeMode::kReverse;
    d.duty = std::abs(u);
    StateVector full;
    full << y, 0.0;
    return dyn.Evaluate(full, d, Contact::kNone).dydt.head<4>();
  };
  return NumericalJacobian(f, Eigen::Vector4d::Zero(), 0.0);
}
}  // namespace

LinearModel LinearizeUprightForce(const PlantParams& params) {
  return LinearizeUpright(params, Drive::Kind::kIdealForce);
}

LinearModel LinearizeUprightVoltage(const PlantParams& params) {
  return LinearizeUpright(params, Drive::Kind::kTerminalVoltage);
}

LinearModel LinearizeUprightDuty(const PlantParams& params) {
  return LinearizeUpright(params, Drive::Kind::kBridgeDriven);
}

Eigen::Vector4cd Poles(const Eigen::Matrix4d& a) { return Eigen::EigenSolver<Eigen::Matrix4d>(a).eigenvalues(); }

double UnstablePole_per_s(const Eigen::Matrix4d& a) { return Poles(a).real().maxCoeff(); }

}  // namespace plant
