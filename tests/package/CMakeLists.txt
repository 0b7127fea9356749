# Issue 16: a firmware repository's own CMake project (project/) against an
# installed cosim: find_package(PendulumCosim), add_avr_firmware and
# cosim_add_scenario_tests from the prefix alone, balancing an independent
# LQR firmware on a rig unlike the presets. Needs the whole build (cosim and
# the paper firmware) for `cmake --install`.
add_test(NAME package.firmware_repo_balances_its_own_rig
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
                 -DPROJECT=${CMAKE_CURRENT_SOURCE_DIR}/project "-DGENERATOR=${CMAKE_GENERATOR}"
                 -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_package.cmake)
set_tests_properties(package.firmware_repo_balances_its_own_rig PROPERTIES TIMEOUT 300 LABELS package
                     RESOURCE_LOCK cmake_install)
