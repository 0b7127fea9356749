# The largest push at the pendulum's cart that the paper firmware recovers
# from on the rig: 100 ms pushes of growing force, one run each, 4 s after
# the release. The firmware runs Table III's angle gains with the position
# loop's kd raised by serial command (as release_damped_position_loop.yaml:
# with Table III's own position gains the cart's swing grows until it falls at
# ~8 s, push or not). The limit is the last force before the first fall.
# Measured: 55 N recovers, 60 N falls.
name: push_cart_limit
description: paper firmware (damped position loop) on the rig, 100 ms push at the cart, force swept
firmware: ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware.elf
wiring: default
duration: 14 s
seed: 1
plant: {preset: rig}
initial: {theta: 180 deg, cart_position: 0 cm}
steps:
  - at: 0 s
    hold: -10 deg
  - at: 0.5 s
    serial_write: "gp 0.1945 0 0.3\n"
  - at: 1.75 s
    hold: -3 deg
  - at: 2 s
    release:
  - at: 6 s
    disturb: {force: 10 mN, duration: 100 ms, point: cart}
sweep:
  parameter: steps[4].disturb.force
  values: [10 N, 30 N, 50 N, 55 N, 60 N, 65 N, 70 N, 100 N]
  expect:
    - {name: largest recoverable 100 ms push at the cart, outcome: completed, up_to: [50 N, 70 N]}
expect:
  - {serial_seen: "OK gp"}
