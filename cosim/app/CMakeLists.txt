find_package(CLI11 REQUIRED)
file(GLOB _app_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(cosim ${_app_sources})
target_link_libraries(cosim PRIVATE cosim::lockstep cosim::profile CLI11::CLI11)
# Ten sources to a unity translation unit, not eight: three for the whole app (CLI11, top level).
set_target_properties(cosim PROPERTIES UNITY_BUILD_BATCH_SIZE 10)
# `cosim run` loads scenarios; ${COSIM_FIRMWARE_DIR} in them defaults to this build's firmware.
target_link_libraries(cosim PRIVATE cosim::scenario)
# --serial-tcp (debug_session.cpp), --live (live_session.cpp).
target_link_libraries(cosim PRIVATE cosim::bridge cosim::live)
# `cosim compare`, `cosim run --baseline` (baseline_compare.cpp).
target_link_libraries(cosim PRIVATE cosim::compare)
target_compile_definitions(cosim PRIVATE COSIM_FIRMWARE_DIR="${CMAKE_BINARY_DIR}/firmware"
                                         COSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# cmake --install: cosim on PATH with what it needs beside it (install_paths.h):
# the plot and animation scripts, the presets as rig files, the example scenarios, the package
# files and, if it was built, the paper's firmware.
install(TARGETS cosim RUNTIME DESTINATION bin)
install(PROGRAMS "${PROJECT_SOURCE_DIR}/tools/plot/plot_run.py" "${PROJECT_SOURCE_DIR}/tools/plot/animate_run.py"
                 "${PROJECT_SOURCE_DIR}/tools/plot/mc_histograms.py"
        DESTINATION share/pendulum-cosim)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/scenarios/rigs/" DESTINATION share/pendulum-cosim/rigs
        FILES_MATCHING PATTERN "*.yaml")
install(FILES "${CMAKE_BINARY_DIR}/firmware/pendulum/pendulum_firmware.elf"
              "${CMAKE_BINARY_DIR}/firmware/pendulum/pendulum_firmware.hex"
        DESTINATION share/pendulum-cosim/firmware/pendulum OPTIONAL)
# The example scenarios (they name the paper firmware through ${COSIM_FIRMWARE_DIR}).
install(DIRECTORY "${PROJECT_SOURCE_DIR}/scenarios/examples" DESTINATION share/pendulum-cosim/scenarios
        FILES_MATCHING PATTERN "*.yaml")

# find_package(PendulumCosim) for a firmware repository (cmake/package/):
# cosim_add_scenario_tests, and add_avr_firmware with the AvrFirmware component.
include(CMakePackageConfigHelpers)
set(COSIM_BIN_DIR bin)
set(COSIM_DATA_DIR share/pendulum-cosim)
set(_package_dir lib/cmake/PendulumCosim)
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/package/PendulumCosimConfig.cmake.in"
                              "${PROJECT_BINARY_DIR}/package/PendulumCosimConfig.cmake"
                              INSTALL_DESTINATION ${_package_dir} PATH_VARS COSIM_BIN_DIR COSIM_DATA_DIR)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/package/PendulumCosimConfigVersion.cmake"
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/package/PendulumCosimConfig.cmake"
              "${PROJECT_BINARY_DIR}/package/PendulumCosimConfigVersion.cmake"
              "${PROJECT_SOURCE_DIR}/cmake/package/CosimScenarioTests.cmake"
              "${PROJECT_SOURCE_DIR}/cmake/AvrFirmware.cmake"
              "${PROJECT_SOURCE_DIR}/cmake/PrintAvrSize.cmake"
        DESTINATION ${_package_dir})
