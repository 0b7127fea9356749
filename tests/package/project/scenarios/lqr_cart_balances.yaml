# The lqr_cart firmware (firmware/lqr_cart, this project's own) on its own
# rig: a heavier cart, a larger pulley, a shorter gearbox, a finer encoder and
# the sonar further back than any preset. The hand lifts the pendulum from
# hanging, holds it 1 deg off upright while the firmware arms, lets go, and a
# light push at the tip tests the catch (0.05 N for 100 ms; 0.1 N already
# runs this cart into a stop).
name: lqr_cart_balances
description: an independent LQR firmware balancing a rig unlike the presets
firmware: ${COSIM_FIRMWARE_DIR}/lqr_cart.elf
wiring:
  encoder_a: 19
  encoder_b: 18
  motor_ena: 8
  motor_in1: 11
  motor_in2: 12
  sonar_trig: 30
  sonar_echo: 49
  ena_connected: true
plant: {file: ../rigs/lqr_cart.yaml}    # every physical parameter, the encoder and the sonar
initial: {theta: 180 deg, cart_position: 0 cm}
duration: 8 s
seed: 3
recording:
  encoder_counter: {symbol: pole_counts, scale: x4, sign: +1, offset: 0}
steps:
  - at: 0 s
    hold: -10 deg
  - at: 1.2 s
    hold: 1 deg
  - at: 2 s
    release:
  - at: 4 s
    disturb: {force: 0.05 N, duration: 100 ms, point: tip}
expect:
  - {name: stays up after the release, signal: theta, abs_below: 5 deg, during: [2 s, 8 s]}
  - {name: cart stays on the track, max_end_stop_hits: 0}
  - {name: every encoder edge counted, no_encoder_loss: true}
  - {name: ran to the end, outcome: completed}
