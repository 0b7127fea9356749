find_package(GTest REQUIRED)

add_executable(plant_tests
  allocation_counter.cpp
  cart_pendulum_test.cpp
  dc_motor_test.cpp
  encoder_test.cpp
  hcsr04_test.cpp
  l298n_test.cpp
  linearize_test.cpp
  plant_params_test.cpp
  plant_rewind_test.cpp
  plant_set_params_test.cpp
  plant_test.cpp
  rng_test.cpp
  step_trace_test.cpp
  track_test.cpp
)
target_link_libraries(plant_tests PRIVATE cosim::plant GTest::gtest_main)
gtest_discover_tests(plant_tests)
