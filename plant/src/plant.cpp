#include "plant/plant.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "cubic.h"
#include "phi_functions.h"

namespace plant {

namespace {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
// C++20 deduces this for aggregates; clang before 17 still needs the guide.
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

Drive FromPins(BridgePins pins) {
  const BridgeMode mode = Decode(pins);
  Drive d;
  if (mode == BridgeMode::kCoast) {
    d.kind = Drive::Kind::kBridgeCoast;
  } else {
    d.kind = Drive::Kind::kBridgeDriven;
    d.mode = mode;
    d.duty = 1.0;
  }
  return d;
}

Drive FromAverage(const AverageBridge& a) {
  const double duty = std::clamp(a.duty, 0.0, 1.0);
  if (duty == 0.0) return FromPins({false, a.in1, a.in2});
  Drive d = FromPins({true, a.in1, a.in2});
  d.duty = duty;
  return d;
}

// Fraction s in [0, 1] of a sub-step at which the cart first reaches `limit`,
// from the Hermite cubic of x through the sub-step's end states.
double CrossingFraction(const StateVector& y0, const StateVector& y1, double h_s, double limit, bool upper) {
  const double sign = upper ? 1.0 : -1.0;
  const cubic::Cubic x = cubic::FromHermite(sign * y0[0], sign * y0[1] * h_s, sign * y1[0], sign * y1[1] * h_s);
  const double level = sign * limit;
  std::array<double, 4> knots{};
  const int n = cubic::MonotoneKnots(x, knots);
  for (int i = 0; i + 1 < n; ++i) {
    if (x(knots[i + 1]) > level) return cubic::SolveBracketed(x, level, knots[i], knots[i + 1]);
  }
  return 1.0;
}

}  // namespace

Plant::Plant(const PlantParams& params, const State& initial) : dyn_((Validate(params), params)) { SetState(initial); }

void Plant::SetState(const State& s) {
  const TrackParams& t = params().track;
  if (!(s.cart_pos_m >= t.min_cart_pos_m && s.cart_pos_m <= t.max_cart_pos_m)) {
    throw std::invalid_argument("plant state: cart_pos_m must lie between the end stops, got " +
                                std::to_string(s.cart_pos_m));
  }
  y_ = ToVector(s);
  contact_ = Contact::kNone;
  trace_.Reset(y_);
  event_count_ = 0;
  Invalidate();
}

std::optional<EndStop> Plant::contact() const {
  if (contact_ == Contact::kMin) return EndStop::kMin;
  if (contact_ == Contact::kMax) return EndStop::kMax;
  return std::nullopt;
}

void Plant::SetDisturbance(const Disturbance& d) {
  dyn_.disturbance = d;
  Invalidate();
}

void Plant::Grab(double theta_rad) {
  dyn_.hand = {true, theta_rad};
  Invalidate();
}

void Plant::Release() {
  dyn_.hand.holding = false;
  Invalidate();
}

void Plant::Advance(double dt_s, const ActuatorInput& input) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("Plant::Advance: dt_s must be > 0, got " + std::to_string(dt_s));
  trace_.Reset(y_);
  event_count_ = 0;
  Continue(dt_s, input);
}

void Plant::RewindTo(double t_s) {
  constexpr double kSlack_s = 1e-9;
  const double duration = trace_.duration_s();
  if (t_s < -kSlack_s || t_s > duration + kSlack_s) {
    throw std::out_of_range("Plant::RewindTo: t_s = " + std::to_string(t_s) + " outside the last step [0, " +
                            std::to_string(duration) + "]");
  }
  if (t_s >= duration) return;
  std::size_t i = 0;
  while (i + 1 < trace_.size() && t_s >= trace_[i].t1_s) ++i;
  const TracePiece piece = trace_[i];
  const PieceStart start = piece_starts_[i];
  trace_.Truncate(i);
  y_ = piece.y0;
  contact_ = start.contact;
  Invalidate();
  while (event_count_ > 0 && events_[event_count_ - 1].t_s > t_s) --event_count_;
  if (t_s > piece.t0_s) {
    Substep(piece.t0_s, t_s - piece.t0_s, start.drive);
  } else {
    EvaluateHere(start.drive);
  }
  actuator_force_n_ = cached_eval_.actuator_force_n;
}

void Plant::AppendPiece(const TracePiece& piece, const Drive& u) {
  piece_starts_[trace_.size()] = {u, contact_};
  trace_.Append(piece);
}

void Plant::Continue(double dt_s, const ActuatorInput& input) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("Plant::Continue: dt_s must be > 0, got " + std::to_string(dt_s));
  const double t0 = trace_.duration_s();
  std::visit(Overloaded{
                 [&](const AverageBridge& a) { Integrate(t0, t0 + dt_s, FromAverage(a)); },
                 [&](const IdealForce& f) {
                   Drive d;
                   d.kind = Drive::Kind::kIdealForce;
                   const double limit = params().ideal.max_force_n;
                   d.force_n = std::clamp(f.force_n, -limit, limit);
                   Integrate(t0, t0 + dt_s, d);
                 },
                 [&](const PinSequence& seq) {
                   double t = 0.0;  // since this input's start
                   BridgePins pins = seq.initial();
                   for (std::size_t i = 0; i < seq.size(); ++i) {
                     const PinSequence::Change& change = seq[i];
                     if (!(change.t_s >= 0.0 && change.t_s <= dt_s)) {
                       throw std::invalid_argument("Plant::Advance: pin change at t_s = " + std::to_string(change.t_s) +
                                                   " outside the step [0, " + std::to_string(dt_s) + "]");
                     }
                     if (change.t_s > t) {
                       Integrate(t0 + t, t0 + change.t_s, FromPins(pins));
                       t = change.t_s;
                     }
                     pins = change.pins;
                   }
                   if (dt_s > t) Integrate(t0 + t, t0 + dt_s, FromPins(pins));
                 },
             },
             input);
}

// Sub-steps as long as the state they start from allows (Dynamics::
// StepLimit_s: the bridge drop's knee, or the cap), the rest of the span split
// evenly so that no sliver is left at its end.
void Plant::Integrate(double t0_s, double t1_s, const Drive& u) {
  double t = t0_s;
  while (t < t1_s) {
    const double limit = dyn_.StepLimit_s(y_, EvaluateHere(u).dydt[4], u);
    const double remaining = t1_s - t;
    const int n = std::max(1, static_cast<int>(std::ceil(remaining / limit - 1e-9)));
    const double tb = n == 1 ? t1_s : t + remaining / n;
    Substep(t, tb - t, u);
    t = tb;
  }
  actuator_force_n_ = EvaluateHere(u).actuator_force_n;
}

const Evaluation& Plant::EvaluateHere(const Drive& u) {
  if (!cache_valid_ || cached_contact_ != contact_ || !(cached_drive_ == u)) {
    Remember(dyn_.Evaluate(y_, u, contact_), u);
  }
  return cached_eval_;
}

void Plant::Remember(const Evaluation& e, const Drive& u) {
  cached_eval_ = e;
  cached_drive_ = u;
  cached_contact_ = contact_;
  cache_valid_ = true;
}

void Plant::UpdateContact(const Drive& u) {
  if (contact_ == Contact::kNone) return;
  const double wall_n = EvaluateHere(u).wall_force_n;
  // A stop can push, not pull.
  if ((contact_ == Contact::kMax && wall_n > 0.0) || (contact_ == Contact::kMin && wall_n < 0.0)) {
    contact_ = Contact::kNone;
    Invalidate();
  }
}

// Exponential RK4 (Cox and Matthews' ETDRK4) on the current, classical RK4 on
// the mechanical states, all on the same four stages. The current's linear
// decay at rate lambda = (R + the bridge's linear drop) / L is integrated
// exactly, and so is its response to whatever else drives it while that stays
// constant (the source, the back-EMF, the knee of the drop: the residual n =
// i' + lambda i). So away from the knee a step is not bounded by L/R, and a
// held drive settles at exactly the right current at any step length. (Lawson's
// RK4, which was here before, decays exactly but settles a held drive 0.4 %
// high at lambda h = 2, and three times too high at lambda h = 20.) With
// lambda = 0 it is classical RK4.
StateVector Plant::Rk4(const StateVector& y, const Evaluation& e0, double h_s, const Drive& u) const {
  const double lambda = dyn_.CurrentDecayRate_per_s(u);
  const StateVector& f0 = e0.dydt;
  if (lambda == 0.0) {
    const StateVector k2 = dyn_.Evaluate(y + 0.5 * h_s * f0, u, contact_).dydt;
    const StateVector k3 = dyn_.Evaluate(y + 0.5 * h_s * k2, u, contact_).dydt;
    const StateVector k4 = dyn_.Evaluate(y + h_s * k3, u, contact_).dydt;
    return y + (h_s / 6.0) * (f0 + 2.0 * (k2 + k3) + k4);
  }
  const double z = -lambda * h_s;
  const double expm1_half = std::expm1(0.5 * z);
  const double e_half = 1.0 + expm1_half;
  const double e_full = e_half * e_half;
  const double q = -expm1_half / lambda;  // (1 - e_half) / lambda, without cancelling
  const PhiFunctions phi = Phi(z, expm1_half * (2.0 + expm1_half));
  const double w1 = phi.phi1 - 3.0 * phi.phi2 + 4.0 * phi.phi3;
  const double w23 = phi.phi2 - 2.0 * phi.phi3;
  const double w4 = 4.0 * phi.phi3 - phi.phi2;
  const auto residual = [&](const StateVector& f, const StateVector& at) { return f[4] + lambda * at[4]; };

  const double n1 = residual(f0, y);
  StateVector y2 = y + 0.5 * h_s * f0;
  y2[4] = e_half * y[4] + q * n1;
  const StateVector k2 = dyn_.Evaluate(y2, u, contact_).dydt;
  const double n2 = residual(k2, y2);
  StateVector y3 = y + 0.5 * h_s * k2;
  y3[4] = e_half * y[4] + q * n2;
  const StateVector k3 = dyn_.Evaluate(y3, u, contact_).dydt;
  const double n3 = residual(k3, y3);
  StateVector y4 = y + h_s * k3;
  y4[4] = e_half * y2[4] + q * (2.0 * n3 - n1);
  const StateVector k4 = dyn_.Evaluate(y4, u, contact_).dydt;
  const double n4 = residual(k4, y4);
  StateVector y1 = y + (h_s / 6.0) * (f0 + 2.0 * (k2 + k3) + k4);
  y1[4] = e_full * y[4] + h_s * (w1 * n1 + 2.0 * w23 * (n2 + n3) + w4 * n4);
  return y1;
}

// Clamping the current at the end of the step in which it crossed zero would
// carry its slope past the crossing: an error of first order in h (1.2 % of an
// open-loop PWM's speed at 36 us steps). The crossing is found on the RK4
// step length. In the freewheel i' = -lambda i + n, with n (the clamp and the
// back-EMF) nearly constant over its tens of microseconds: the first guess is
// the exact crossing for n held at its start value, then Newton steps with
// slope n - lambda i. The decay is far from linear over a long step;
// regula falsi from the step's ends alone took six RK4 steps, this mostly one.
namespace {
struct Freewheel {
  double i0_a;
  double lambda_per_s;
  double n0_a_per_s;  // i' + lambda i at the start
};
// Done when the crossing is placed to 100 ns: at the freewheel's 7 kA/s the
// current then set to zero is 0.7 mA, against the amperes that just decayed,
// and its 35 pA s of charge is nothing the cart or the firmware can see. Most
// first guesses are that close.
bool CrossingFound(const Freewheel& f, double i_a) {
  const double time_error_s = std::abs(i_a / (f.n0_a_per_s - f.lambda_per_s * i_a));
  return time_error_s <= 1e-7 || std::abs(i_a) <= 1e-7 * std::abs(f.i0_a);
}
double NewtonStep_s(const Freewheel& f, double hc_s, double i_a) {
  const double slope = f.n0_a_per_s - f.lambda_per_s * i_a;
  return slope != 0.0 ? hc_s - i_a / slope : -1.0;
}
// The exact crossing for a constant n; not above 0 when n does not drive the
// current toward zero.
double ExactCrossing_s(const Freewheel& f) {
  if (!(f.n0_a_per_s * f.i0_a < 0.0)) return -1.0;
  return f.lambda_per_s > 0.0 ? std::log1p(-f.lambda_per_s * f.i0_a / f.n0_a_per_s) / f.lambda_per_s
                              : -f.i0_a / f.n0_a_per_s;
}
// From the current i0 and its derivative at a step's start.
Freewheel FreewheelFrom(double i0_a, const Evaluation& e0, double lambda_per_s) {
  return {i0_a, lambda_per_s, e0.dydt[4] + lambda_per_s * i0_a};
}
}  // namespace

std::optional<double> Plant::PredictedFlybackEnd_s(const Evaluation& e0, double h_s, const Drive& stages,
                                                   StateVector& y_end) const {
  const Freewheel f = FreewheelFrom(y_[4], e0, dyn_.CurrentDecayRate_per_s(stages));
  double hc = ExactCrossing_s(f);
  for (int iter = 0; iter < 4; ++iter) {
    if (!(hc > 0.0 && hc < h_s)) return std::nullopt;
    y_end = Rk4(y_, e0, hc, stages);
    if (CrossingFound(f, y_end[4])) return hc;
    hc = NewtonStep_s(f, hc, y_end[4]);
  }
  return std::nullopt;
}

double Plant::FlybackEnd_s(const Evaluation& e0, double h_s, double current_end_a, const Drive& stages,
                           StateVector& y_end) const {
  const Freewheel f = FreewheelFrom(y_[4], e0, dyn_.CurrentDecayRate_per_s(stages));
  double lo = 0.0, hi = h_s, i_lo = f.i0_a, i_hi = current_end_a;
  double hc = h_s * i_lo / (i_lo - i_hi);
  if (const double exact_s = ExactCrossing_s(f); exact_s > 0.0 && exact_s < h_s) hc = exact_s;
  int side = 0;
  for (int iter = 0;; ++iter) {
    y_end = Rk4(y_, e0, hc, stages);
    const double i = y_end[4];
    if (CrossingFound(f, i) || iter == 5) break;
    // Illinois' regula falsi keeps the bracket; Newton steps inside it.
    if (i * i_lo > 0.0) {
      lo = hc;
      i_lo = i;
      if (side == -1) i_hi *= 0.5;
      side = -1;
    } else {
      hi = hc;
      i_hi = i;
      if (side == 1) i_lo *= 0.5;
      side = 1;
    }
    double next = NewtonStep_s(f, hc, i);
    if (!(next > lo && next < hi)) next = lo + (hi - lo) * i_lo / (i_lo - i_hi);
    hc = next;
  }
  return hc;
}

void Plant::AfterStep(StateVector& y, const StateVector& y_before, const Drive& u) const {
  if (u.kind != Drive::Kind::kIdealForce) {
    if (dyn_.quasi_static()) {
      y[4] = dyn_.QuasiStaticCurrent_a(y[1], u);
    } else if (u.kind == Drive::Kind::kBridgeCoast && y_before[4] * y[4] < 0.0) {
      y[4] = 0.0;  // the flyback diodes block: the freewheel current stops at zero
    }
  }
  if (contact_ != Contact::kNone) {
    const TrackParams& t = params().track;
    y[0] = contact_ == Contact::kMax ? t.max_cart_pos_m : t.min_cart_pos_m;
    y[1] = 0.0;
  }
}

void Plant::Impact(StateVector& y, EndStop stop, double t_s, bool force_inelastic) {
  const TrackParams& track = params().track;
  const CartPendulumParams& cp = params().cart_pendulum;
  const double v = y[1];
  if (event_count_ < events_.size()) events_[event_count_++] = {t_s, stop, std::abs(v)};
  double v_after = -track.restitution * v;
  const bool rests = force_inelastic || std::abs(v_after) < track.rest_speed_m_per_s;
  if (rests) v_after = 0.0;
  // Impulse on the cart only: the pendulum's generalized momentum is unchanged,
  // -m d cos(th) dv + J dth' = 0.
  y[3] += cp.pole_mass_kg * cp.pivot_to_com_m * std::cos(y[2]) * (v_after - v) / PivotInertia_kg_m2(cp);
  y[0] = stop == EndStop::kMax ? track.max_cart_pos_m : track.min_cart_pos_m;
  y[1] = v_after;
  contact_ = rests ? (stop == EndStop::kMax ? Contact::kMax : Contact::kMin) : Contact::kNone;
  Invalidate();
}

void Plant::Substep(double t0_s, double h_s, const Drive& u) {
  constexpr int kMaxSplits = 16;
  const TrackParams& track = params().track;
  const double t_end = t0_s + h_s;
  double t = t0_s;
  for (int split = 0; split < kMaxSplits && t < t_end; ++split) {
    // Late in a pathological chatter between release and re-impact, stay on the stop.
    if (split < kMaxSplits / 2) UpdateContact(u);
    const Evaluation e0 = EvaluateHere(u);
    const StateVector& f0 = e0.dydt;
    const double h = t_end - t;
    // A freewheel current keeps its clamp through the step's stages; where it
    // would cross zero the step is split below.
    const bool freewheeling = u.kind == Drive::Kind::kBridgeCoast && !dyn_.quasi_static() && y_[4] != 0.0;
    Drive stages = u;
    if (freewheeling) stages.freewheel_sign = y_[4] > 0.0 ? 1 : -1;
    // The diodes block from the zero crossing on: the step ends there.
    const auto end_flyback = [&](double hc, StateVector& yc) {
      yc[4] = 0.0;
      AfterStep(yc, y_, u);
      AppendPiece({t, t + hc, y_, f0, yc, dyn_.Evaluate(yc, u, contact_).dydt}, u);
      y_ = yc;
      t += hc;
      Invalidate();
    };
    if (freewheeling && split + 1 < kMaxSplits) {
      // Straight to the crossing when it is due inside the step, without the
      // whole step first; unless the cart reaches a stop before it.
      StateVector yc;
      if (const std::optional<double> hc = PredictedFlybackEnd_s(e0, h, stages, yc)) {
        if (contact_ != Contact::kNone || (yc[0] <= track.max_cart_pos_m && yc[0] >= track.min_cart_pos_m)) {
          end_flyback(*hc, yc);
          continue;
        }
      }
    }
    StateVector y1 = Rk4(y_, e0, h, stages);
    const double current_end_a = y1[4];  // before AfterStep clamps it
    const bool flyback_ends = freewheeling && y_[4] * current_end_a < 0.0;
    AfterStep(y1, y_, u);
    const bool past_max = y1[0] > track.max_cart_pos_m;
    const bool past_min = y1[0] < track.min_cart_pos_m;
    if (contact_ == Contact::kNone && (past_max || past_min)) {
      const double limit = past_max ? track.max_cart_pos_m : track.min_cart_pos_m;
      double hc = h * CrossingFraction(y_, y1, h, limit, past_max);
      // Newton on the RK4 step length: yc is always the state at hc.
      StateVector yc = y_;
      for (int iter = 0; hc > 0.0; ++iter) {
        yc = Rk4(y_, e0, hc, stages);
        AfterStep(yc, y_, u);
        const double miss = yc[0] - limit;
        if (std::abs(miss) < 1e-13 || yc[1] == 0.0 || iter == 4) break;
        hc = std::clamp(hc - miss / yc[1], 0.0, h);
      }
      if (hc <= 0.0) yc = y_;
      yc[0] = limit;
      if (hc > 0.0) AppendPiece({t, t + hc, y_, f0, yc, dyn_.Evaluate(yc, u, contact_).dydt}, u);
      y_ = yc;
      t += hc;
      Impact(y_, past_max ? EndStop::kMax : EndStop::kMin, t, split >= kMaxSplits / 4);
      continue;
    }
    if (flyback_ends && split + 1 < kMaxSplits) {
      StateVector yc;
      end_flyback(FlybackEnd_s(e0, h, current_end_a, stages, yc), yc);
      continue;
    }
    const Evaluation e1 = dyn_.Evaluate(y1, u, contact_);
    AppendPiece({t, t_end, y_, f0, y1, e1.dydt}, u);
    y_ = y1;
    Remember(e1, u);
    t = t_end;
  }
  if (t < t_end) throw std::logic_error("Plant::Substep: end-stop handling did not finish the sub-step");
}

}  // namespace plant
