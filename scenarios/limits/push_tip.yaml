# The largest push at the pendulum's tip that the paper firmware recovers
# from on the rig: 100 ms pushes of growing force, one run each, 4 s after
# the release. The firmware runs Table III's angle gains with the position
# loop's kd raised by serial command (as release_damped_position_loop.yaml:
# with Table III's own position gains the cart's swing grows until it falls at
# ~8 s, push or not). The limit is the last force before the first fall.
# Measured: 70 mN recovers (the pendulum swings out to 3.0 deg), 75 mN falls.
name: push_tip_limit
description: paper firmware (damped position loop) on the rig, 100 ms push at the tip, force swept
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
    disturb: {force: 10 mN, duration: 100 ms, point: tip}
sweep:
  parameter: steps[4].disturb.force
  values: [20 mN, 40 mN, 50 mN, 60 mN, 65 mN, 70 mN, 75 mN, 80 mN, 100 mN]
  expect:
    - {name: largest recoverable 100 ms push at the tip, outcome: completed, up_to: [60 mN, 80 mN]}
expect:
  - {serial_seen: "OK gp"}
