# A sweep over firmware files: the paper build, a build with the same angle kp
# written out (PENDULUM_ANGLE_KP=30.0f: the same program) and one with it 10 %
# lower (27.0f; firmware/pendulum/CMakeLists.txt). The first two runs must
# agree, the third must not (check_sweep_runs.cmake).
name: firmware_build_sweep
firmware: ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware.elf
wiring: default
duration: 4 s
seed: 1
plant: {preset: rig}
initial: {theta: 180 deg, cart_position: 0 cm}
steps:
  - {at: 0 s, hold: -10 deg}
  - {at: 1.75 s, hold: -3 deg}
  - {at: 2 s, release: }
sweep:
  parameter: firmware
  values:
    - ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware.elf
    - ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware_same_kp.elf
    - ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware_kp27.elf
expect:
  - {outcome: completed}
