# The pendulum firmware for an hour, with a VCD and a serial log: a SIGINT or
# SIGTERM must end the engine at its next yield with every file complete.
name: interruptible_firmware_run
firmware: ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware.elf
wiring: default
duration: 60 min
plant: {preset: rig}
initial: {theta: 180 deg}
recording: {vcd: true}
expect:
  - {outcome: completed}
