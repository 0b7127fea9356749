# The dead zone of a coast-mode PWM at 4 kHz: ENA chopped, IN1/IN2 fixed, the
# bridge off (coasting) between pulses. The
# coast_ramp fixture opens the duty 1 % per 100 ms (50 ms each way) from
# 0.2 s on; step k runs from 0.2 + 0.1 k s. The hand holds the pendulum
# upright throughout. The cart does not move until the mean force beats the
# cart's static friction.
# Measured: below 2 mm/s (creeping) up to 13 %, above 5 mm/s from 18 %.
name: coast_dead_zone_4khz
description: coast-mode PWM at 4 kHz, duty ramped 1 % per 100 ms, the cart's first motion
firmware: ${COSIM_FIRMWARE_DIR}/fixtures/coast_ramp/fixture_coast_ramp.elf
wiring: {motor_ena: 11, motor_in1: 30, motor_in2: 31, encoder_a: 2, encoder_b: 3, sonar_trig: 24, sonar_echo: 25}
duration: 2.6 s
seed: 1
plant: {preset: rig}
initial: {theta: 0 deg, cart_position: 20 cm}
steps:
  - at: 0 s
    hold: 0 deg
  - at: 0.2 s
    serial_write: "H"
expect:
  - {name: still up to 12 % (creeping below 2 mm/s), signal: cart_velocity, abs_below: 2 mm/s, during: [0.2 s, 1.5 s]}
  - {name: sliding at 22 %, metric: max_cart_travel, during: [2.4 s, 2.5 s], above: 0.2 mm}
  - {serial_seen: "step 22 duty 22%"}
