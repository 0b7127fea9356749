# A seed sweep of the model controller (cheap runs; its sensors are exact, so
# the seeds change nothing): sharded and merged it must report what it
# reports whole, the seeds shown in both.
name: model_seed_sweep
controller: model
model:
  gains: {kp_angle: 204.26, kd_angle: 3.70, n_angle: 75.30, kp_pos: -0.03, kd_pos: -0.24, n_pos: 9.48}
initial: {theta: 0 deg}
duration: 2 s
steps:
  - {at: 0.5 s, disturb: {force: 1 N, duration: 100 ms, point: cart}}
sweep: {parameter: seed, values: [7, 8, 9]}
expect:
  - {outcome: completed}
