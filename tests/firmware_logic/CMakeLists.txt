# Host unit tests of the pendulum firmware's pure logic: the same src/*.cpp that
# avr-gcc builds into the sketch, compiled here with the host compiler (C++20).
set(_fw_dir "${CMAKE_CURRENT_SOURCE_DIR}/../../firmware/pendulum")
add_executable(firmware_logic_tests
  cascade_controller_test.cpp
  config_test.cpp
  command_parser_test.cpp
  motor_command_test.cpp
  pid_test.cpp
  quadrature_test.cpp
  sonar_test.cpp
  "${_fw_dir}/src/cascade_controller.cpp"
  "${_fw_dir}/src/command_parser.cpp"
  "${_fw_dir}/src/motor_command.cpp"
  "${_fw_dir}/src/pid.cpp"
  "${_fw_dir}/src/quadrature.cpp"
  "${_fw_dir}/src/sonar.cpp")
target_include_directories(firmware_logic_tests PRIVATE "${_fw_dir}")
target_link_libraries(firmware_logic_tests PRIVATE GTest::gtest_main)
gtest_discover_tests(firmware_logic_tests)
