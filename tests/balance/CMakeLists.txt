# The paper's firmware balancing the simulated pendulum: the scenarios of
# scenarios/firmware/ run through the engine, checked against the physics.
file(GLOB _tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
add_executable(balance_tests ${_tests})
target_link_libraries(balance_tests PRIVATE cosim::scenario cosim::lockstep cosim::profile cosim_test_support GTest::gtest_main)
target_include_directories(balance_tests PRIVATE "${CMAKE_SOURCE_DIR}/firmware/pendulum/src")
add_dependencies(balance_tests pendulum_firmware)
gtest_discover_tests(balance_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
