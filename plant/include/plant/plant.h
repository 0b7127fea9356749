#pragma once
// The plant the lockstep engine advances, a plan of one or more quanta per call
// (rewound when a firmware edge cuts the plan short).
//
//   plant::Plant p(plant::Table1());
//   p.Advance(10e-6, plant::AverageBridge{0.5, true, false});
//   p.last_step().StateAt(3.1e-6);        // any instant inside the step
//   for (auto& hit : p.end_stop_events()) ...
//
// Advance() allocates nothing and throws only on misuse (dt_s <= 0, a pin
// sequence outside the step, more than StepTrace::kMaxPieces sub-steps).
#include <array>
#include <cstddef>
#include <optional>
#include <span>

#include "plant/actuation.h"
#include "plant/actuator_input.h"
#include "plant/dynamics.h"
#include "plant/plant_params.h"
#include "plant/state.h"
#include "plant/step_trace.h"
#include "plant/track.h"

namespace plant {

/// The plant at one instant, as a meter would read it.
struct Observation {
  State state;
  Actuation actuation;
  ActuationIntegral integral;  ///< since the plant was built
};

class Plant {
 public:
  static constexpr std::size_t kMaxEventsPerStep = 8;

  /// Throws std::invalid_argument for bad parameters (see Validate).
  explicit Plant(const PlantParams& params, const State& initial = HangingAtRest());

  /// Integrates dt_s [s] ahead with the input held; keeps the step in last_step().
  void Advance(double dt_s, const ActuatorInput& input);
  /// Like Advance, but the step goes on: last_step() gets dt_s [s] more, with
  /// this input, and keeps its earlier pieces and end-stop events.
  void Continue(double dt_s, const ActuatorInput& input);
  /// Takes the plant back to t_s [s] since the last step's start, exactly: the
  /// piece holding t_s is integrated again from its start to t_s with the input
  /// and stop contact it had. The step then ends at t_s; events after it are gone.
  /// Lets a caller plan ahead on a guessed input and cut the plan where the
  /// guess turned out wrong. Throws std::out_of_range outside the step.
  void RewindTo(double t_s);

  State state() const { return FromVector(y_); }
  const StateVector& state_vector() const { return y_; }
  /// Replaces the state (scenario set-up); the last step becomes empty at it.
  void SetState(const State& s);

  /// The last step; last_step().StateAt(t_s) interpolates inside it.
  const StepTrace& last_step() const { return trace_; }
  State StateAt(double t_s) const { return trace_.StateAt(t_s); }
  /// The plant at t_s [s] since the last step's start. The piece holding t_s
  /// is integrated again from its start to t_s (as RewindTo does, but nothing
  /// changes): exact to the integrator's order also where the current moves
  /// fast inside a long sub-step, which the Hermite of StateAt is not. At a
  /// knot, the actuation of the piece that ends there (the drive just before).
  /// Throws std::out_of_range more than 1 ns outside the step.
  Observation ObserveAt(double t_s) const;
  /// The lowest and highest actuator force of the pieces of the last step
  /// that end in (t0_s, t1_s], at their knots and RK4 stages (lo/hi are
  /// widened, left alone where there is none).
  void ForceRangeOfPieces(double t0_s, double t1_s, double& lo_n, double& hi_n) const;
  /// f(t0_s, t1_s, duty) for each piece of the last step, clipped to
  /// [from_s, to_s], in time order: the effective duty it was driven with.
  template <class F>
  void ForEachDuty(double from_s, double to_s, F&& f) const {
    for (std::size_t i = 0; i < trace_.size(); ++i) {
      const double a = trace_[i].t0_s > from_s ? trace_[i].t0_s : from_s;
      const double b = trace_[i].t1_s < to_s ? trace_[i].t1_s : to_s;
      if (b > a) f(a, b, EffectiveDuty(piece_starts_[i].drive));
    }
  }
  /// The actuation integrals at the end of the last step.
  const ActuationIntegral& integral() const { return integral_; }
  /// End-stop hits during the last step, in time order.
  std::span<const EndStopEvent> end_stop_events() const { return {events_.data(), event_count_}; }
  /// The stop the cart rests against, if any.
  std::optional<EndStop> contact() const;

  void SetDisturbance(const Disturbance& d);
  const Disturbance& disturbance() const { return around_.disturbance; }
  /// The hand takes the pendulum and holds it at theta_rad (see HandParams).
  void Grab(double theta_rad);
  void Release();
  bool holding() const { return around_.hand.holding; }
  /// The forces and the hand together, as a runner's steps have them.
  void SetSurroundings(const Surroundings& around);
  /// New parameters from now on (a `set` step). Everything else stays: the
  /// state, the stop contact, the integrals, the hand and the disturbance.
  /// The last step ends here: the next Advance starts a new one. Throws
  /// std::invalid_argument for bad parameters, leaving the plant as it was.
  void SetParams(const PlantParams& params);

  /// Force the actuator (belt or ideal) put on the cart at the end of the last step [N].
  double actuator_force_n() const { return actuator_force_n_; }
  /// Integration sub-step in use [s] and whether the current is quasi-static.
  double substep_s() const { return dyn_.substep_s(); }
  bool quasi_static_current() const { return dyn_.quasi_static(); }
  const PlantParams& params() const { return dyn_.params(); }

 private:
  // One RK4 step: the state, and the actuation's integrals over it.
  struct Stepped {
    StateVector y;
    ActuationIntegral integral;
    double force_lo_n = 0.0, force_hi_n = 0.0;  // over the stages (and refined points)
  };
  void Integrate(double t0_s, double t1_s, const Drive& u);
  void Substep(double t0_s, double h_s, const Drive& u);
  // refine: the force's integrals exact also across the drivetrain's turn (RefineForce).
  Stepped Rk4(const StateVector& y, const Evaluation& e0, double h_s, const Drive& u, Contact contact,
              bool refine = true) const;
  static bool DrivetrainTurns(const Evaluation& e1, const Evaluation& e2, const Evaluation& e3, const Evaluation& e4);
  void RefineForce(const StateVector& y, const Evaluation& e0, double h_s, const Drive& u, Contact contact,
                   Stepped& step) const;
  // The drive the RK4 stages use from y: a freewheel keeps its clamp's polarity.
  Drive StagesFor(const Drive& u, const StateVector& y) const;
  // The step length in (0, h_s) at which a freewheel current from y_ reaches
  // zero, given the RK4 step over h_s that took it to current_end_a; y_end is
  // the RK4 state there.
  double FlybackEnd_s(const Evaluation& e0, double h_s, double current_end_a, const Drive& stages, Stepped& end) const;
  // The same without that step: Newton from the crossing the start state
  // predicts; none if it is not inside (0, h_s) or does not settle.
  std::optional<double> PredictedFlybackEnd_s(const Evaluation& e0, double h_s, const Drive& stages,
                                              Stepped& end) const;
  void AfterStep(StateVector& y, const StateVector& y_before, const Drive& u, Contact contact) const;
  void Impact(StateVector& y, EndStop stop, double t_s, bool force_inelastic);
  const Evaluation& EvaluateHere(const Drive& u);
  // e is dy/dt at y_ under u and the present contact.
  void Remember(const Evaluation& e, const Drive& u);
  void UpdateContact(const Drive& u);
  void Invalidate() { cache_valid_ = false; }
  // The last step is over: the next piece starts a new one at y_.
  void CloseStep();

  // The model: replaced whole by SetParams, never changed.
  Dynamics dyn_;
  // The run's data, from here down: what SetParams keeps.
  Surroundings around_;
  StateVector y_;
  Contact contact_ = Contact::kNone;
  StepTrace trace_;
  // The input and contact each piece of trace_ was integrated with
  // (RewindTo, ObserveAt), the integrals at its ends and the actuation at its end.
  struct PieceStart {
    Drive drive;
    Contact contact = Contact::kNone;
    ActuationIntegral integral_at_start;
    ActuationIntegral integral_at_end;
    Actuation at_end;
    double force_lo_n = 0.0, force_hi_n = 0.0;  // its stages' and ends' forces
  };
  std::array<PieceStart, StepTrace::kMaxPieces> piece_starts_{};
  // e0 and e1 are the evaluations at the piece's ends under u.
  void AppendPiece(double t0_s, double t1_s, const StateVector& y1, const Evaluation& e0, const Evaluation& e1,
                   const Drive& u, const Stepped& step);
  Actuation ActuationOf(const Evaluation& e, const Drive& u) const;
  // The step's start: the actuation there under the drive before it.
  Actuation start_actuation_;
  ActuationIntegral start_integral_;
  ActuationIntegral integral_;
  std::array<EndStopEvent, kMaxEventsPerStep> events_{};
  std::size_t event_count_ = 0;
  double actuator_force_n_ = 0.0;
  // dy/dt at y_ for cached_drive_: the next sub-step's first RK4 stage when the input holds.
  bool cache_valid_ = false;
  Drive cached_drive_;
  Contact cached_contact_ = Contact::kNone;
  Evaluation cached_eval_{};
};

}  // namespace plant
