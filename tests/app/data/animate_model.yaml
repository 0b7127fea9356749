# The animation test's run (cli.animate_*): the model controller on the rig
# preset's track, held by hand, released, then pushed at each of the three
# points (cart, tip, COM), 2 s in all: at 25 fps the movie has
# round(2 * 25 / speed) + 1 frames.
name: animate_model
controller: model
model:
  gains: {kp_angle: 204.26, kd_angle: 3.70, n_angle: 75.30, kp_pos: -0.03, kd_pos: -0.24, n_pos: 9.48}
  setpoint: 10 cm
plant: {preset: rig}
initial: {theta: 0 deg, cart_position: 10 cm}
duration: 2 s
recording: {sample_period: 2 ms}
steps:
  - {at: 0 s, hold: 0 deg}
  - {at: 0.4 s, release: }
  - {at: 0.8 s, disturb: {force: 1 N, duration: 100 ms, point: cart}}
  - {at: 1.2 s, disturb: {force: -0.05 N, duration: 100 ms, point: tip}}
  - {at: 1.6 s, disturb: {force: 0.1 N, duration: 100 ms, point: com}}
expect:
  - {name: stays up, outcome: completed}
  - {name: on the track, max_end_stop_hits: 0}
