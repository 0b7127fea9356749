# A firmware in a watchdog boot loop, and a scenario that says nothing about
# the watchdog: the reset breaks the run (exit 3, a JUnit error).
name: watchdog_unexpected
firmware: ${COSIM_FIRMWARE_DIR}/fixtures/watchdog_loop/fixture_watchdog_loop.elf
wiring: none  # MCU-only: no rig parts
duration: 1 s
expect:
  - {serial_seen: "^boot 0$"}
