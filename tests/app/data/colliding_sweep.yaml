# Values that print alike at 4 significant digits (204.26, 204.30) and a value
# listed twice: every run still gets its own files and its own label.
name: colliding_sweep
controller: model
model:
  gains: {kp_angle: 204.26, kd_angle: 3.70, n_angle: 75.30, kp_pos: -0.03, kd_pos: -0.24, n_pos: 9.48}
initial: {theta: 0 deg}
duration: 1 s
sweep:
  parameter: model.gains.kp_angle
  values: [204.26, 204.30, 204.26]
expect:
  - {outcome: completed}
