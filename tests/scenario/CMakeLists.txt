file(GLOB _tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
add_executable(scenario_tests ${_tests})
target_link_libraries(scenario_tests PRIVATE cosim::scenario cosim_test_support GTest::gtest_main)
# The loader tests copy fixture ELFs; scenarios/ names the paper's firmware.
add_dependencies(scenario_tests avr_fixtures)
if(TARGET pendulum_firmware)
  add_dependencies(scenario_tests pendulum_firmware)
endif()
gtest_discover_tests(scenario_tests DISCOVERY_TIMEOUT 60)
# The version the reports must name (run_report_test: ReportsNameTheBuild).
target_compile_definitions(scenario_tests PRIVATE COSIM_TEST_PROJECT_VERSION="${PROJECT_VERSION}")
