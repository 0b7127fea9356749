file(GLOB _tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
add_executable(cosim_tests ${_tests})
target_link_libraries(cosim_tests PRIVATE cosim::lockstep cosim::profile cosim_test_support GTest::gtest_main)
add_dependencies(cosim_tests avr_fixtures)
# AvrLifetime measures the heap, which glibc's thread cache would blur.
gtest_discover_tests(cosim_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "GLIBC_TUNABLES=glibc.malloc.tcache_count=0")
