# cosim::steps: what a scenario's steps mean, once, for the firmware engine and
# the model runner alike: the sequence, the hand, the disturbances, the
# faults' timing, `set` names, wait conditions, the peak angle and the fall.
# No simavr: it is not linked and its headers are not on the include path, so
# a step file that reached for the emulator would not compile.
file(GLOB _steps_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(cosim_steps STATIC ${_steps_sources})
add_library(cosim::steps ALIAS cosim_steps)
target_include_directories(cosim_steps PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
# cosim::base for the plain data the steps act on (scenario.h, cycles.h).
target_link_libraries(cosim_steps PUBLIC cosim::base cosim::plant)
