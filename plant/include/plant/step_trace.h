#pragma once
// The last Advance() as a chain of cubic Hermite pieces, one per RK4 sub-step
// (more where a pin change or an end-stop impact splits one). Each piece keeps
// its end states and their time derivatives, so the state at any instant inside
// the step is the Hermite cubic through them: exact at the knots, O(h^4)
// between, and exact across the velocity jump of an impact (a knot sits there).
#include <array>
#include <cstddef>

#include "plant/state.h"

namespace plant {

struct TracePiece {
  double t0_s = 0.0;  ///< since the step's start
  double t1_s = 0.0;
  StateVector y0 = StateVector::Zero();
  StateVector f0 = StateVector::Zero();  ///< dy/dt at t0 (this piece's input)
  StateVector y1 = StateVector::Zero();
  StateVector f1 = StateVector::Zero();  ///< dy/dt at t1 (this piece's input)
};

class StepTrace {
 public:
  static constexpr std::size_t kMaxPieces = 64;

  /// An empty step (duration 0) at state y.
  void Reset(const StateVector& y);
  /// Throws std::length_error when full (a step needing > 64 sub-steps: call Advance more often).
  void Append(const TracePiece& piece);
  /// Keeps the first n pieces (n <= size()).
  void Truncate(std::size_t n) { count_ = n < count_ ? n : count_; }

  double duration_s() const { return count_ == 0 ? 0.0 : pieces_[count_ - 1].t1_s; }
  const StateVector& start() const { return start_; }
  const StateVector& end() const { return count_ == 0 ? start_ : pieces_[count_ - 1].y1; }
  std::size_t size() const { return count_; }
  const TracePiece& operator[](std::size_t i) const { return pieces_[i]; }

  /// State at t_s in [0, duration_s()] since the step's start (just before an impact at a knot).
  /// Throws std::out_of_range more than 1 ns outside; clamps within.
  StateVector VectorAt(double t_s) const;
  State StateAt(double t_s) const { return FromVector(VectorAt(t_s)); }

 private:
  StateVector start_ = StateVector::Zero();
  std::array<TracePiece, kMaxPieces> pieces_{};
  std::size_t count_ = 0;
};

/// The cubic Hermite of one component k of a piece at normalised time s in [0, 1].
inline double HermiteComponent(const TracePiece& p, int k, double s) {
  const double h = p.t1_s - p.t0_s;
  const double s2 = s * s;
  const double s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * p.y0[k] + (s3 - 2 * s2 + s) * h * p.f0[k] + (-2 * s3 + 3 * s2) * p.y1[k] +
         (s3 - s2) * h * p.f1[k];
}

}  // namespace plant
