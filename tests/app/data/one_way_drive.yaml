# A sketch that never drives the bridge's IN2 (fixture one_way_drive): the
# run passes, and the summary and the JSON notes warn about the pin.
name: one_way_drive
firmware: ${COSIM_FIRMWARE_DIR}/fixtures/one_way_drive/fixture_one_way_drive.elf
wiring: default
duration: 300 ms
expect:
  - {outcome: completed}
