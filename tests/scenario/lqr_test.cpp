// The Riccati solver against the textbook case, and the paper's Fig. 13 LQR
// against the plant it was computed for: the closed loop is stable.
#include "cosim/lqr.h"

#include <gtest/gtest.h>

#include <cmath>

#include "plant/linearize.h"
#include "plant/plant_params.h"

namespace cosim {
namespace {

// Double integrator x'' = u, J = integral(x^2 + x'^2 + u^2): K = [1, sqrt(3)].
TEST(LqrTest, DoubleIntegratorHasTheKnownGain) {
  Eigen::Matrix2d a;
  a << 0, 1, 0, 0;
  const Eigen::Vector2d b(0, 1);
  const LqrSolution sol = SolveLqr(a, b, Eigen::Matrix2d::Identity(), Eigen::MatrixXd::Identity(1, 1));
  EXPECT_NEAR(sol.k(0, 0), 1.0, 1e-9);
  EXPECT_NEAR(sol.k(0, 1), std::sqrt(3.0), 1e-9);
  EXPECT_LT(sol.residual, 1e-9);
}

TEST(LqrTest, Fig13GainStabilisesTheHeavyPendulum) {
  const plant::LinearModel lin = plant::LinearizeUprightForce(plant::Fig12Heavy());
  Eigen::Matrix4d q = Eigen::Matrix4d::Zero();
  q(0, 0) = 1.0;  // x
  q(2, 2) = 2.0;  // theta
  const LqrSolution sol = SolveLqr(lin.a, lin.b, q, Eigen::MatrixXd::Constant(1, 1, 0.001));
  EXPECT_LT(sol.residual, 1e-6);
  const Eigen::MatrixXd closed = lin.a - lin.b * sol.k;
  const Eigen::Vector4cd poles = plant::Poles(closed);
  for (Eigen::Index i = 0; i < poles.size(); ++i) EXPECT_LT(poles[i].real(), 0.0) << poles[i];
  // The open loop is not: the upright pendulum has a pole in the right half plane.
  EXPECT_GT(plant::UnstablePole_per_s(lin.a), 1.0);
}

}  // namespace
}  // namespace cosim
