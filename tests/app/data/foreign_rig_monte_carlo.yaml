# A Monte Carlo of a firmware unlike ours (firmware/fixtures/foreign_rig:
# encoder on INT3/INT2 read from PIND, counting from 0; Timer1 fast PWM at
# 4 kHz on pin 11; the control law in a 200 Hz Timer3 handler; a main() that
# only sleeps), for the shard/merge check (check_mc_shards.sh).
name: foreign_rig_monte_carlo
firmware: ${COSIM_FIRMWARE_DIR}/fixtures/foreign_rig/fixture_foreign_rig.elf
wiring: {encoder_a: 18, encoder_b: 19, motor_ena: 11, motor_in1: 24, motor_in2: 25, sonar_trig: 30, sonar_echo: 31}
duration: 1 s
seed: 3
recording: {sample_period: 5 ms, encoder_counter_symbol: position_counts}
steps:
  - {at: 0.2 s, disturb: {force: 0.5 N, duration: 50 ms, point: tip}}
expect:
  - {no_encoder_loss: true}
monte_carlo:
  runs: 8
  parameters:
    - {parameter: plant.cart_mass, uniform: {plus_minus: 10 %}}
    - {parameter: "steps[0].disturb.force", uniform: [0.3 N, 0.7 N]}
  expect:
    - {outcome: completed, rate_at_least: 50 %, confidence: 95 %}
    - {metric: max_cart_travel, quantile: 0.9, below: 50 cm}
