# The step semantics (cosim::steps) on their own: built and linked without
# simavr, as the model runner needs them.
file(GLOB _tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
add_executable(steps_tests ${_tests})
target_link_libraries(steps_tests PRIVATE cosim::steps cosim_test_support GTest::gtest_main)
gtest_discover_tests(steps_tests DISCOVERY_TIMEOUT 60)
