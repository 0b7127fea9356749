# The same run without an end-stop expectation: it passes (exit 0), and the
# summary says the cart hit a stop that nothing checks.
name: end_stop_unchecked
controller: model
model:
  gains: {kp_angle: 0}
initial: {theta: 180 deg, cart_velocity: 1 m/s}
duration: 1 s
expect:
  - {name: travel looks fine, metric: max_cart_travel, below: 2 m}
