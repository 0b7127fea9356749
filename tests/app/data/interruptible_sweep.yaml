# A sweep of long model runs in parallel: a signal must stop every one.
name: interruptible_sweep
controller: model
model:
  gains: {kp_angle: 204.26, kd_angle: 3.70, n_angle: 75.30, kp_pos: -0.03, kd_pos: -0.24, n_pos: 9.48}
  setpoint: 10 cm
initial: {theta: 0 deg}
duration: 600 min
recording: {sample_period: 1 ms, csv: true}
sweep:
  parameter: plant.pole_mass
  values: [30 g, 37.4 g, 50 g]
expect:
  - {outcome: completed}
