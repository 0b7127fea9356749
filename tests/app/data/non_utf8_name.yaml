# A name that is not UTF-8 (Latin-1 e-acute): the JSON and JUnit reports could not hold it.
name: café
controller: model
model:
  gains: {kp_angle: 204.26, kd_angle: 3.70, n_angle: 75.30, kp_pos: -0.03, kd_pos: -0.24, n_pos: 9.48}
duration: 1 s
