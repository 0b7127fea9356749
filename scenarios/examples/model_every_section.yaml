# Every section of a model-in-the-loop scenario (`controller: model`: the
# paper's Simulink controller in C++ instead of firmware; exact sensors,
# ideal force actuator) and the steps and expectations such a run can use.
# A reference for writing scenarios (README, "How to write a scenario").
name: model_every_section
description: the model controller stepping the cart, pushed, retuned mid-run
controller: model
model:
  layout: parallel          # parallel: F = sat(C_angle + C_pos); series: C_pos feeds the angle setpoint
  inner: pid                # pid, or lqr (then an `lqr:` section)
  gains: {kp_angle: 204.26, ki_angle: 0, kd_angle: 3.70, n_angle: 75.30, kp_pos: -0.03, ki_pos: 0, kd_pos: -0.24, n_pos: 9.48}
  force_limit: 12 N
  sample_time: 0 s          # 0: continuous (every integration step); else sampled and held
  setpoint: 0 cm            # cart reference from t = 0 (a `set` step moves it)
  position_unit: cm         # units the PIDs see their inputs in
  angle_unit: rad
  integration_step: 0.2 ms  # fixed-step RK4
plant:
  preset: table1
  pole_mass: 37.4 g
initial: {theta: 0 deg, cart_position: 0 cm}
duration: 20 s
seed: 1
recording: {sample_period: 2 ms, csv: true}
steps:
  - at: 0 s
    hold: 0 deg             # a hand holds the pendulum upright (the controller acts meanwhile)
  - at: 0.5 s
    release:
  - at: 1 s
    set: {parameter: model.setpoint, value: 5 cm}
  - after: 0 s              # relative to the end of the previous step
    wait_until: {signal: cart_position, above: 2.5 cm, timeout: 5 s}
  - at: 8 s
    disturb: {force: 0.2 N, duration: 200 ms, point: com}   # cart, tip or com
  - at: 12 s
    set: {parameter: model.setpoint, value: 0 cm}
  - at: 12 s
    set: {parameter: model.gains.kd_pos, value: -0.3}
expect:
  - {name: stays up, outcome: completed}
  - {name: angle within 12 deg, signal: theta, abs_below: 12 deg, during: [0.5 s, 20 s]}
  - {name: overshoot of the 5 cm step, metric: overshoot, during: [1 s, 8 s], reference: 5 cm, below: 15 %}
  - {name: upright again after the push, signal: theta, abs_below: 1 deg, during: [11 s, 11.9 s]}
  - {name: force within the limit, metric: peak_force, at_most: 12 N}
  # The cart passes the far track end (0.45 m) at 8.49 s, after the push at 8 s: the window ends before it.
  - {name: off the track ends before the push, max_end_stop_hits: 0, during: [0 s, 8 s]}   # crossings of track_min/track_max
  - {name: cart near the start at the end, signal: cart_position, abs_below: 50 cm, at_end: true}
