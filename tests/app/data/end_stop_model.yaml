# A model run whose cart coasts at 1 m/s past the far track end (45 cm, at
# 0.45 s): `max_cart_travel` alone passes, `max_end_stop_hits: 0` fails and
# names the hit's time (exit 1).
name: end_stop_model
controller: model
model:
  gains: {kp_angle: 0}
initial: {theta: 180 deg, cart_velocity: 1 m/s}
duration: 1 s
expect:
  - {name: travel looks fine, metric: max_cart_travel, below: 2 m}
  - {name: never at a stop, max_end_stop_hits: 0}
