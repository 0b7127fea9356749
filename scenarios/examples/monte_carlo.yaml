# A Monte Carlo: the scenario runs `runs` times, each run with its own seed
# (derived from `seed`: so its own sensor noise) and its own draw of the
# listed parameters; `monte_carlo.expect` checks statistics across the runs
# and names the worst runs, each re-run alone with `cosim run FILE --mc-run N`.
# CI runs it whole and as 4 shards through GNU parallel (tests/app).
name: monte_carlo
description: model controller, 1 N push on the cart, cart mass +-10 %, friction +-20 %
controller: model
model:
  gains: {kp_angle: 204.26, kd_angle: 3.70, n_angle: 75.30, kp_pos: -0.03, kd_pos: -0.24, n_pos: 9.48}
plant: {preset: rig}
initial: {theta: 0 deg}
duration: 4 s
seed: 1
recording: {sample_period: 5 ms}
steps:
  - at: 1 s
    disturb: {force: 1 N, duration: 100 ms, point: cart}
monte_carlo:
  runs: 12
  worst_runs: 3
  parameters:   # any parameter a sweep can vary; normal {mean?, sigma}, uniform [low, high] or {plus_minus}, choice [...]
    - {parameter: plant.cart_mass, uniform: {plus_minus: 10 %}}
    - {parameter: plant.cart_viscous_friction, uniform: {plus_minus: 20 %}}
    - {parameter: plant.cart_coulomb_friction, normal: {sigma: 10 %}}
    - {parameter: "steps[0].disturb.force", choice: [0.8 N, 1 N, 1.2 N]}
  expect:
    - {outcome: completed, rate_at_least: 70 %, confidence: 95 %}
    - {metric: peak_angle, quantile: 0.9, below: 5 deg}
    - {metric: max_cart_travel, quantile: 0.5, below: 30 cm}
expect:
  - {outcome: completed}
