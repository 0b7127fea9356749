# Fuzz targets: the scenario loader, the firmware file loader and the
# firmware's serial command path. Every build replays the seeds and the kept
# crashers (regressions/<target>/) through each target once; a clang build
# with COSIM_BUILD_FUZZERS=ON also links each target with libFuzzer and
# registers a bounded fuzzing run (label `fuzz`, COSIM_FUZZ_SECONDS each).
option(COSIM_BUILD_FUZZERS "Build libFuzzer targets (clang only)" OFF)
set(COSIM_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz test runs")

set(_fw_dir "${PROJECT_SOURCE_DIR}/firmware/pendulum")
# Seeds: files, or directories searched for the target's pattern.
file(GLOB_RECURSE _seeds_scenario_loader CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/scenarios/*.yaml")
set(_fixtures "${CMAKE_BINARY_DIR}/firmware/fixtures")
set(_seeds_firmware_file "${_fixtures}/hello/fixture_hello.elf" "${_fixtures}/hello/fixture_hello.hex"
    "${_fixtures}/hello/fixture_hello_atmega328p.elf" "${_fixtures}/faults/fixture_faults.elf")
file(GLOB _seeds_serial_commands CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/seeds/serial_commands/*")

# cosim_fuzz_targets: every fuzz executable and what it needs, and nothing
# else (CI's fuzz build builds only this target).
add_custom_target(cosim_fuzz_targets)

function(_cosim_fuzz_target name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS;INCLUDES;DEPENDS" ${ARGN})
  set(_regressions "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}")
  add_executable(fuzz_${name}_replay ${F_SOURCES} replay_main.cpp)
  add_dependencies(cosim_fuzz_targets fuzz_${name}_replay)
  target_link_libraries(fuzz_${name}_replay PRIVATE ${F_LIBS})
  target_include_directories(fuzz_${name}_replay PRIVATE ${F_INCLUDES})
  if(F_DEPENDS)
    add_dependencies(fuzz_${name}_replay ${F_DEPENDS})
  endif()
  add_test(NAME fuzz_regressions.${name}
           COMMAND fuzz_${name}_replay ${_regressions} ${_seeds_${name}})
  if(COSIM_BUILD_FUZZERS)
    add_executable(fuzz_${name} ${F_SOURCES})
    target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS})
    target_include_directories(fuzz_${name} PRIVATE ${F_INCLUDES})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(cosim_fuzz_targets fuzz_${name})
    if(F_DEPENDS)
      add_dependencies(fuzz_${name} ${F_DEPENDS})
    endif()
    add_test(NAME fuzz.${name}
             COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:fuzz_${name}> -DNAME=${name}
                     -DCORPUS=${CMAKE_CURRENT_BINARY_DIR}/corpus/${name} -DSECONDS=${COSIM_FUZZ_SECONDS}
                     "-DSEEDS=${_regressions};${_seeds_${name}}"
                     -DCRASH_DIR=${CMAKE_CURRENT_BINARY_DIR}/crashes/${name}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 900)
  endif()
endfunction()

_cosim_fuzz_target(scenario_loader SOURCES scenario_loader_fuzz.cpp LIBS cosim::scenario)
_cosim_fuzz_target(firmware_file SOURCES firmware_file_fuzz.cpp LIBS cosim::lockstep cosim::profile DEPENDS avr_fixtures)
_cosim_fuzz_target(serial_commands SOURCES serial_commands_fuzz.cpp "${_fw_dir}/src/command_parser.cpp"
                   INCLUDES "${_fw_dir}")
