# Emulator self-tests: each *_test.cpp drives one fixture sketch and checks
# a datasheet fact of the patched simavr.
file(GLOB _tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
if(_tests)
  add_executable(fidelity_tests ${_tests})
  target_link_libraries(fidelity_tests PRIVATE cosim::lockstep cosim::profile cosim_test_support GTest::gtest_main)
  add_dependencies(fidelity_tests avr_fixtures)
  gtest_discover_tests(fidelity_tests DISCOVERY_TIMEOUT 60)
endif()
