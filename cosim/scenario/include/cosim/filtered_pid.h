#pragma once
// Simulink's continuous PID block in parallel form with a derivative filter:
//   C(s) = P + I/s + D N s / (s + N)
// The derivative is D N (e - f) with f the error low-passed at N rad/s
// (f' = N (e - f)); both the integrator and f start from 0, as the block's
// initial conditions do, so a step in e at t = 0 gives a derivative kick of
// D N e(0). No anti-windup (the block's default); the caller saturates.
//
// Two ways to run it:
//  - continuous: the states are part of an ODE (Derivatives), integrated with
//    the plant by the same RK4, exactly as Simulink's fixed-step ode4 does;
//  - sampled every h: Output() at the sample, then Advance(e0, e1, h) updates
//    the states exactly for an error varying linearly from e0 to e1 over h
//    (first-order hold: no discretisation error beyond the FOH assumption).
namespace cosim {

struct PidGains {
  double p = 0.0;
  double i = 0.0;
  double d = 0.0;
  double n = 100.0;  // derivative filter coefficient [rad/s]
};

struct PidState {
  double integral = 0.0;  // integral of e
  double filtered = 0.0;  // f, the low-passed e
};

class FilteredPid {
 public:
  explicit FilteredPid(PidGains gains) : g_(gains) {}

  // Controller output for error e with states s.
  double Output(const PidState& s, double e) const {
    return g_.p * e + g_.i * s.integral + g_.d * g_.n * (e - s.filtered);
  }
  // d/dt of the states for error e.
  PidState Derivatives(const PidState& s, double e) const { return {e, g_.n * (e - s.filtered)}; }
  // Exact update over h for e linear from e0 to e1.
  PidState Advance(const PidState& s, double e0, double e1, double h) const;

  const PidGains& gains() const { return g_; }

 private:
  PidGains g_;
};

}  // namespace cosim
