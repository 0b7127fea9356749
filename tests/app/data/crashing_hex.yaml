# The faults fixture as a HEX (no symbols), told to jump past the end of its
# code: `cosim run` exits 3 and the summary names the PC once.
name: crashing_hex
firmware: ${COSIM_FIRMWARE_DIR}/fixtures/faults/fixture_faults.hex
wiring: none  # MCU-only: no rig parts
duration: 1 s
steps:
  - at: 0.2 s
    serial_write: "j"
expect:
  - {name: ran to the end, outcome: completed}
