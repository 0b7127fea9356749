# An empty main loop with a timer interrupt doing the work, for longer than
# hang_timeout: alive (exit 0).
name: isr_only_loop
firmware: ${COSIM_FIRMWARE_DIR}/fixtures/isr_only_loop/fixture_isr_only_loop.elf
wiring: none  # MCU-only: no rig parts
duration: 1.5 s
expect:
  - {outcome: completed}
