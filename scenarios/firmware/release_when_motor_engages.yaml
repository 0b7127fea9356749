# A hand that lets go when it feels the motor pull, as a person does: the
# pendulum is held 3 deg off upright until the firmware has armed and drives
# the bridge (IN1 high: towards +x, the side the pendulum leans to), then
# released. Pin conditions are checked every sample period (1 ms).
name: release_when_motor_engages
description: release on the firmware's first drive (IN1 high), Table III gains
firmware: ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware.elf
wiring: default
duration: 6 s
seed: 1
plant: {preset: rig}
initial: {theta: 180 deg, cart_position: 0 cm}
steps:
  - at: 0 s
    hold: -10 deg
  - at: 1.75 s
    hold: -3 deg
  - after: 0 s
    wait_until: {pin: 22, level: high, timeout: 1 s}
  - after: 0 s
    release:
expect:
  - {name: the firmware caught it, serial_seen: "caught angle_pulses=-20"}
  - {name: upright after the release, signal: theta, abs_below: 1 deg, during: [2.5 s, 6 s]}
  - {name: stays up, outcome: completed}
