# The example of the README's "How to write a scenario" section, kept here
# so that CI validates and runs it (keep the two in step).
name: release_and_step                  # shown in reports
description: the paper's firmware, caught by hand, then a 1 N push
firmware: ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware.elf   # ELF or HEX, relative to this file
wiring: {encoder_a: 2, encoder_b: 3, motor_ena: 5, motor_in1: 22, motor_in2: 23, sonar_trig: 24, sonar_echo: 25}  # or: default | none
plant: {preset: rig, cart_viscous_friction: 0.5 N s/m}   # presets: table1, rig, fig12_heavy
sensors: {encoder: {ppr: 600}, sonar: {jitter: 10 us}, hand: {max_rate: 180 deg/s}}
initial: {theta: 180 deg, cart_position: 0 cm}           # 0 deg = upright, 180 deg = hanging
duration: 6 s
quantum: 10 us                                           # lockstep quantum (whole CPU cycles)
seed: 1                                                  # same seed = byte-identical outputs
core: fast                                               # or reference: simavr's interpreter, same outputs
recording: {sample_period: 1 ms, csv: true, vcd: false}
steps:                                                   # `at:` absolute, `after:` since the previous step ended
  - {at: 0 s, hold: -10 deg}                             # a hand holds the pendulum
  - {at: 1.75 s, hold: -3 deg}
  - {at: 2 s, release: }
  - {after: 0 s, wait_until: {signal: theta, abs_below: 5 deg, timeout: 2 s}}
  - {at: 3 s, disturb: {force: 1 N, duration: 100 ms, point: cart}}   # cart, tip or com
  - {at: 4 s, serial_write: "sp 12\n"}
  - {after: 0 s, wait_serial: {pattern: "^OK sp", timeout: 1 s}}
  - {at: 5 s, set: {parameter: plant.cart_viscous_friction, value: 1 N s/m}}
  - {at: 5.5 s, fault: {kind: sonar_dropout, duration: 200 ms}}         # also encoder_stuck, supply_sag
expect:
  - {name: upright after the catch, signal: theta, abs_below: 12 deg, during: [2.5 s, 6 s]}
  - {name: small peak after release, metric: peak_angle, from: 2 s, below: 10 deg}
  - {serial_seen: "^OK sp"}
  - {serial_not_seen: "^ERR"}
  - {no_encoder_loss: true}
  - {no_watchdog_reset: true}
  - {outcome: completed}
