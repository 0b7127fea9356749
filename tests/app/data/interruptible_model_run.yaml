# A model run long enough to be interrupted (cli.*interrupt*): a SIGINT or
# SIGTERM must end it at the next simulated ms with complete files.
name: interruptible_model_run
controller: model
model:
  gains: {kp_angle: 204.26, kd_angle: 3.70, n_angle: 75.30, kp_pos: -0.03, kd_pos: -0.24, n_pos: 9.48}
  setpoint: 10 cm
initial: {theta: 0 deg}
duration: 600 min
recording: {sample_period: 100 us, csv: true}
expect:
  - {name: stays up, outcome: completed}
