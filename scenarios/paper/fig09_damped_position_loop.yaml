# Fig. 9 with the position loop damped: as fig09_cart_7_to_10cm.yaml, but the
# position PID's derivative gain is raised from Table III's 0.000357 to 0.3
# pulses s/cm over the firmware's serial command interface (`gp`; the
# firmware image is unchanged). That makes the outer loop's damping ratio
# about 0.5 instead of 0.0007, and the cart settles at the 10 cm setpoint:
# the steady state the paper's short window could not show.
name: fig09_damped_position_loop
description: firmware, cart 7 cm -> 10 cm with position kd 0.3 pulses s/cm set over serial
firmware: ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware.elf
wiring: default
duration: 20 s
seed: 1
plant: {preset: rig}
initial: {theta: 180 deg, cart_position: 0 cm}
steps:
  - at: 0 s
    hold: -10 deg
  - at: 0.5 s
    serial_write: "gp 0.1945 0 0.3\n"
  - at: 0.6 s
    serial_write: "sp 10\n"
  - at: 1.75 s
    hold: -3 deg
  - at: 2 s
    release:
expect:
  - {name: gains acknowledged, serial_seen: "^OK gp"}
  - {name: setpoint acknowledged, serial_seen: "^OK sp"}
  - {name: the cart settles at 10 cm from the sonar, metric: steady_state_error, from: 2 s, reference: 3 cm, below: 0.5 cm}
  - {name: upright after the catch, signal: theta, abs_below: 3 deg, during: [2.5 s, 20 s]}
  - {name: no encoder edge lost, no_encoder_loss: true}
  - {name: stays up, outcome: completed}
