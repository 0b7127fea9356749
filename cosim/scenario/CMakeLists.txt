# cosim::scenario: the scenario file (YAML) -> validated cosim::Scenario, the
# metrics and expectations of a run, its reports (JUnit, JSON), and the
# model-in-the-loop reference controller and runner.
find_package(yaml-cpp REQUIRED)
file(GLOB _scenario_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
include(CosimVersion)
add_library(cosim_scenario STATIC ${_scenario_sources} "${PROJECT_BINARY_DIR}/generated/build_version.cpp")
add_library(cosim::scenario ALIAS cosim_scenario)
target_include_directories(cosim_scenario PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(cosim_scenario PUBLIC cosim::base cosim::image cosim::record cosim::steps cosim::plant Eigen3::Eigen Threads::Threads
                      PRIVATE yaml-cpp cosim::compare)
