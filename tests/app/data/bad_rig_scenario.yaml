# Invalid: its rig file has a bad unit; the error names the rig file's line.
name: bad_rig_scenario
controller: model
model:
  gains: {kp_angle: 204.26, kd_angle: 3.70, n_angle: 75.30}
plant: {file: bad_rig.yaml}
duration: 1 s
