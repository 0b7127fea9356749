#pragma once
// What the actuator does, as a meter on the rig would show it: the force on
// the cart, the voltage on the motor terminals, the current, and the bridge's
// effective duty; and their integrals, from which the mean over any span is
// exact (the engine records means over each sample period, so a PWM whose
// period divides the sample period cannot alias into the recording).
namespace plant {

struct Actuation {
  double force_n = 0.0;     ///< actuator force on the cart (belt or ideal)
  double terminal_v = 0.0;  ///< voltage the bridge puts on the motor terminals
  double current_a = 0.0;   ///< armature current
  /// (time driving forward - time driving reverse) / time, in [-1, 1]: the
  /// fraction of the supply the bridge puts on the motor on average. Brake and
  /// coast are 0; the ideal force actuator reports 0.
  double duty = 0.0;
};

/// Integrals over time since the plant was built.
struct ActuationIntegral {
  double force_n_s = 0.0;
  double abs_force_n_s = 0.0;
  double terminal_v_s = 0.0;
  double current_a_s = 0.0;
  double duty_s = 0.0;

  ActuationIntegral& operator+=(const ActuationIntegral& o) {
    force_n_s += o.force_n_s;
    abs_force_n_s += o.abs_force_n_s;
    terminal_v_s += o.terminal_v_s;
    current_a_s += o.current_a_s;
    duty_s += o.duty_s;
    return *this;
  }
};

/// The mean of each signal over a span of span_s [s] from the integrals at its ends.
inline Actuation MeanOver(const ActuationIntegral& begin, const ActuationIntegral& end, double span_s,
                          double& abs_force_mean_n) {
  const double inv = 1.0 / span_s;
  abs_force_mean_n = (end.abs_force_n_s - begin.abs_force_n_s) * inv;
  return {(end.force_n_s - begin.force_n_s) * inv, (end.terminal_v_s - begin.terminal_v_s) * inv,
          (end.current_a_s - begin.current_a_s) * inv, (end.duty_s - begin.duty_s) * inv};
}

}  // namespace plant
