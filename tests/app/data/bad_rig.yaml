# Invalid: a rig file whose pulley radius is a time.
rig: bad_rig
plant:
  cart_mass: 0.5672 kg
  pole_mass: 0.0374 kg
  pole_length: 0.38 m
  pivot_to_com: 0.19 m
  pole_inertia: 0.00045017 kg m^2
  cart_viscous_friction: 0.5 N s/m
  cart_coulomb_friction: 0.4 N
  pivot_viscous_friction: 2e-05 N m s/rad
  pivot_coulomb_friction: 0.0002 N m
  track_min: -5 cm
  track_max: 45 cm
  track_restitution: 0
  supply_voltage: 12 V
  bridge_drop_knee: 1 V
  bridge_drop_knee_current: 50 mA
  bridge_drop_resistance: 1 ohm
  bridge_diode_forward: 1 V
  pulley_radius: 6.37 ms
  gear_ratio: 10
  gear_efficiency: 0.725
  motor_resistance: 6.67 ohm
  motor_inductance: 2 mH
  motor_torque_constant: 13.53 mN m/A
  motor_viscous_friction: 1.6e-6 N m s/rad
  rotor_inertia: 5e-7 kg m^2
  sonar_position: -12 cm
  cart_face_offset: 5 cm
  hand_frequency: 20 Hz
  hand_damping: 1
