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
  const Drive coast;
  start_actuation_ = ActuationOf(EvaluateHere(coast), coast);
  start_integral_ = integral_;
}

Actuation Plant::ActuationOf(const Evaluation& e, const Drive& u) const {
  return {e.actuator_force_n, e.terminal_v, e.current_a, EffectiveDuty(u)};
}

std::optional<EndStop> Plant::contact() const {
  if (contact_ == Contact::kMin) return EndStop::kMin;
  if (contact_ == Contact::kMax) return EndStop::kMax;
  return std::nullopt;
}

void Plant::SetDisturbance(const Disturbance& d) {
  around_.disturbance = d;
  Invalidate();
}

void Plant::Grab(double theta_rad) {
  around_.hand = {true, theta_rad};
  Invalidate();
}

void Plant::Release() {
  around_.hand.holding = false;
  Invalidate();
}

void Plant::SetSurroundings(const Surroundings& around) {
  around_ = around;
  Invalidate();
}

void Plant::SetParams(const PlantParams& params) {
  Validate(params);
  dyn_ = Dynamics(params);
  // The last step's pieces were integrated with the old model: re-integrating
  // them (RewindTo, ObserveAt) with the new one would give another past.
  CloseStep();
  Invalidate();
}

void Plant::CloseStep() {
  if (trace_.size() > 0) start_actuation_ = piece_starts_[trace_.size() - 1].at_end;
  start_integral_ = integral_;
  trace_.Reset(y_);
  event_count_ = 0;
}

void Plant::Advance(double dt_s, const ActuatorInput& input) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("Plant::Advance: dt_s must be > 0, got " + std::to_string(dt_s));
  CloseStep();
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
  integral_ = start.integral_at_start;
  Invalidate();
  while (event_count_ > 0 && events_[event_count_ - 1].t_s > t_s) --event_count_;
  if (t_s > piece.t0_s) {
    Substep(piece.t0_s, t_s - piece.t0_s, start.drive);
  } else {
    EvaluateHere(start.drive);
  }
  actuator_force_n_ = cached_eval_.actuator_force_n;
}

void Plant::AppendPiece(double t0_s, double t1_s, const StateVector& y1, const Evaluation& e0, const Evaluation& e1,
                        const Drive& u, const Stepped& step) {
  PieceStart& start = piece_starts_[trace_.size()];
  trace_.Append({t0_s, t1_s, y_, e0.dydt, y1, e1.dydt});
  start.drive = u;
  start.contact = contact_;
  start.integral_at_start = integral_;
  integral_ += step.integral;
  start.integral_at_end = integral_;
  start.at_end = ActuationOf(e1, u);
  start.force_lo_n = std::min({step.force_lo_n, e0.actuator_force_n, e1.actuator_force_n});
  start.force_hi_n = std::max({step.force_hi_n, e0.actuator_force_n, e1.actuator_force_n});
}

Observation Plant::ObserveAt(double t_s) const {
  constexpr double kSlack_s = 1e-9;
  const double duration = trace_.duration_s();
  if (t_s < -kSlack_s || t_s > duration + kSlack_s) {
    throw std::out_of_range("Plant::ObserveAt: t_s = " + std::to_string(t_s) + " outside the last step [0, " +
                            std::to_string(duration) + "]");
  }
  if (trace_.size() == 0 || t_s <= 0.0) return {FromVector(trace_.start()), start_actuation_, start_integral_};
  std::size_t i = 0;
  while (i + 1 < trace_.size() && t_s > trace_[i].t1_s) ++i;
  const TracePiece& piece = trace_[i];
  const PieceStart& start = piece_starts_[i];
  if (t_s >= piece.t1_s) return {FromVector(piece.y1), start.at_end, start.integral_at_end};
  if (t_s <= piece.t0_s) {
    if (i == 0) return {FromVector(trace_.start()), start_actuation_, start_integral_};
    return {FromVector(piece.y0), piece_starts_[i - 1].at_end, start.integral_at_start};
  }
  const Drive& u = start.drive;
  const Evaluation e0 = dyn_.Evaluate(piece.y0, u, start.contact, around_);
  Stepped st = Rk4(piece.y0, e0, t_s - piece.t0_s, StagesFor(u, piece.y0), start.contact);
  AfterStep(st.y, piece.y0, u, start.contact);
  ActuationIntegral integral = start.integral_at_start;
  integral += st.integral;
  return {FromVector(st.y), ActuationOf(dyn_.Evaluate(st.y, u, start.contact, around_), u), integral};
}

void Plant::ForceRangeOfPieces(double t0_s, double t1_s, double& lo_n, double& hi_n) const {
  for (std::size_t i = 0; i < trace_.size(); ++i) {
    const double t = trace_[i].t1_s;
    if (t <= t0_s || t > t1_s) continue;
    lo_n = std::min(lo_n, piece_starts_[i].force_lo_n);
    hi_n = std::max(hi_n, piece_starts_[i].force_hi_n);
  }
}

Drive Plant::StagesFor(const Drive& u, const StateVector& y) const {
  Drive stages = u;
  if (u.kind == Drive::Kind::kBridgeCoast && !dyn_.quasi_static() && y[4] != 0.0) {
    stages.freewheel_sign = y[4] > 0.0 ? 1 : -1;
  }
  return stages;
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
    Remember(dyn_.Evaluate(y_, u, contact_, around_), u);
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
namespace {
// The force's range over the four stages: estimates of the force inside the
// step, where it may peak between two knots.
void StageRange(const Evaluation& e1, const Evaluation& e2, const Evaluation& e3, const Evaluation& e4, double& lo_n,
                double& hi_n) {
  lo_n = std::min({e1.actuator_force_n, e2.actuator_force_n, e3.actuator_force_n, e4.actuator_force_n});
  hi_n = std::max({e1.actuator_force_n, e2.actuator_force_n, e3.actuator_force_n, e4.actuator_force_n});
}

// Simpson's weights on the four stages: the actuation's integrals over a step
// of h_s, to the order of the step itself.
ActuationIntegral StageQuadrature(const Evaluation& e1, const Evaluation& e2, const Evaluation& e3,
                                  const Evaluation& e4, double h_s, const Drive& u) {
  const double w = h_s / 6.0;
  const auto simpson = [&](auto value) { return w * (value(e1) + 2.0 * (value(e2) + value(e3)) + value(e4)); };
  ActuationIntegral q;
  q.force_n_s = simpson([](const Evaluation& e) { return e.actuator_force_n; });
  q.abs_force_n_s = simpson([](const Evaluation& e) { return std::abs(e.actuator_force_n); });
  q.terminal_v_s = simpson([](const Evaluation& e) { return e.terminal_v; });
  q.current_a_s = simpson([](const Evaluation& e) { return e.current_a; });
  q.duty_s = h_s * EffectiveDuty(u);
  return q;
}
}  // namespace

Plant::Stepped Plant::Rk4(const StateVector& y, const Evaluation& e0, double h_s, const Drive& u, Contact contact,
                          bool refine) const {
  const double lambda = dyn_.CurrentDecayRate_per_s(u);
  const StateVector& f0 = e0.dydt;
  if (lambda == 0.0) {
    const Evaluation e2 = dyn_.Evaluate(y + 0.5 * h_s * f0, u, contact, around_);
    const Evaluation e3 = dyn_.Evaluate(y + 0.5 * h_s * e2.dydt, u, contact, around_);
    const Evaluation e4 = dyn_.Evaluate(y + h_s * e3.dydt, u, contact, around_);
    Stepped step{y + (h_s / 6.0) * (f0 + 2.0 * (e2.dydt + e3.dydt) + e4.dydt), StageQuadrature(e0, e2, e3, e4, h_s, u)};
    StageRange(e0, e2, e3, e4, step.force_lo_n, step.force_hi_n);
    if (refine && DrivetrainTurns(e0, e2, e3, e4)) RefineForce(y, e0, h_s, u, contact, step);
    return step;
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
  const Evaluation e2 = dyn_.Evaluate(y2, u, contact, around_);
  const StateVector& k2 = e2.dydt;
  const double n2 = residual(k2, y2);
  StateVector y3 = y + 0.5 * h_s * k2;
  y3[4] = e_half * y[4] + q * n2;
  const Evaluation e3 = dyn_.Evaluate(y3, u, contact, around_);
  const StateVector& k3 = e3.dydt;
  const double n3 = residual(k3, y3);
  StateVector y4 = y + h_s * k3;
  y4[4] = e_half * y2[4] + q * (2.0 * n3 - n1);
  const Evaluation e4 = dyn_.Evaluate(y4, u, contact, around_);
  const StateVector& k4 = e4.dydt;
  const double n4 = residual(k4, y4);
  StateVector y1 = y + (h_s / 6.0) * (f0 + 2.0 * (k2 + k3) + k4);
  y1[4] = e_full * y[4] + h_s * (w1 * n1 + 2.0 * w23 * (n2 + n3) + w4 * n4);

  ActuationIntegral integral = StageQuadrature(e0, e2, e3, e4, h_s, u);
  // Over a step of several time constants the stages' currents are a poor
  // quadrature of an exponential (4 % of the transient at lambda h = 3.5). From
  // i' = -lambda i + n: lambda * integral(i) = integral(n) - (i1 - i0), where n
  // (source, back-EMF, knee) is smooth; the force and terminal voltage, nearly
  // linear in the current, take the same correction.
  constexpr double kStiff = 0.5;
  if (lambda * h_s > kStiff) {
    const double current_a_s = ((h_s / 6.0) * (n1 + 2.0 * (n2 + n3) + n4) - (y1[4] - y[4])) / lambda;
    const double correction_a_s = current_a_s - integral.current_a_s;
    integral.current_a_s = current_a_s;
    // The force per current changes where the drivetrain turns from motoring
    // to back-driven (its efficiency then divides instead of multiplies):
    // the stages' mean, as Simpson weighs them.
    const double force_per_current =
        (e0.force_per_current_n_per_a + 2.0 * (e2.force_per_current_n_per_a + e3.force_per_current_n_per_a) +
         e4.force_per_current_n_per_a) /
        6.0;
    const double force_n_s = correction_a_s * force_per_current;
    integral.force_n_s += force_n_s;
    if (e0.actuator_force_n * e4.actuator_force_n > 0.0) {
      integral.abs_force_n_s += e0.actuator_force_n > 0.0 ? force_n_s : -force_n_s;
    }
    if (u.kind == Drive::Kind::kBridgeDriven) {
      integral.terminal_v_s -= correction_a_s * BridgeDropSlope_ohm(params().bridge, 0.5 * (y[4] + y1[4]));
    }
  }
  Stepped step{y1, integral};
  StageRange(e0, e2, e3, e4, step.force_lo_n, step.force_hi_n);
  if (refine && DrivetrainTurns(e0, e2, e3, e4)) RefineForce(y, e0, h_s, u, contact, step);
  return step;
}

// The drivetrain turned from motoring to back-driven (or back) inside the
// step while the cart's speed passed zero: the force jumps there by the
// gearbox's efficiency squared, which the four stages cannot place. Where the
// net torque passes zero instead (every PWM edge), the force passes zero too
// and only its slope turns, which the stages integrate well; refining those
// steps cost five times the plant's whole budget.
bool Plant::DrivetrainTurns(const Evaluation& e1, const Evaluation& e2, const Evaluation& e3, const Evaluation& e4) {
  const double k = e1.force_per_current_n_per_a;
  const bool regime_changes =
      e2.force_per_current_n_per_a != k || e3.force_per_current_n_per_a != k || e4.force_per_current_n_per_a != k;
  if (!regime_changes) return false;
  const auto speed_sign = [](const Evaluation& e) { return std::signbit(e.dydt[0]); };
  const bool s = speed_sign(e1);
  return speed_sign(e2) != s || speed_sign(e3) != s || speed_sign(e4) != s;
}

// The force's integrals again, by composite Simpson on the step's own states
// at 2 kRefine points (the step integrated to each): the jump then costs at
// most 1/(2 kRefine) of what it cost the stages. Rare (the cart's speed
// passing zero under torque), so its cost does not matter.
void Plant::RefineForce(const StateVector& y, const Evaluation& e0, double h_s, const Drive& u, Contact contact,
                        Stepped& step) const {
  constexpr int kRefine = 8;
  const double h = h_s / (2 * kRefine);
  double force_n_s = 0.0, abs_force_n_s = 0.0;
  for (int j = 0; j <= 2 * kRefine; ++j) {
    const double weight = (j == 0 || j == 2 * kRefine) ? 1.0 : (j % 2 == 1 ? 4.0 : 2.0);
    double force_n = e0.actuator_force_n;
    if (j > 0) {
      StateVector at = Rk4(y, e0, j * h, u, contact, false).y;
      AfterStep(at, y, u, contact);
      force_n = dyn_.Evaluate(at, u, contact, around_).actuator_force_n;
    }
    force_n_s += weight * force_n;
    abs_force_n_s += weight * std::abs(force_n);
    step.force_lo_n = std::min(step.force_lo_n, force_n);
    step.force_hi_n = std::max(step.force_hi_n, force_n);
  }
  step.integral.force_n_s = force_n_s * h / 3.0;
  step.integral.abs_force_n_s = abs_force_n_s * h / 3.0;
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
                                                   Stepped& end) const {
  const Freewheel f = FreewheelFrom(y_[4], e0, dyn_.CurrentDecayRate_per_s(stages));
  double hc = ExactCrossing_s(f);
  for (int iter = 0; iter < 4; ++iter) {
    if (!(hc > 0.0 && hc < h_s)) return std::nullopt;
    end = Rk4(y_, e0, hc, stages, contact_);
    if (CrossingFound(f, end.y[4])) return hc;
    hc = NewtonStep_s(f, hc, end.y[4]);
  }
  return std::nullopt;
}

double Plant::FlybackEnd_s(const Evaluation& e0, double h_s, double current_end_a, const Drive& stages,
                           Stepped& end) const {
  const Freewheel f = FreewheelFrom(y_[4], e0, dyn_.CurrentDecayRate_per_s(stages));
  double lo = 0.0, hi = h_s, i_lo = f.i0_a, i_hi = current_end_a;
  double hc = h_s * i_lo / (i_lo - i_hi);
  if (const double exact_s = ExactCrossing_s(f); exact_s > 0.0 && exact_s < h_s) hc = exact_s;
  int side = 0;
  for (int iter = 0;; ++iter) {
    end = Rk4(y_, e0, hc, stages, contact_);
    const double i = end.y[4];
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

void Plant::AfterStep(StateVector& y, const StateVector& y_before, const Drive& u, Contact contact) const {
  if (u.kind != Drive::Kind::kIdealForce) {
    if (dyn_.quasi_static()) {
      y[4] = dyn_.QuasiStaticCurrent_a(y[1], u);
    } else if (u.kind == Drive::Kind::kBridgeCoast && y_before[4] * y[4] < 0.0) {
      y[4] = 0.0;  // the flyback diodes block: the freewheel current stops at zero
    }
  }
  if (contact != Contact::kNone) {
    const TrackParams& t = params().track;
    y[0] = contact == Contact::kMax ? t.max_cart_pos_m : t.min_cart_pos_m;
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
    const double h = t_end - t;
    // A freewheel current keeps its clamp through the step's stages; where it
    // would cross zero the step is split below.
    const Drive stages = StagesFor(u, y_);
    const bool freewheeling = stages.freewheel_sign != 0;
    // The diodes block from the zero crossing on: the step ends there.
    const auto end_flyback = [&](double hc, Stepped& end) {
      StateVector& yc = end.y;
      yc[4] = 0.0;
      AfterStep(yc, y_, u, contact_);
      AppendPiece(t, t + hc, yc, e0, dyn_.Evaluate(yc, u, contact_, around_), u, end);
      y_ = yc;
      t += hc;
      Invalidate();
    };
    if (freewheeling && split + 1 < kMaxSplits) {
      // Straight to the crossing when it is due inside the step, without the
      // whole step first; unless the cart reaches a stop before it.
      Stepped end;
      if (const std::optional<double> hc = PredictedFlybackEnd_s(e0, h, stages, end)) {
        if (contact_ != Contact::kNone || (end.y[0] <= track.max_cart_pos_m && end.y[0] >= track.min_cart_pos_m)) {
          end_flyback(*hc, end);
          continue;
        }
      }
    }
    Stepped step = Rk4(y_, e0, h, stages, contact_);
    StateVector& y1 = step.y;
    const double current_end_a = y1[4];  // before AfterStep clamps it
    const bool flyback_ends = freewheeling && y_[4] * current_end_a < 0.0;
    AfterStep(y1, y_, u, contact_);
    const bool past_max = y1[0] > track.max_cart_pos_m;
    const bool past_min = y1[0] < track.min_cart_pos_m;
    if (contact_ == Contact::kNone && (past_max || past_min)) {
      const double limit = past_max ? track.max_cart_pos_m : track.min_cart_pos_m;
      double hc = h * CrossingFraction(y_, y1, h, limit, past_max);
      // Newton on the RK4 step length: yc is always the state at hc.
      Stepped end{y_, {}, 0.0, 0.0};
      StateVector& yc = end.y;
      for (int iter = 0; hc > 0.0; ++iter) {
        end = Rk4(y_, e0, hc, stages, contact_);
        AfterStep(yc, y_, u, contact_);
        const double miss = yc[0] - limit;
        if (std::abs(miss) < 1e-13 || yc[1] == 0.0 || iter == 4) break;
        hc = std::clamp(hc - miss / yc[1], 0.0, h);
      }
      if (hc <= 0.0) yc = y_;
      yc[0] = limit;
      if (hc > 0.0) AppendPiece(t, t + hc, yc, e0, dyn_.Evaluate(yc, u, contact_, around_), u, end);
      y_ = yc;
      t += hc;
      Impact(y_, past_max ? EndStop::kMax : EndStop::kMin, t, split >= kMaxSplits / 4);
      continue;
    }
    if (flyback_ends && split + 1 < kMaxSplits) {
      Stepped end;
      end_flyback(FlybackEnd_s(e0, h, current_end_a, stages, end), end);
      continue;
    }
    const Evaluation e1 = dyn_.Evaluate(y1, u, contact_, around_);
    AppendPiece(t, t_end, y1, e0, e1, u, step);
    y_ = y1;
    Remember(e1, u);
    t = t_end;
  }
  if (t < t_end) throw std::logic_error("Plant::Substep: end-stop handling did not finish the sub-step");
}

}  // namespace plant
