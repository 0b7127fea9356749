# A scenario on the shipped `rig` rig file with one value of its own on top:
# `cosim describe` names each value's source, `cosim run` runs it.
name: rig_file_scenario
controller: model
model:
  gains: {kp_angle: 204.26, kd_angle: 3.70, n_angle: 75.30, kp_pos: -0.03, kd_pos: -0.24, n_pos: 9.48}
plant: {file: ../../../scenarios/rigs/rig.yaml, cart_mass: 800 g}
initial: {theta: 2 deg}
duration: 1 s
