# A rig file (README.md, "Rig files"): every number in SI, written to round-trip.
rig: "table1"
description: "Table I of the paper, frictionless like its simulation"
plant:  # cart, pole, friction, track, bridge, motor, gearbox, pulley, sonar mount, hand (every one required)
  cart_mass: 0.5672 kg
  pole_mass: 0.0374 kg
  pole_length: 0.38 m
  pivot_to_com: 0.19 m
  pole_inertia: 0.00045017 kg m^2
  gravity: 9.81 m/s^2
  cart_viscous_friction: 0 N s/m
  cart_coulomb_friction: 0 N
  pivot_viscous_friction: 0 N m s/rad
  pivot_coulomb_friction: 0 N m
  cart_coulomb_speed: 0.001 m/s
  pivot_coulomb_rate: 0.01 rad/s
  track_min: -0.05 m
  track_max: 0.45 m
  track_restitution: 0
  track_rest_speed: 0.001 m/s
  supply_voltage: 12 V
  bridge_drop_knee: 1 V
  bridge_drop_knee_current: 0.05 A
  bridge_drop_resistance: 1 ohm
  bridge_diode_forward: 1 V
  pulley_radius: 0.006366197723675814 m
  gear_ratio: 10
  gear_efficiency: 0.7249058728547374
  motor_resistance: 6.666666666666666 ohm
  motor_inductance: 0.002 H
  motor_torque_constant: 0.013528170162811106 N m/A
  motor_viscous_friction: 1.6148063642997588e-06 N m s/rad
  rotor_inertia: 5e-07 kg m^2
  ideal_force_limit: 12 N
  sonar_position: -0.12 m
  cart_face_offset: 0.05 m
  hand_frequency: 20 Hz
  hand_damping: 1
encoder:  # optional: the pivot encoder
  ppr: 600
  jitter: 0 s
  phase_error: 0 rad
  power_on_count: -1200
sonar:  # optional: the HC-SR04 module
  temperature: 20 degC
  jitter: 0 s
  outlier_probability: 0
  dropout_probability: 0
  echo_cycle: 0.06 s
  lockout: 0 s
