#pragma once
// Incremental encoder on the pivot (Omron E6B2-CWZ6C, 600 ppr, read x4): the
// count from the angle, and the exact instants inside a step at which it changes
// (what the cosim turns into A/B edges on PE4/PE5).
//
// Count k covers the angle positions p in [B(k), B(k+1)), p = (theta - zero) *
// 2400 / (2 pi), B(k) = k - 1/2 (+ the B-channel phase error on B's edges):
// upright = 0 and hanging (-pi) = -1200 sit in the middle of their counts, so a
// pendulum at rest there does not chatter. Quadrature: count k mod 4 = 0, 1, 2, 3
// <-> (A, B) = (0,0), (0,1), (1,1), (1,0); counting up (anticlockwise) B leads A,
// as on the MCU's pins (cosim/quadrature_encoder.h; README.md, "Conventions").
#include <array>
#include <cstddef>
#include <cstdint>

#include "plant/rng.h"
#include "plant/step_trace.h"

namespace plant {

struct EncoderParams {
  /// Lines per revolution [-]. Paper, Table II: Omron E6B2-CWZ6C, 600 ppr.
  int pulses_per_rev = 600;
  /// Angle read as count 0 [rad]. 0: the firmware's zero is upright (paper: hanging = -1200).
  double zero_angle_rad = 0.0;
  /// Error of B's phase from the ideal 90 electrical degrees [deg]: shifts B's
  /// edges by this / 90 counts. E6B2 datasheet: phase difference 90 +- 45 deg. Default 0.
  /// Must stay within +-40 deg so edges keep their order.
  double b_phase_error_deg = 0.0;
  /// Standard deviation of Gaussian edge-time jitter [s]. Default 0.
  double edge_jitter_s = 0.0;
  /// A dark slot on channel A (dirt on the disk): index in [0, pulses_per_rev) of
  /// the line whose A pulse is missing on every pass; -1 = none (default).
  int dark_slot_a = -1;
};

/// One change of the encoder's lines inside a step.
struct EncoderEdge {
  /// Time since the step's start [s], in (0, step duration].
  double t_s;
  /// The count after this change (the shaft's true position count).
  std::int32_t count;
  /// Line levels after the change.
  bool a;
  bool b;
};

/// The changes inside one step, in time order; fixed capacity, no allocation.
struct EncoderEdges {
  static constexpr std::size_t kCapacity = 256;
  std::array<EncoderEdge, kCapacity> edges{};
  std::size_t size = 0;
  const EncoderEdge* begin() const { return edges.data(); }
  const EncoderEdge* end() const { return edges.data() + size; }
};

class Encoder {
 public:
  /// Throws std::invalid_argument for bad parameters. The Rng drives the jitter.
  explicit Encoder(const EncoderParams& params, Rng rng = Rng(0));

  int counts_per_rev() const { return 4 * params_.pulses_per_rev; }
  /// The count at an angle [rad].
  std::int32_t Count(double theta_rad) const;
  /// The line levels at an angle (after the dark-slot fault).
  void Levels(double theta_rad, bool& a, bool& b) const;
  /// The ideal quadrature levels of a count.
  static void QuadratureLevels(std::int32_t count, bool& a, bool& b);

  /// Every line change inside the last step (root-finding on the step's Hermite
  /// cubic for theta), jittered if so configured. Throws std::length_error past
  /// kCapacity changes (a step far too long for the shaft's speed).
  void CountChangesInStep(const StepTrace& step, EncoderEdges& out);

  const EncoderParams& params() const { return params_; }

 private:
  double Position(double theta_rad) const;  // in counts
  double Boundary(std::int32_t k) const;    // lowest position of count k
  std::int32_t CountAtPosition(double p) const;
  void LineLevels(std::int32_t count, bool& a, bool& b) const;

  EncoderParams params_;
  Rng rng_;
  double counts_per_rad_;
  double b_shift_counts_;
};

}  // namespace plant
