# A scenario on a rig file (README, "Your rig: rig files and `cosim describe`"):
# the shipped `rig` file, with a heavier cart of this scenario's own on top.
# `cosim describe scenarios/examples/own_rig.yaml` lists each value's source.
name: own_rig
description: the model controller steps a 700 g cart on the rig file's rig
controller: model
model:
  gains: {kp_angle: 204.26, kd_angle: 3.70, n_angle: 75.30, kp_pos: -0.03, kd_pos: -0.24, n_pos: 9.48}
  setpoint: 10 cm
plant: {file: ../rigs/rig.yaml, cart_mass: 700 g}
initial: {theta: 0 deg}
duration: 10 s
expect:
  - {name: stays up, signal: theta, abs_below: 10 deg}
  - {name: stays clear of the stops, metric: max_cart_travel, below: 40 cm}
  - {outcome: completed}
