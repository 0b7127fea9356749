# Every section of a firmware scenario and every step and expectation kind,
# with the units each takes. Not a paper experiment: a reference for writing
# scenarios (README, "How to write a scenario"). It validates in CI; run it
# with `cosim run scenarios/examples/firmware_every_section.yaml --plot`.
name: firmware_every_section
description: the paper's firmware, caught by hand, commanded over serial, disturbed and faulted
# ELF or Intel HEX, relative to this file; ${COSIM_FIRMWARE_DIR} is set by
# `cosim run` (the build's firmware/, or an installed cosim's copy).
firmware: ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware.elf
# Arduino Mega pin numbers (0-53, A0-A15), every signal named (these are the
# paper firmware's pins, also `wiring: default`; `wiring: none` attaches no rig).
wiring:
  encoder_a: 2
  encoder_b: 3
  motor_ena: 5
  motor_in1: 22
  motor_in2: 23
  sonar_trig: 24
  sonar_echo: 25
  ena_connected: true
# A preset (table1, rig, fig12_heavy) and overrides by name.
plant:
  preset: rig
  cart_viscous_friction: 0.5 N s/m
  track_min: -5 cm
  track_max: 45 cm
  supply_voltage: 12 V
sensors:
  encoder: {ppr: 600, jitter: 0.5 us}
  # echo_cycle: the datasheet's 60 ms trigger to trigger; sooner pings are noted.
  # lockout: a ping sooner than this after the last answered one gets no echo (0 s: none).
  sonar: {temperature: 20 degC, jitter: 10 us, dropout_probability: 0.01, echo_cycle: 60 ms, lockout: 0 s}
initial: {cart_position: 0 cm, cart_velocity: 0 m/s, theta: 180 deg, theta_rate: 0 deg/s}
# The board's EEPROM: erased (0xFF, the default), firmware (the ELF's .eeprom
# or the HEX's 0x810000 records) or a file (raw 4096 bytes, or *.hex/*.eep);
# `keep: FILE` writes it at the end, for the next run's `initial: FILE`.
eeprom: {initial: erased}
duration: 8 s
quantum: 10 us
seed: 7
wall_clock_limit: 10 min
hang_timeout: 500 ms
# What executes the firmware: fast (the default) or reference (simavr's own
# interpreter); the outputs are byte-identical (`--core` overrides it).
core: fast
recording:
  sample_period: 1 ms
  csv: true
  vcd: false
  serial_log: true
  plot: false                    # true: draw the PNG as --plot does
  # The firmware's encoder counter for no_encoder_loss, in its convention:
  # scale x1/x2/x4, sign -1 if it counts against ours, offset = its value at
  # power-on, bytes only for a 1- or 2-byte counter. Leave any of them out to
  # fit it from the run; `encoder_counter_symbol: X` is {symbol: X}.
  encoder_counter: {symbol: encoder_count, scale: x4, sign: +1, offset: -1200}
steps:
  - at: 0 s                      # absolute time
    hold: -10 deg                # the hand lifts the pendulum towards upright
  - at: 0.5 s
    serial_write: "sp 10\n"      # bytes to UART0 at its baud rate
  - after: 0 s                   # relative to the end of the previous step
    wait_serial: {pattern: "^OK sp", timeout: 1 s}
  - at: 1.75 s
    hold: -3 deg
  - at: 2 s
    release:
  - after: 0 s
    wait_until: {signal: theta, abs_below: 5 deg, timeout: 2 s}
  - at: 4 s
    disturb: {force: 1 N, duration: 100 ms, point: cart}    # cart, tip or com
  - at: 5 s
    set: {parameter: plant.cart_viscous_friction, value: 1 N s/m}
  - at: 6 s                     # faults of one kind may overlap: the latest begun holds, then the one before
    fault: {kind: sonar_dropout, duration: 200 ms}
  - at: 6.5 s
    fault: {kind: encoder_stuck, channel: A, level: high, duration: 1 ms}
  - at: 6.75 s                   # a button on pin 30 (unused by this firmware), with contact bounce
    pin: {pin: 30, level: low, for: 100 ms, bounce: 5 ms}
  - at: 7 s                     # at its end the supply is what the `set` steps left
    fault: {kind: supply_sag, voltage: 9 V, duration: 300 ms}
expect:
  - {name: acknowledges the setpoint, serial_seen: "^OK sp"}
  - {name: no error reply, serial_not_seen: "^ERR"}
  - {name: upright after the catch, signal: theta, abs_below: 12 deg, during: [2.5 s, 4 s]}
  - {name: small angle peak after release, metric: peak_angle, during: [2 s, 4 s], below: 12 deg}
  - {name: no watchdog reset, no_watchdog_reset: true}
  # The cart reaches the near stop at 7.49 s, in the supply sag (7 s): the window ends before it.
  - {name: no end-stop hit before the sag, max_end_stop_hits: 0, during: [0 s, 7 s]}
  - {name: ran to the end, outcome: completed}
