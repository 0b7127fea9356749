# A firmware sweep: three engines in parallel threads. Each run must be the
# same as when the runs go one after another (no state shared between them).
name: firmware_sweep
firmware: ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware.elf
wiring: default
duration: 4 s
plant: {preset: rig}
initial: {theta: 180 deg}
steps:
  - {at: 0 s, hold: -10 deg}
  - {at: 1.75 s, hold: -3 deg}
  - {at: 2 s, release: }
sweep:
  parameter: plant.cart_viscous_friction
  values: [0 N s/m, 0.5 N s/m, 1 N s/m]
expect:
  - {outcome: completed}
  - {no_encoder_loss: true}
