#pragma once
// Continuous-time LQR: u = -K x minimising integral(x'Qx + u'Ru) for
// x' = A x + B u, from the stabilising solution P of the continuous
// algebraic Riccati equation
//   A'P + P A - P B R^-1 B' P + Q = 0,   K = R^-1 B' P.
// Solved here: the stable invariant subspace of the Hamiltonian matrix
// (eigenvectors of its eigenvalues with negative real part) gives P, which
// Newton-Kleinman iterations (one Lyapunov solve each) then polish.
#include <Eigen/Core>

namespace cosim {

struct LqrSolution {
  Eigen::MatrixXd p;      // the Riccati solution (symmetric, positive semidefinite)
  Eigen::MatrixXd k;      // the gain, u = -K x
  double residual = 0.0;  // max |A'P + PA - PBR^-1B'P + Q|
};

// Throws std::invalid_argument for mismatched sizes or R not positive
// definite, std::runtime_error if (A, B) has no stabilising solution (the
// Hamiltonian has eigenvalues on the imaginary axis).
LqrSolution SolveLqr(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& q,
                     const Eigen::MatrixXd& r);

// The residual of the Riccati equation at P (max abs entry).
double RiccatiResidual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& q,
                       const Eigen::MatrixXd& r, const Eigen::MatrixXd& p);

}  // namespace cosim
