# Fig. 11 with the firmware: the light pendulum (Table I, rig friction), the
# paper's firmware with Table III's experimental gains, released at 2 s, then
# 1 N at the pendulum's tip from 6 s to 7 s (the paper's disturbance). The
# paper's simulation does not reject it, nor does our model controller
# (fig11_light_disturbance.yaml falls at 6.15 s). Claim: the firmware does not
# either — the push's 0.38 N m about the pivot is five times the pendulum's
# largest gravity torque, and the cart would have to accelerate at ~27 m/s^2
# for the whole second to hold it — the pendulum falls during the push, and
# it stood until the push came.
name: fig11_firmware
description: firmware, light pendulum, 1 N at the tip 6-7 s (Fig. 11 with the firmware)
firmware: ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware.elf
wiring: default
duration: 8 s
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
  - at: 6 s
    disturb: {force: 1 N, duration: 1 s, point: tip}
expect:
  - {name: upright until the push, signal: theta, abs_below: 1 deg, during: [2.5 s, 6 s]}
  - {name: falls during the push, metric: time_to_fall, from: 6 s, below: 1 s}
  - {name: no encoder edge lost, no_encoder_loss: true}
  - {name: the fall is the outcome, outcome: fell}
