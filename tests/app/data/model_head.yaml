# The head of a scenario; a test appends a runaway `expect:` list to it.
name: model_head
controller: model
model:
  gains: {kp_angle: 204.26, kd_angle: 3.70, n_angle: 75.30, kp_pos: -0.03, kd_pos: -0.24, n_pos: 9.48}
duration: 1 s
