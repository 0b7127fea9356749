# A firmware repository of "someone else": its own sketch (firmware/lqr_cart)
# and its own scenarios, built and tested with nothing of cosim but what
# `cmake --install` put on the prefix:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<cosim prefix> && cmake --build build && ctest --test-dir build
cmake_minimum_required(VERSION 3.25)
project(lqr_cart_firmware VERSION 1.0 LANGUAGES NONE)

find_package(PendulumCosim 0.1 REQUIRED COMPONENTS AvrFirmware)
enable_testing()

add_avr_firmware(lqr_cart SOURCES firmware/lqr_cart/lqr_cart.c NO_ARDUINO_CORE
                 OUTPUT_DIR "${CMAKE_BINARY_DIR}/firmware")

# The last release of the sketch, here the same source built again: each
# single-run scenario is also compared against it (cosim.<stem>.vs_baseline).
add_avr_firmware(lqr_cart_release SOURCES firmware/lqr_cart/lqr_cart.c NO_ARDUINO_CORE
                 OUTPUT_DIR "${CMAKE_BINARY_DIR}/firmware")

cosim_add_scenario_tests(scenarios LABELS balance lqr_cart TIMEOUT 120
                         FIRMWARE_DIR "${CMAKE_BINARY_DIR}/firmware"
                         BASELINE_FIRMWARE "${CMAKE_BINARY_DIR}/firmware/lqr_cart_release.elf")
