#include "starter_files.h"

#include "cosim/plant_config.h"
#include "cosim/rig_description.h"

namespace cosim::app {
namespace {

constexpr const char* kScenario = R"yaml(# A starter scenario written by `cosim init`. It runs as it is, with the
# paper's firmware that ships with cosim; point `firmware:` at your own ELF
# (or Intel HEX) and `wiring:` at your pins. Check it without running:
#   cosim check cosim/scenarios/*.yaml
# Run it (CSV, JUnit and JSON in cosim-out/balance/):
#   cosim run cosim/scenarios/balance.yaml
name: balance
description: the pendulum lifted by hand, held near upright, released, and expected to stay up
# ELF or Intel HEX, relative to this file or with ${VARIABLES}: cosim sets
# ${COSIM_FIRMWARE_DIR} to its own firmware directory unless the environment
# does (cosim_add_scenario_tests(... FIRMWARE_DIR dir) sets it per test).
firmware: ${COSIM_FIRMWARE_DIR}/pendulum/pendulum_firmware.elf
# Every rig signal, by Arduino Mega pin number (0-53, A0-A15). These are the
# paper firmware's pins; name yours here.
wiring:
  encoder_a: 2          # pendulum encoder channel A (an input of the firmware)
  encoder_b: 3          # pendulum encoder channel B
  motor_ena: 5          # L298N ENA (PWM or held high)
  motor_in1: 22         # L298N IN1: forward
  motor_in2: 23         # L298N IN2: reverse
  sonar_trig: 24        # HC-SR04 TRIG (an output of the firmware)
  sonar_echo: 25        # HC-SR04 ECHO
  ena_connected: true   # false: the ENA jumper is off
# The physical rig: your rig file (the `rig` preset until you edit it), and
# overrides by name on top, in units (e.g. cart_mass: 0.85 kg); or a preset
# (table1, rig, fig12_heavy) instead of the file.
plant: {file: ../rigs/my_rig.yaml}
initial: {theta: 180 deg, cart_position: 0 cm}   # hanging, at the track origin
duration: 6 s
seed: 1
steps:
  - at: 0 s
    hold: -10 deg       # a hand lifts the pendulum towards upright
  - at: 1.75 s
    hold: -3 deg        # inside the paper firmware's 5 deg catch window
  - at: 2 s
    release:
expect:
  - {name: stays up, signal: theta, abs_below: 10 deg, during: [2.5 s, 6 s]}
  - {name: firmware ran to the end, outcome: completed}
)yaml";

// The rig preset as a rig file (rig_description.h), so the starter never
// drifts from what `plant: {preset: rig}` means: edit it to your rig.
std::string StarterRigFile() {
  return "# Your rig, written by `cosim init` from the `rig` preset: every physical\n"
         "# parameter in units (README.md, \"Rig files\"). Edit the ones your rig differs\n"
         "# in; `cosim describe cosim/rigs/my_rig.yaml` prints what they add up to.\n" +
         DescriptionRigFile(DescribePreset("rig"), "my_rig");
}

constexpr const char* kCmake = R"cmake(# Scenario tests for CTest, written by `cosim init`. From the top-level
# CMakeLists.txt of the firmware repository (after project()):
#   include(cosim/cosim-tests.cmake)
# and configure with -DCMAKE_PREFIX_PATH=<where cosim is installed>.
find_package(PendulumCosim REQUIRED)
enable_testing()

# To build the firmware here too (avr-gcc and the Arduino AVR core):
#   add_avr_firmware(my_sketch SOURCES src/my_sketch.ino OUTPUT_DIR ${CMAKE_BINARY_DIR}/firmware)
# and give cosim_add_scenario_tests FIRMWARE_DIR ${CMAKE_BINARY_DIR}/firmware
# (the scenarios then say firmware: ${COSIM_FIRMWARE_DIR}/my_sketch.elf).

# One CTest test per scenario in cosim/scenarios/, each writing
# <build>/cosim/<name>/<name>.junit.xml for the CI's test report.
cosim_add_scenario_tests(${CMAKE_CURRENT_LIST_DIR}/scenarios LABELS cosim TIMEOUT 300)
)cmake";

constexpr const char* kShell = R"sh(#!/bin/sh
# The scenarios in CI without CMake, written by `cosim init`: validate all,
# then run each; the exit code is the first failure's (1 an expectation, 2 bad
# input, 3 the firmware broke). Reports in cosim-out/<name>/.
set -e
cd "$(dirname "$0")/.."
cosim check cosim/scenarios/*.yaml
for f in cosim/scenarios/*.yaml; do cosim run "$f" --quiet; done
)sh";

}  // namespace

std::vector<StarterFile> StarterFiles() {
  return {{"cosim/scenarios/balance.yaml", kScenario},
          {"cosim/rigs/my_rig.yaml", StarterRigFile()},
          {"cosim/cosim-tests.cmake", kCmake},
          {"cosim/ci.sh", kShell, true}};
}

}  // namespace cosim::app
