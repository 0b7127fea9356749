file(GLOB _tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
add_executable(bridge_tests ${_tests})
target_link_libraries(bridge_tests PRIVATE cosim::bridge cosim::lockstep cosim::profile cosim_test_support GTest::gtest_main
  Boost::headers Threads::Threads)
add_dependencies(bridge_tests avr_fixtures)
gtest_discover_tests(bridge_tests DISCOVERY_TIMEOUT 60)
