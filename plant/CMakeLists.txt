# plant/: physics and sensor models in plain C++ (Eigen, Boost.Random headers).
# No simavr, no avr-gcc: builds and tests on its own.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED)

add_library(cosim_plant
  src/cart_pendulum.cpp
  src/dc_motor.cpp
  src/dynamics.cpp
  src/encoder.cpp
  src/hcsr04.cpp
  src/linearize.cpp
  src/plant.cpp
  src/plant_params.cpp
  src/rng.cpp
  src/step_trace.cpp
)
add_library(cosim::plant ALIAS cosim_plant)
target_include_directories(cosim_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cosim_plant PUBLIC Eigen3::Eigen Boost::headers)
target_compile_features(cosim_plant PUBLIC cxx_std_20)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  # The plant never reads errno: sqrt becomes one instruction instead of a
  # check and a libm call for negative arguments. Results are unchanged.
  target_compile_options(cosim_plant PRIVATE -fno-math-errno)
endif()
