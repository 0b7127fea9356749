# lqr_cart_balances on 6 rigs drawn around this project's own: cart mass
# +-5 %, cart friction +-20 %, each run with its own sensor noise. CTest
# labels it monte_carlo.
name: lqr_cart_rigs_vary
description: the LQR firmware's catch on rigs drawn around its own
firmware: ${COSIM_FIRMWARE_DIR}/lqr_cart.elf
wiring: {encoder_a: 19, encoder_b: 18, motor_ena: 8, motor_in1: 11, motor_in2: 12, sonar_trig: 30, sonar_echo: 49}
plant: {file: ../rigs/lqr_cart.yaml}
initial: {theta: 180 deg, cart_position: 0 cm}
duration: 5 s
seed: 7
recording: {sample_period: 10 ms}
steps:
  - {at: 0 s, hold: -10 deg}
  - {at: 1.2 s, hold: 1 deg}
  - {at: 2 s, release: }
monte_carlo:
  runs: 6
  parameters:
    - {parameter: plant.cart_mass, uniform: {plus_minus: 5 %}}
    - {parameter: plant.cart_viscous_friction, uniform: {plus_minus: 20 %}}
  expect:
    - {outcome: completed, rate_at_least: 50 %, confidence: 95 %}
    - {metric: peak_angle, quantile: 0.9, below: 5 deg}
