# Fig. 8 of the paper (experiment): the firmware with Table III's
# experimental gains on the rig (Table I plant with friction, geared DC motor
# through the L298N, HC-SR04, 600 ppr encoder). "The pendulum was manually
# positioned near the upright equilibrium and subsequently released. During
# this initialization phase, the system was subjected to small external
# disturbances (approximately 1 N)." Then "a small peak value (approximately
# 8 deg) ... immediately after the pendulum was released, followed by
# convergence toward the upright position".
#
# Here the hand lifts the pendulum from hanging, holds it 3 deg off upright
# (the firmware arms inside its 5 deg catch window), pokes the cart with
# ~1 N while holding, and lets go at 2 s. Claims: the angle peak after
# release is small (below 10 deg, the bound the paper's operator kept to in
# Section V.B) and the angle then stays within 1 deg of upright; every
# encoder edge is counted.
#
# The window ends at 7 s, like the paper's figure a short segment: with
# Table III's position gains the outer loop is undamped (zeta 0.0007, period
# 8.9 s), so the cart swings about the 10 cm setpoint and reaches the
# firmware's 3 cm travel limit at 7.3 s, after which the firmware stops
# driving and the pendulum falls (8.2 s). The paper's operator kept the cart
# in range by hand; scenarios/firmware/README.md has the analysis and the
# runs past 7 s, and tests/balance checks them.
name: fig08_release
description: firmware, held near upright with ~1 N pokes, released at 2 s (Fig. 8)
firmware: ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware.elf
wiring: default
duration: 7 s
seed: 1
plant: {preset: rig}
initial: {theta: 180 deg, cart_position: 0 cm}
recording: {sample_period: 1 ms}
steps:
  - at: 0 s
    hold: -10 deg
  - at: 1.2 s
    disturb: {force: 1 N, duration: 50 ms, point: cart}
  - at: 1.5 s
    disturb: {force: -1 N, duration: 50 ms, point: cart}
  - at: 1.75 s
    hold: -3 deg
  - at: 2 s
    release:
expect:
  - {name: small angle peak after release (paper ~8 deg), metric: peak_angle, from: 2 s, below: 10 deg}
  - {name: near upright after the transient, signal: theta, abs_below: 1 deg, during: [2.5 s, 7 s]}
  - {name: no encoder edge lost, no_encoder_loss: true}
  - {name: no watchdog reset, no_watchdog_reset: true}
  - {name: stays up, outcome: completed}
