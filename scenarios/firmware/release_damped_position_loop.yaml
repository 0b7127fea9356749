# As release_table3_gains.yaml, but the position PID's derivative gain is set
# to 0.3 pulses s/cm over the firmware's own serial command interface before
# the release (the firmware is unchanged). That damps the outer loop
# (zeta ~ 0.5 instead of ~0.0007), and the pendulum stays up for 30 s with the
# cart settling at the 10 cm setpoint.
name: release_damped_position_loop
description: Table III angle gains, position kd raised to 0.3 pulses s/cm by serial command
firmware: ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware.elf
wiring: default
duration: 32 s
seed: 1
plant: {preset: rig}
initial: {theta: 180 deg, cart_position: 0 cm}
steps:
  - at: 0 s
    hold: -10 deg
  - at: 0.5 s
    serial_write: "gp 0.1945 0 0.3\n"
  - at: 1.75 s
    hold: -3 deg
  - at: 2 s
    release:
expect:
  - {serial_seen: "OK gp"}
  - {signal: theta, abs_below: 5 deg, during: [2.5 s, 32 s]}
  - {no_encoder_loss: true}
  - {outcome: completed}
