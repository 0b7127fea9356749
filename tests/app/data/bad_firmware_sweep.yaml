# A firmware sweep whose firmware file (${BAD_FIRMWARE}, set by the test) is
# corrupt: a truncated ELF passes the loader's header check and fails when
# each run loads it; a corrupt HEX is refused by the loader. Either is invalid
# input (exit 2), never "the firmware crashed" (3).
name: bad_firmware_sweep
firmware: ${BAD_FIRMWARE}
wiring: default
duration: 0.2 s
sweep:
  parameter: plant.cart_viscous_friction
  values: [0 N s/m, 0.5 N s/m]
expect:
  - {outcome: completed}
