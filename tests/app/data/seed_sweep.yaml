# A sweep over seeds: the sonar's jitter and the encoder's edge jitter (set
# here: they are 0 by default) differ per seed, so runs 1 and 2 differ in what
# the noise moves; seed 1 listed twice gives the same CSV byte for byte
# (check_sweep_runs.cmake).
name: seed_sweep
firmware: ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware.elf
wiring: default
duration: 4 s
plant: {preset: rig}
sensors: {sonar: {jitter: 50 us}, encoder: {jitter: 2 us}}
initial: {theta: 180 deg, cart_position: 0 cm}
steps:
  - {at: 0 s, hold: -10 deg}
  - {at: 1.75 s, hold: -3 deg}
  - {at: 2 s, release: }
sweep: {parameter: seed, values: [1, 2, 1]}
expect:
  - {outcome: completed}
