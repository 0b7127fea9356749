# The lqr_cart firmware's own rig: a heavier cart (0.85 kg), a larger pulley (9 mm),
# a shorter gearbox (6.3:1), a 1024-line encoder counting from 0, a shorter track and
# the sonar further back than any preset (scenarios/rigs/). Written with
# `cosim describe SCENARIO --as-rig-file lqr_cart` from the overrides it replaced.
rig: "lqr_cart"
description: "the lqr_cart firmware's rig: unlike every preset"
plant:  # cart, pole, friction, track, bridge, motor, gearbox, pulley, sonar mount, hand (every one required)
  cart_mass: 0.85 kg
  pole_mass: 0.0374 kg
  pole_length: 0.38 m
  pivot_to_com: 0.19 m
  pole_inertia: 0.00045017 kg m^2
  gravity: 9.81 m/s^2
  cart_viscous_friction: 0.5 N s/m
  cart_coulomb_friction: 0.4 N
  pivot_viscous_friction: 2e-05 N m s/rad
  pivot_coulomb_friction: 0.0002 N m
  cart_coulomb_speed: 0.001 m/s
  pivot_coulomb_rate: 0.01 rad/s
  track_min: -0.25 m
  track_max: 0.25 m
  track_restitution: 0
  track_rest_speed: 0.001 m/s
  supply_voltage: 12 V
  bridge_drop_knee: 1 V
  bridge_drop_knee_current: 0.05 A
  bridge_drop_resistance: 1 ohm
  bridge_diode_forward: 1 V
  pulley_radius: 0.009000000000000001 m
  gear_ratio: 6.3
  gear_efficiency: 0.7249058728547374
  motor_resistance: 6.666666666666666 ohm
  motor_inductance: 0.002 H
  motor_torque_constant: 0.013528170162811106 N m/A
  motor_viscous_friction: 1.6148063642997588e-06 N m s/rad
  rotor_inertia: 5e-07 kg m^2
  ideal_force_limit: 12 N
  sonar_position: -0.2 m
  cart_face_offset: 0.05 m
  hand_frequency: 20 Hz
  hand_damping: 1
encoder:  # optional: the pivot encoder
  ppr: 1024
  jitter: 5e-07 s
  phase_error: 0 rad
  power_on_count: 0
sonar:  # optional: the HC-SR04 module
  temperature: 20 degC
  jitter: 1.9999999999999998e-05 s
  outlier_probability: 0
  dropout_probability: 0.02
  echo_cycle: 0.06 s
  lockout: 0 s
