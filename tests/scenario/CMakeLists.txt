file(GLOB _tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
add_executable(scenario_tests ${_tests})
target_link_libraries(scenario_tests PRIVATE cosim::scenario cosim::lockstep cosim_test_support GTest::gtest_main)
# The loader tests copy fixture ELFs; scenarios/ names the paper's firmware.
add_dependencies(scenario_tests avr_fixtures pendulum_firmware)
gtest_discover_tests(scenario_tests DISCOVERY_TIMEOUT 60)
# The version the reports must name (run_report_test: ReportsNameTheBuild).
target_compile_definitions(scenario_tests PRIVATE COSIM_TEST_PROJECT_VERSION="${PROJECT_VERSION}")
# lqr_cart_gains_test: the package test's firmware and scenario, read from the source tree.
target_compile_definitions(scenario_tests PRIVATE
  COSIM_TEST_LQR_CART_SOURCE="${PROJECT_SOURCE_DIR}/tests/package/project/firmware/lqr_cart/lqr_cart.c"
  COSIM_TEST_LQR_CART_SCENARIO="${PROJECT_SOURCE_DIR}/tests/package/project/scenarios/lqr_cart_balances.yaml")
