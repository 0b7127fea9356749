#include "plant/encoder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "cubic.h"

namespace plant {

namespace {
std::int32_t Mod4(std::int32_t k) { return k & 3; }  // two's complement: floor mod 4
std::int32_t FloorDiv4(std::int32_t k) { return k >> 2; }

// Appends a change, keeping the times strictly increasing (a turning point
// exactly on a boundary gives two changes at one instant: they are kept, one
// ulp apart, as the zero-width glitch they are).
void Push(EncoderEdges& out, double t_s, std::int32_t count, bool a, bool b) {
  if (out.size > 0 && t_s <= out.edges[out.size - 1].t_s) {
    t_s = std::nextafter(out.edges[out.size - 1].t_s, std::numeric_limits<double>::infinity());
  }
  if (t_s <= 0.0) t_s = std::numeric_limits<double>::denorm_min();
  if (out.size == EncoderEdges::kCapacity) {
    throw std::length_error("Encoder::CountChangesInStep: more than " + std::to_string(EncoderEdges::kCapacity) +
                            " edges in one step");
  }
  out.edges[out.size++] = {t_s, count, a, b};
}
}  // namespace

Encoder::Encoder(const EncoderParams& params, Rng rng) : params_(params), rng_(rng) {
  if (params_.pulses_per_rev <= 0) {
    throw std::invalid_argument("encoder.pulses_per_rev must be > 0, got " + std::to_string(params_.pulses_per_rev));
  }
  if (!(std::abs(params_.b_phase_error_deg) <= 40.0)) {
    throw std::invalid_argument("encoder.b_phase_error_deg must be within +-40, got " +
                                std::to_string(params_.b_phase_error_deg));
  }
  if (!(params_.edge_jitter_s >= 0.0)) {
    throw std::invalid_argument("encoder.edge_jitter_s must be >= 0, got " + std::to_string(params_.edge_jitter_s));
  }
  if (params_.dark_slot_a < -1 || params_.dark_slot_a >= params_.pulses_per_rev) {
    throw std::invalid_argument("encoder.dark_slot_a must be -1 or in [0, pulses_per_rev), got " +
                                std::to_string(params_.dark_slot_a));
  }
  counts_per_rad_ = counts_per_rev() / (2.0 * std::numbers::pi);
  b_shift_counts_ = params_.b_phase_error_deg / 90.0;
}

double Encoder::Position(double theta_rad) const { return (theta_rad - params_.zero_angle_rad) * counts_per_rad_; }

double Encoder::Boundary(std::int32_t k) const {
  // Between k-1 and k the B line toggles for odd k, the A line for even k.
  return double(k) - 0.5 + (Mod4(k) % 2 == 1 ? b_shift_counts_ : 0.0);
}

std::int32_t Encoder::CountAtPosition(double p) const {
  auto k = static_cast<std::int32_t>(std::floor(p + 0.5));
  while (Boundary(k) > p) --k;
  while (Boundary(k + 1) <= p) ++k;
  return k;
}

std::int32_t Encoder::Count(double theta_rad) const { return CountAtPosition(Position(theta_rad)); }

void Encoder::QuadratureLevels(std::int32_t count, bool& a, bool& b) {
  const std::int32_t phase = Mod4(count);
  a = phase == 2 || phase == 3;
  b = phase == 1 || phase == 2;
}

void Encoder::LineLevels(std::int32_t count, bool& a, bool& b) const {
  QuadratureLevels(count, a, b);
  if (a && params_.dark_slot_a >= 0) {
    std::int32_t line = FloorDiv4(count) % params_.pulses_per_rev;
    if (line < 0) line += params_.pulses_per_rev;
    if (line == params_.dark_slot_a) a = false;
  }
}

void Encoder::Levels(double theta_rad, bool& a, bool& b) const { LineLevels(Count(theta_rad), a, b); }

void Encoder::CountChangesInStep(const StepTrace& step, EncoderEdges& out) {
  out.size = 0;
  const std::int32_t start_count = CountAtPosition(Position(step.start()[2]));
  bool a = false, b = false;
  LineLevels(start_count, a, b);
  for (std::size_t i = 0; i < step.size(); ++i) {
    const TracePiece& piece = step[i];
    const double h = piece.t1_s - piece.t0_s;
    if (!(h > 0.0)) continue;
    const double p0 = Position(piece.y0[2]), p1 = Position(piece.y1[2]);
    const double m0 = piece.f0[2] * h * counts_per_rad_, m1 = piece.f1[2] * h * counts_per_rad_;
    // Almost every quantum stays inside one count: the Hermite cubic is a
    // convex blend of p0 and p1 plus the slope terms, each at most 4/27 of
    // its slope, so when that whole band lies between two boundaries no
    // count can change and the root search is skipped.
    const double reach = (4.0 / 27.0) * (std::abs(m0) + std::abs(m1));
    if (CountAtPosition(std::min(p0, p1) - reach) == CountAtPosition(std::max(p0, p1) + reach)) continue;
    const cubic::Cubic p = cubic::FromHermite(p0, m0, p1, m1);
    std::array<double, 4> knots{};
    const int n = cubic::MonotoneKnots(p, knots);
    for (int j = 0; j + 1 < n; ++j) {
      const double lo = knots[j], hi = knots[j + 1];
      const std::int32_t c_lo = CountAtPosition(j == 0 ? p0 : p(lo));
      const std::int32_t c_hi = CountAtPosition(j + 2 == n ? p1 : p(hi));
      const std::int32_t dir = c_hi > c_lo ? 1 : -1;
      for (std::int32_t k = c_lo + dir; c_hi != c_lo && k != c_hi + dir; k += dir) {
        const double level = Boundary(dir > 0 ? k : k + 1);
        const double s = cubic::SolveBracketed(p, level, lo, hi);
        bool na = false, nb = false;
        LineLevels(k, na, nb);
        if (na == a && nb == b) continue;  // dark slot: no line moved
        Push(out, piece.t0_s + s * h, k, na, nb);
        a = na;
        b = nb;
      }
    }
  }
  if (params_.edge_jitter_s > 0.0) {
    const double duration = step.duration_s();
    double previous = 0.0;
    for (std::size_t i = 0; i < out.size; ++i) {
      double t = out.edges[i].t_s + rng_.Normal(0.0, params_.edge_jitter_s);
      const double earliest = std::nextafter(previous, std::numeric_limits<double>::infinity());
      // Jitter never reorders: an edge is kept after its predecessor, and inside
      // the step unless edges pile up at its very end.
      t = t > duration ? duration : t;
      t = t < earliest ? earliest : t;
      out.edges[i].t_s = t;
      previous = t;
    }
  }
}

}  // namespace plant
