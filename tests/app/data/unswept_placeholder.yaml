# A `${value}` in a serial_write step that no sweep fills: invalid input.
name: unswept_placeholder
firmware: ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware.elf
wiring: default
duration: 1 s
steps:
  - {at: 0.5 s, serial_write: "gp ${value} 0 0\n"}
