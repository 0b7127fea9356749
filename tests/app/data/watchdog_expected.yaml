# The same boot loop, and a scenario that expects the watchdog to bite: the
# expectations decide (exit 0).
name: watchdog_expected
firmware: ${COSIM_FIRMWARE_DIR}/fixtures/watchdog_loop/fixture_watchdog_loop.elf
wiring: none  # MCU-only: no rig parts
duration: 1 s
expect:
  - {name: the watchdog bites, outcome: watchdog_reset}
  - {serial_seen: "^boot 0$"}
