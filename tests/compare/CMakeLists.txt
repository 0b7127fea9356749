# cosim::compare: each comparison kind on hand-written run files (GoogleTest),
# then `cosim compare` / `cosim run --baseline[-firmware]` on real runs of the
# paper firmware and its gain variant (firmware/pendulum/CMakeLists.txt).
file(GLOB _tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
add_executable(compare_tests ${_tests})
target_link_libraries(compare_tests PRIVATE cosim::compare cosim::scenario cosim_test_support GTest::gtest_main)
add_dependencies(compare_tests avr_fixtures)  # compare_section_test loads fixture ELFs
gtest_discover_tests(compare_tests DISCOVERY_TIMEOUT 60)
# firmware_size_test checks the ELF reader's sizes against avr-size's.
find_program(AVR_SIZE avr-size REQUIRED)
target_compile_definitions(compare_tests PRIVATE COSIM_TEST_AVR_SIZE="${AVR_SIZE}")

if(NOT TARGET pendulum_firmware_kp27)
  return()
endif()
set(_check "${CMAKE_CURRENT_SOURCE_DIR}/expect_command.cmake")
set(_out "${CMAKE_CURRENT_BINARY_DIR}/out")
set(_scenario "${CMAKE_CURRENT_SOURCE_DIR}/data/gain_compare.yaml")
set(_fw "${CMAKE_BINARY_DIR}/firmware/pendulum")
set(_cosim $<TARGET_FILE:cosim>)

# The two builds' runs, once for the tests that compare them.
add_test(NAME compare.run_paper_firmware
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_cosim};run;${_scenario};--out;${_out}/paper;--quiet"
                 -DEXPECT_RC=0 -P ${_check})
add_test(NAME compare.run_kp27_firmware
         COMMAND ${CMAKE_COMMAND}
                 "-DCOMMAND=${_cosim};run;${_scenario};--out;${_out}/kp27;--quiet;--firmware;${_fw}/pendulum_firmware_kp27.elf"
                 -DEXPECT_RC=0 -P ${_check})
set_tests_properties(compare.run_paper_firmware PROPERTIES FIXTURES_SETUP compare_paper_run TIMEOUT 300)
set_tests_properties(compare.run_kp27_firmware PROPERTIES FIXTURES_SETUP compare_kp27_run TIMEOUT 300)

# One gain apart: exit 1, the divergence time and the changed metrics named.
add_test(NAME compare.gain_change_diverges
         COMMAND ${CMAKE_COMMAND}
                 "-DCOMMAND=${_cosim};compare;${_out}/paper;${_out}/kp27;--scenario;${_scenario};--plot"
                 -DEXPECT_RC=1 "-DEXPECT_OUTPUT=divergence      at t = "
                 "-DEXPECT_ALSO=the recorded signals at t = ;signal          theta_deg: max ;metric          control_effort_n_s: ;beyond 1 %)  EXCEEDED;comparison      beyond tolerance (exit 1)"
                 "-DEXPECT_FILE=${_out}/kp27/gain_compare.compare.json;${_out}/kp27/gain_compare.compare.junit.xml;${_out}/kp27/gain_compare.compare.png"
                 -P ${_check})
set_tests_properties(compare.gain_change_diverges PROPERTIES FIXTURES_REQUIRED "compare_paper_run;compare_kp27_run")

# --baseline DIR: the same comparison after a run, in one command.
add_test(NAME compare.run_against_baseline_dir
         COMMAND ${CMAKE_COMMAND}
                 "-DCOMMAND=${_cosim};run;${_scenario};--out;${_out}/kp27_vs_paper;--quiet;--firmware;${_fw}/pendulum_firmware_kp27.elf;--baseline;${_out}/paper"
                 -DEXPECT_RC=1 "-DEXPECT_OUTPUT=divergence      at t = "
                 "-DEXPECT_ALSO=verdict         all expectations hold (exit 0);comparison      beyond tolerance (exit 1)"
                 -P ${_check})
set_tests_properties(compare.run_against_baseline_dir PROPERTIES FIXTURES_REQUIRED compare_paper_run TIMEOUT 300)

# Two identical builds (kp given again through -D), both run by one command
# with --profile: no difference at all, ISR timing included.
add_test(NAME compare.identical_builds_no_difference
         COMMAND ${CMAKE_COMMAND}
                 "-DCOMMAND=${_cosim};run;${_scenario};--out;${_out}/same;--quiet;--profile;--firmware;${_fw}/pendulum_firmware_same_kp.elf;--baseline-firmware;${_fw}/pendulum_firmware.elf"
                 -DEXPECT_RC=0 "-DEXPECT_OUTPUT= 0 differ, 0 beyond tolerance"
                 "-DEXPECT_ALSO=size            flash: identical;profile         loop jitter: identical;comparison      within every tolerance (exit 0)"
                 "-DEXPECT_FILE=${_out}/same/baseline/gain_compare.json;${_out}/same/gain_compare.compare.junit.xml"
                 -P ${_check})
set_tests_properties(compare.identical_builds_no_difference PROPERTIES TIMEOUT 600)

# Bad input: exit 2, one line naming the file and the value.
add_test(NAME compare.missing_dir_exits_2
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_cosim};compare;${_out}/nowhere;${_out}/paper" -DEXPECT_RC=2
                 "-DEXPECT_OUTPUT=${_out}/nowhere: expected a run's output directory, got nothing at this path"
                 -P ${_check})
add_test(NAME compare.bad_compare_section_exits_2
         COMMAND ${CMAKE_COMMAND}
                 "-DCOMMAND=${_cosim};compare;${_out}/paper;${_out}/paper;--scenario;${CMAKE_CURRENT_SOURCE_DIR}/data/bad_compare.yaml"
                 -DEXPECT_RC=2
                 "-DEXPECT_OUTPUT=bad_compare.yaml:6:24: expected an angle (rad, mrad, deg, rev) for `compare.signals.theta_deg`, got a length `2 cm`"
                 -P ${_check})
set_tests_properties(compare.bad_compare_section_exits_2 PROPERTIES FIXTURES_REQUIRED compare_paper_run)
add_test(NAME compare.bad_firmware_override_exits_2
         COMMAND ${CMAKE_COMMAND}
                 "-DCOMMAND=${_cosim};run;${_scenario};--out;${_out}/bad_fw;--firmware;${_out}/no_such.elf" -DEXPECT_RC=2
                 "-DEXPECT_OUTPUT=--firmware: expected an existing firmware file (ELF or HEX), got `${_out}/no_such.elf`"
                 -P ${_check})
add_test(NAME compare.sweep_baseline_exits_2
         COMMAND ${CMAKE_COMMAND}
                 "-DCOMMAND=${_cosim};run;${PROJECT_SOURCE_DIR}/scenarios/examples/sweep.yaml;--out;${_out}/sweep;--baseline;${_out}/paper"
                 -DEXPECT_RC=2 "-DEXPECT_OUTPUT=cosim: --baseline and --baseline-firmware compare one run, not a sweep"
                 -P ${_check})
