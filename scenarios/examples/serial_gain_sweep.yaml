# A sweep over a gain the firmware takes over UART, not over a rebuild: the
# paper firmware's position PID derivative gain, sent as `gp <kp> <ki> <kd>`
# (firmware/pendulum/README.md) while the pendulum is held. Each run sends the
# step's text with `${value}` replaced by one value's text, verbatim; the
# firmware image is the same in every run. Runs are named by the value:
# serial_gain_sweep-2-serial_write=0.1.csv, ... Values that are plain
# numbers can have trends: more damping, less cart travel.
name: serial_gain_sweep
description: firmware, position kd 0.05 to 0.3 pulses s/cm set over serial, cart 7 cm -> 10 cm
firmware: ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware.elf
wiring: default
duration: 8 s
seed: 1
plant: {preset: rig}
initial: {theta: 180 deg, cart_position: 0 cm}
steps:
  - {at: 0 s, hold: -10 deg}
  - {at: 0.5 s, serial_write: "gp 0.1945 0 ${value}\n"}   # steps[1]: the template
  - {at: 0.6 s, serial_write: "sp 10\n"}
  - {at: 1.75 s, hold: -3 deg}
  - {at: 2 s, release: }
sweep:
  parameter: steps[1].serial_write
  values: ["0.05", "0.1", "0.3"]
  expect:
    - {metric: max_cart_travel, trend: decreasing}
expect:
  - {name: gains acknowledged, serial_seen: "^OK gp"}
  - {name: stays up, outcome: completed}
