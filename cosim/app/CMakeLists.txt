find_package(CLI11 REQUIRED)
file(GLOB _app_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(cosim ${_app_sources})
target_link_libraries(cosim PRIVATE cosim::core CLI11::CLI11)
# `cosim run` loads scenarios; ${COSIM_FIRMWARE_DIR} in them defaults to this build's firmware.
target_link_libraries(cosim PRIVATE cosim::scenario)
# --serial-tcp (debug_session.cpp).
target_link_libraries(cosim PRIVATE cosim::bridge)
target_compile_definitions(cosim PRIVATE COSIM_FIRMWARE_DIR="${CMAKE_BINARY_DIR}/firmware"
                                         COSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# cmake --install: cosim on PATH with what it needs beside it (install_paths.h):
# the plot script, the presets as rig files and, if it was built, the paper's firmware.
install(TARGETS cosim RUNTIME DESTINATION bin)
install(PROGRAMS "${PROJECT_SOURCE_DIR}/tools/plot/plot_run.py" DESTINATION share/pendulum-cosim)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/scenarios/rigs/" DESTINATION share/pendulum-cosim/rigs
        FILES_MATCHING PATTERN "*.yaml")
install(FILES "${CMAKE_BINARY_DIR}/firmware/pendulum/pendulum_firmware.elf"
              "${CMAKE_BINARY_DIR}/firmware/pendulum/pendulum_firmware.hex"
        DESTINATION share/pendulum-cosim/firmware/pendulum OPTIONAL)
