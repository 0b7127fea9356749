# A small Monte Carlo of the paper firmware, for the shard/merge check
# (check_mc_shards.sh): firmware runs carry what model runs do not (flash
# and RAM sizes, encoder and sonar notes), and the merged reports must keep it.
name: firmware_monte_carlo
firmware: ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware.elf
wiring: default
duration: 3 s
seed: 7
plant: {preset: rig}
initial: {theta: 180 deg, cart_position: 0 cm}
recording: {sample_period: 10 ms}
steps:
  - {at: 0 s, hold: -10 deg}
  - {at: 1.75 s, hold: -3 deg}
  - {at: 2 s, release: }
monte_carlo:
  runs: 8
  parameters:
    - {parameter: plant.cart_mass, uniform: {plus_minus: 10 %}}
    - {parameter: sensors.sonar.dropout_probability, uniform: [0 %, 5 %]}
  expect:
    - {outcome: completed, rate_at_least: 50 %, confidence: 95 %}
    - {metric: peak_angle, quantile: 0.9, below: 5 deg}
