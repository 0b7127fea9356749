# Sensitivity check: encoder A and B swapped at the Mega (pins 3 and 2). The
# firmware reads the angle mirrored, catches the pendulum at what it thinks is
# +3 deg, pushes the wrong way and the pendulum falls.
name: swapped_encoder_wires
firmware: ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware.elf
duration: 5 s
plant: {preset: rig}
wiring: {encoder_a: 3, encoder_b: 2, motor_ena: 5, motor_in1: 22, motor_in2: 23, sonar_trig: 24, sonar_echo: 25}
initial: {theta: 180 deg}
steps:
  - at: 0 s
    hold: -10 deg
  - at: 1.75 s
    hold: -3 deg
  - at: 2 s
    release:
