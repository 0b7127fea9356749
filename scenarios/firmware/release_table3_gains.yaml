# The paper's experimental firmware with its own gains (Table III, experimental
# column), released by hand as in Section V.B: the hand lifts the pendulum from
# hanging to 10 deg, brings it to 3 deg on the +x side (where the rail has room),
# the firmware arms after 200 ms inside its 5 deg catch window, and the hand
# lets go at t = 2 s. The angle loop balances; the position loop, with kd three
# orders of magnitude too small to damp it, swings the cart about 10 cm with a
# ~9 s period until the cart reaches the firmware's 3 cm travel limit, where the
# firmware refuses to drive further and the pendulum falls (see README.md here).
name: release_table3_gains
description: Table III experimental gains, held at 3 deg then released at 2 s
firmware: ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware.elf
wiring: default
duration: 12 s
seed: 1
plant: {preset: rig}
initial: {theta: 180 deg, cart_position: 0 cm}
steps:
  - at: 0 s
    hold: -10 deg
  - at: 1.75 s
    hold: -3 deg
  - at: 2 s
    release:
