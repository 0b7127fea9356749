# A sketch pinging the HC-SR04 every 10 ms (fixture fast_ping, TRIG 30, ECHO
# 31): six times faster than the datasheet's 60 ms cycle. The run passes and
# notes it; with `lockout: 60 ms` (a module that keeps its cycle) the pings
# inside it get no echo and the note counts them.
name: fast_ping_lockout
firmware: ${COSIM_FIRMWARE_DIR}/fixtures/fast_ping/fixture_fast_ping.elf
wiring: {encoder_a: 2, encoder_b: 3, motor_ena: 5, motor_in1: 22, motor_in2: 23, sonar_trig: 30, sonar_echo: 31}
sensors: {sonar: {lockout: 60 ms}}
duration: 1 s
expect:
  - {outcome: completed}
