# Sensitivity check: the L298N's ENA wire goes to pin 6, which the firmware
# never drives, instead of pin 5: the bridge never conducts, the firmware
# catches the pendulum but cannot move the cart, and the pendulum falls.
name: ena_disconnected
firmware: ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware.elf
duration: 5 s
plant: {preset: rig}
wiring: {encoder_a: 2, encoder_b: 3, motor_ena: 6, motor_in1: 22, motor_in2: 23, sonar_trig: 24, sonar_echo: 25}
initial: {theta: 180 deg}
steps:
  - at: 0 s
    hold: -10 deg
  - at: 1.75 s
    hold: -3 deg
  - at: 2 s
    release:
