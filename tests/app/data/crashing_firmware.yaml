# The faults fixture told to jump past the end of its code: `cosim run` must
# exit 3 (the firmware crashed) and still write a JUnit with the error.
name: crashing_firmware
firmware: ${COSIM_FIRMWARE_DIR}/fixtures/faults/fixture_faults.elf
wiring: none  # MCU-only: no rig parts
duration: 1 s
steps:
  - at: 0.2 s
    serial_write: "j"
expect:
  - {name: ran to the end, outcome: completed}
