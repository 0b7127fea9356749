# The pendulum firmware's ELF in the (patched) emulator, with injected pin stimuli.
file(GLOB _sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(firmware_tests ${_sources})
target_link_libraries(firmware_tests PRIVATE cosim::lockstep cosim::profile cosim_test_support GTest::gtest_main)
add_dependencies(firmware_tests pendulum_firmware)
gtest_discover_tests(firmware_tests DISCOVERY_TIMEOUT 60)
