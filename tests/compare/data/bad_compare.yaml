name: bad_compare
firmware: ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware.elf
wiring: default
duration: 1 s
compare:
  signals: {theta_deg: 2 cm}
