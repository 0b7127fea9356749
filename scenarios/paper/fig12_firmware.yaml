# Fig. 12 with the firmware: the heavy pendulum (0.6 kg, 0.5 m) on the
# fig12_heavy rig (a long rail), the paper's firmware with Table III's
# experimental gains (tuned for the light pendulum), released at 2 s, then
# 1 N at the tip from 6 s to 7 s. The paper's simulation survives it with
# ~160 cm of cart travel (our model controller: 235 cm, fig12_heavy.yaml).
# Claims: the firmware balances the heavy pendulum until the push (its gains,
# tuned for the light one, hold it within 0.31 deg); during the push the
# angle loop drives the motor flat out (ENA duty 1 from 0.15 s into the push)
# and the 12 V gearmotor still cannot accelerate the cart enough, so the angle
# passes the firmware's 30 deg give-up angle and it falls, about 0.4 s into
# the push and 24 cm along the rail. The simulation's ideal actuator gives
# 12 N at any speed; this motor's force falls to nothing at its no-load cart
# speed of 0.53 m/s (800 RPM on the 20-tooth GT2 pulley, drivetrain.h).
name: fig12_firmware
description: firmware, heavy pendulum, 1 N at the tip 6-7 s (Fig. 12 with the firmware)
firmware: ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware.elf
wiring: default
duration: 8 s
seed: 1
plant: {preset: fig12_heavy}
initial: {theta: 180 deg, cart_position: 0 cm}
steps:
  - at: 0 s
    hold: -10 deg
  - at: 1.75 s
    hold: -3 deg
  - at: 2 s
    release:
  - at: 6 s
    disturb: {force: 1 N, duration: 1 s, point: tip}
expect:
  - {name: upright until the push, signal: theta, abs_below: 1 deg, during: [2.5 s, 6 s]}
  - {name: the motor is flat out during the push, signal: duty, above: 0.999, during: [6.15 s, 6.4 s]}
  - {name: falls during the push, metric: time_to_fall, from: 6 s, below: 1 s}
  - {name: no encoder edge lost, no_encoder_loss: true}
  - {name: the fall is the outcome, outcome: fell}
