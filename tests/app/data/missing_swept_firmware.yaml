# A firmware sweep naming a file that is not there: invalid input, naming it.
name: missing_swept_firmware
firmware: ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware.elf
wiring: default
duration: 1 s
sweep:
  parameter: firmware
  values:
    - ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware.elf
    - no_such_build.elf
