# A firmware repository using an installed cosim (issue 16): cmake --install
# this build into a fresh prefix, move the prefix (the install is
# relocatable), then configure, build and test tests/package/project against
# the moved prefix only: its own bare avr-libc firmware built with the
# installed add_avr_firmware, its scenario registered by
# cosim_add_scenario_tests, run by the installed cosim.
#   cmake -DBUILD_DIR=... -DWORK=... -DPROJECT=... -DGENERATOR=... -DVERSION=... -P check_package.cmake
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} exited ${rc}")
  endif()
  set(run_output "${out}${err}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK}")
set(installed "${WORK}/installed")
set(prefix "${WORK}/moved-prefix")
run("cmake --install" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${installed}")
file(RENAME "${installed}" "${prefix}")
foreach(f bin/cosim lib/cmake/PendulumCosim/PendulumCosimConfig.cmake
          lib/cmake/PendulumCosim/PendulumCosimConfigVersion.cmake lib/cmake/PendulumCosim/CosimScenarioTests.cmake
          lib/cmake/PendulumCosim/AvrFirmware.cmake lib/cmake/PendulumCosim/PrintAvrSize.cmake
          share/pendulum-cosim/firmware/pendulum/pendulum_firmware.elf
          share/pendulum-cosim/scenarios/examples/readme_example.yaml)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()

# The other project sees the prefix and the system, not this build or source tree.
set(env ${CMAKE_COMMAND} -E env --unset=COSIM_FIRMWARE_DIR "PATH=${prefix}/bin:/usr/local/bin:/usr/bin:/bin")
set(tree "${WORK}/project-build")
run("configure" ${env} ${CMAKE_COMMAND} -S "${PROJECT}" -B "${tree}" -G "${GENERATOR}" "-DCMAKE_PREFIX_PATH=${prefix}")
file(READ "${tree}/CMakeCache.txt" cache)
if(NOT cache MATCHES "PendulumCosim_DIR:PATH=${prefix}/lib/cmake/PendulumCosim")
  message(FATAL_ERROR "find_package(PendulumCosim) did not find the moved prefix")
endif()
run("build" ${env} ${CMAKE_COMMAND} --build "${tree}" -j 2)
if(NOT EXISTS "${tree}/firmware/lqr_cart.elf")
  message(FATAL_ERROR "add_avr_firmware did not write firmware/lqr_cart.elf")
endif()

# The label selects the registered scenario; the test runs the installed cosim.
# The labels select the registered scenarios: the single run, its
# comparison against the release build, the Monte Carlo.
run("ctest -N" ${env} ctest --test-dir "${tree}" -N -L balance)
if(NOT run_output MATCHES "cosim\\.lqr_cart_balances\n" OR NOT run_output MATCHES "Total Tests: 3")
  message(FATAL_ERROR "cosim_add_scenario_tests did not register 3 tests with the label balance")
endif()
foreach(label_test "baseline:cosim\\.lqr_cart_balances\\.vs_baseline" "monte_carlo:cosim\\.lqr_cart_rigs_vary")
  string(REPLACE ":" ";" pair "${label_test}")
  list(GET pair 0 label)
  list(GET pair 1 test)
  run("ctest -N -L ${label}" ${env} ctest --test-dir "${tree}" -N -L "^${label}$")
  if(NOT run_output MATCHES "${test}" OR NOT run_output MATCHES "Total Tests: 1")
    message(FATAL_ERROR "cosim_add_scenario_tests: the label ${label} does not select ${test} alone")
  endif()
endforeach()
run("ctest" ${env} ctest --test-dir "${tree}" --output-on-failure -j 2)

# The comparison with the release build: the same source, no difference.
set(compared "${tree}/cosim/lqr_cart_balances.vs_baseline/lqr_cart_balances.compare.junit.xml")
if(NOT EXISTS "${compared}")
  message(FATAL_ERROR "no JUnit report of the baseline comparison at ${compared}")
endif()
file(READ "${compared}" xml)
if(NOT xml MATCHES "compare" OR NOT xml MATCHES "failures=\"0\"")
  message(FATAL_ERROR "${compared}: expected the comparison's testcases, none failed:\n${xml}")
endif()

set(junit "${tree}/cosim/lqr_cart_balances/lqr_cart_balances.junit.xml")
if(NOT EXISTS "${junit}")
  message(FATAL_ERROR "no JUnit report at ${junit}")
endif()
file(READ "${junit}" xml)
foreach(needle "failures=\"0\" errors=\"0\"" "<testcase classname=\"lqr_cart_balances\" name=\"stays up after the release\"/>"
               "<testcase classname=\"lqr_cart_balances\" name=\"every encoder edge counted\"/>"
               "<property name=\"cosim_version\" value=\"${VERSION}\"/>")
  string(FIND "${xml}" "${needle}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${junit} lacks `${needle}`:\n${xml}")
  endif()
endforeach()

# `cosim init` from the prefix, followed as its files say: the CMake fragment
# included from a bare top-level CMakeLists.txt runs the starter scenario
# (the installed paper firmware) under CTest, and ci.sh runs it from PATH.
set(repo "${WORK}/init-repo")
run("cosim init" ${env} cosim init "${repo}")
file(WRITE "${repo}/CMakeLists.txt"
     "cmake_minimum_required(VERSION 3.25)\nproject(starter LANGUAGES NONE)\ninclude(cosim/cosim-tests.cmake)\n")
run("configure the starter" ${env} ${CMAKE_COMMAND} -S "${repo}" -B "${repo}/build" -G "${GENERATOR}"
    "-DCMAKE_PREFIX_PATH=${prefix}")
run("ctest the starter" ${env} ctest --test-dir "${repo}/build" --output-on-failure -L cosim)
if(NOT run_output MATCHES "cosim\\.balance \\.+ +Passed")
  message(FATAL_ERROR "the starter's CTest test cosim.balance did not pass")
endif()
run("ci.sh" ${env} sh "${repo}/cosim/ci.sh")
if(NOT EXISTS "${repo}/cosim-out/balance/balance.junit.xml")
  message(FATAL_ERROR "ci.sh wrote no cosim-out/balance/balance.junit.xml")
endif()
