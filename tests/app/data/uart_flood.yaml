# A firmware that sends lines at 1 Mbaud without a pause (100 kB of serial
# per simulated second) for a minute: the serial log is written as the run
# goes and the verdict reads the lines as they come, so memory stays flat
# (cli.uart_flood_in_bounded_memory runs it in a 96 MB address space;
# keeping every byte took 111 MB).
name: uart_flood
firmware: ${COSIM_FIRMWARE_DIR}/fixtures/bridge_flood/fixture_bridge_flood.elf
wiring: none  # MCU-only: no rig parts
duration: 60 s
recording: {csv: false}
expect:
  - {outcome: completed}
  - {name: still sending at the end, serial_seen: "^line [0-9]+$", during: [59 s, 60 s]}
