# Fig. 9 of the paper (experiment): "the cart was initialized at 7 cm and
# commanded to move to 10 cm while the pendulum was maintained near the
# upright equilibrium and then released. The cart position response exhibits
# a rapid transient decay before reaching steady-state", in a window too short
# to judge the steady state.
#
# Positions are the firmware's: distance from the HC-SR04. With the rig's
# sonar mount (plant/sonar_mount.h) the cart's x = 0 is 7 cm from the sensor,
# and the firmware's setpoint is 10 cm (its default; sent again here over the
# serial command language), so the cart must move +3 cm (reference 3 cm in
# plant x). With Table III's position gains the outer loop is an undamped
# oscillator (zeta 0.0007, period 8.9 s; scenarios/firmware/README.md): the
# cart reaches 10 cm fast, as in the paper, but then swings far past it.
# Claims: the firmware acknowledges the setpoint, the rise is fast (under 1 s),
# the cart overshoots by more than its 3 cm step (no damping), and the
# pendulum stays up inside the window (it ends at 7 s, before the swing back
# reaches the travel limit at 7.3 s). fig09_damped_position_loop.yaml is the
# same with the position loop damped over serial: it settles at 10 cm.
name: fig09_cart_7_to_10cm
description: firmware, cart from 7 cm to 10 cm (from the sonar), released at 2 s (Fig. 9)
firmware: ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware.elf
wiring: default
duration: 7 s
seed: 1
plant: {preset: rig}
initial: {theta: 180 deg, cart_position: 0 cm}
steps:
  - at: 0 s
    hold: -10 deg
  - at: 0.5 s
    serial_write: "sp 10\n"
  - at: 1.75 s
    hold: -3 deg
  - at: 2 s
    release:
expect:
  - {name: setpoint acknowledged, serial_seen: "^OK sp"}
  - {name: rapid rise to 10 cm, metric: rise_time, from: 2 s, reference: 3 cm, below: 1 s}
  - {name: undamped outer loop overshoots past its step, metric: overshoot, from: 2 s, reference: 3 cm, above: 100 %}
  - {name: upright inside the window, signal: theta, abs_below: 1 deg, during: [2.5 s, 7 s]}
  - {name: no encoder edge lost, no_encoder_loss: true}
  - {name: stays up, outcome: completed}
