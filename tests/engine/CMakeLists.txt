# The lockstep engine and its parts, driven by fixture sketches and by the
# paper's firmware.
file(GLOB _tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
add_executable(engine_tests ${_tests})
target_link_libraries(engine_tests PRIVATE cosim::lockstep cosim::profile cosim_test_support GTest::gtest_main)
add_dependencies(engine_tests avr_fixtures pendulum_firmware)
gtest_discover_tests(engine_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
