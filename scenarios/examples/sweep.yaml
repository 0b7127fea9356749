# A sweep: the scenario runs once per value, in parallel; each run has its
# own CSV (<name>-<index>-<parameter>=<value>.csv) and is checked against `expect:`;
# `sweep.expect` checks trends across the runs; --plot overlays them.
name: sweep
description: pendulum mass swept, 1 N push on the cart
controller: model
model:
  gains: {kp_angle: 204.26, kd_angle: 3.70, n_angle: 75.30, kp_pos: -0.03, kd_pos: -0.24, n_pos: 9.48}
initial: {theta: 0 deg}
duration: 20 s
steps:
  - at: 1 s
    disturb: {force: 1 N, duration: 100 ms, point: cart}
sweep:
  parameter: plant.pole_mass
  values: [30 g, 37.4 g, 50 g]
  expect:
    - {metric: peak_angle, trend: decreasing}
expect:
  - {outcome: completed}
