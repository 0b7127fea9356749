# cosim::compare: one run's outputs against another's (`cosim compare`,
# `cosim run --baseline`): recorded signals, serial log, outcome, metrics,
# expectations, ISR profile, firmware size. Reads output files only (the JSON
# summaries through yaml-cpp, a JSON superset); no simulator.
find_package(yaml-cpp REQUIRED)
file(GLOB _compare_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(cosim_compare STATIC ${_compare_sources})
add_library(cosim::compare ALIAS cosim_compare)
target_include_directories(cosim_compare PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
# cosim::base for AtomicFile, InputError, the report escaping and CompareConfig.
target_link_libraries(cosim_compare PUBLIC cosim::base PRIVATE yaml-cpp)
