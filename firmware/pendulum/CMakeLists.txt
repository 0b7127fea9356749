# The paper's experimental firmware. Pure logic lives in src/ (also compiled for
# the host by tests/firmware_logic/); pendulum.ino is the Arduino glue.
set(_pendulum_sources
    pendulum.ino
    src/cascade_controller.cpp
    src/command_parser.cpp
    src/motor_command.cpp
    src/pid.cpp
    src/quadrature.cpp
    src/sonar.cpp)
add_avr_firmware(pendulum_firmware
  SOURCES ${_pendulum_sources}
  INCLUDE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}")

# Two more builds of the same sketch for the comparison tests (tests/compare/):
# Table III's angle kp given again through -D (an identical build), and kp
# 10 % lower (a build that differs in one gain).
foreach(_variant IN ITEMS "same_kp;30.0f" "kp27;27.0f")
  list(GET _variant 0 _suffix)
  list(GET _variant 1 _kp)
  add_avr_firmware(pendulum_firmware_${_suffix}
    SOURCES ${_pendulum_sources}
    INCLUDE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}"
    DEFINITIONS PENDULUM_ANGLE_KP=${_kp})
endforeach()
