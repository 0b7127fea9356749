# The paper firmware caught by hand and released at 2 s, for comparing two
# builds of it (tests/compare/CMakeLists.txt): Table III's gains against a
# build with the angle kp 10 % lower (PENDULUM_ANGLE_KP=27.0f).
name: gain_compare
description: firmware held near upright, released at 2 s; two builds compared
firmware: ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware.elf
wiring: default
duration: 4 s
seed: 1
plant: {preset: rig}
initial: {theta: 180 deg, cart_position: 0 cm}
recording: {sample_period: 1 ms}
steps:
  - {at: 0 s, hold: -10 deg}
  - {at: 1.75 s, hold: -3 deg}
  - {at: 2 s, release: }
expect:
  - {name: stays up, outcome: completed}
compare:
  signals: {theta_deg: 0.25 deg, cart_position_m: 2 mm}
  metrics: 1 %
  serial: exact
