# A firmware scenario with no `wiring` section: exit 2, naming what is missing.
name: wiring_missing
firmware: ${COSIM_FIRMWARE_DIR}/fixtures/one_way_drive/fixture_one_way_drive.elf
duration: 300 ms
