# An hour of the model controller balancing, sampled every 100 us (36 million
# samples, 9.8 GB as the engine's rows): the verdict reads the samples as they
# are made, so `cosim run` must finish within a 1 GB address space
# (cli.long_run_in_bounded_memory). No CSV: it would be ~9 GB on disk.
name: long_model_run
controller: model
model:
  gains: {kp_angle: 204.26, kd_angle: 3.70, n_angle: 75.30, kp_pos: -0.03, kd_pos: -0.24, n_pos: 9.48}
  setpoint: 10 cm
  integration_step: 100 us
initial: {theta: 0 deg}
duration: 60 min
recording: {sample_period: 100 us, csv: false}
expect:
  - {name: stays up, outcome: completed}
  - {name: angle within 10 deg, signal: theta, abs_below: 10 deg}
  - {name: overshoot of the 10 cm step, metric: overshoot, during: [0 s, 20 s], below: 15 %}
  - {name: settles over the hour, metric: steady_state_error, below: 1 mm}
