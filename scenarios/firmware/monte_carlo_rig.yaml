# ci-args: --duration 2 --mc-run 3
# The paper firmware (position kd raised by serial command, as
# release_damped_position_loop.yaml) caught, released at 2 s and left to
# balance, 1000 times: each run with its own seed (sensor noise), cart mass
# +-10 %, cart friction +-20 %, sonar jitter up to 20 us and up to 5 % of
# echoes dropped. Run it whole, or in shards (README, "Monte Carlo"):
#   cosim run monte_carlo_rig.yaml --shard K/40   # 25 runs per shard
name: monte_carlo_rig
description: paper firmware, 1000 rigs drawn around the rig preset, noisy sonar
firmware: ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware.elf
wiring: default
duration: 8 s
seed: 1
plant: {preset: rig}
initial: {theta: 180 deg, cart_position: 0 cm}
recording: {sample_period: 10 ms}
steps:
  - {at: 0 s, hold: -10 deg}
  - {at: 0.5 s, serial_write: "gp 0.1945 0 0.3\n"}
  - {at: 1.75 s, hold: -3 deg}
  - {at: 2 s, release: }
monte_carlo:
  runs: 1000
  parameters:
    - {parameter: plant.cart_mass, uniform: {plus_minus: 10 %}}
    - {parameter: plant.cart_viscous_friction, uniform: {plus_minus: 20 %}}
    - {parameter: plant.cart_coulomb_friction, uniform: {plus_minus: 20 %}}
    - {parameter: sensors.sonar.jitter, uniform: [0 us, 20 us]}
    - {parameter: sensors.sonar.dropout_probability, uniform: [0 %, 5 %]}
  expect:
    - {outcome: completed, rate_at_least: 99 %, confidence: 95 %}
    - {metric: peak_angle, quantile: 0.99, below: 5 deg}
