# `cosim run` as CI systems use it: the built binary on real scenario files,
# checked by its exit code (0 pass, 1 an expectation failed, 2 invalid input,
# 3 the firmware broke) and its JUnit/JSON files.
set(_check "${CMAKE_CURRENT_SOURCE_DIR}/check_run.cmake")
set(_out "${CMAKE_CURRENT_BINARY_DIR}/out")
set(_data "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(_scenarios "${PROJECT_SOURCE_DIR}/scenarios")

# The paper set, every file, with its own expectations. A file may carry a
# line "# ci-args: ..." with extra arguments for CI (e.g. a shorter --duration
# for a firmware run; model runs take well under a second in full), and
# "# ci-status: pending" while the firmware work it depends on is unfinished
# (the test is then registered but disabled: ctest lists it as not run).
# The examples (scenarios/examples, the README's reference) run the same way.
file(GLOB _paper CONFIGURE_DEPENDS "${_scenarios}/paper/*.yaml" "${_scenarios}/examples/*.yaml")
foreach(file IN LISTS _paper)
  get_filename_component(set "${file}" DIRECTORY)
  get_filename_component(set "${set}" NAME)
  get_filename_component(stem "${file}" NAME_WE)
  set(name ${set}.${stem})
  file(STRINGS "${file}" _ci REGEX "^# ci-args: ")
  string(REPLACE "# ci-args: " "" _ci "${_ci}")
  separate_arguments(_ci UNIX_COMMAND "${_ci}")
  string(REPLACE ";" "\\;" _ci "${_ci}")
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${file} -DOUT=${_out}/${set}/${stem}
                   -DEXPECT_RC=0 "-DARGS=${_ci}" -DEXPECT_FILE=${_out}/${set}/${stem}/${stem}.junit.xml -P ${_check})
  set_tests_properties(${name} PROPERTIES LABELS "${set}" TIMEOUT 600)
  file(STRINGS "${file}" _pending REGEX "^# ci-status: pending")
  if(_pending)
    set_tests_properties(${name} PROPERTIES DISABLED TRUE)
  endif()
endforeach()

# A deliberately wrong expectation: exit 1, and the JUnit failure names it.
add_test(NAME cli.wrong_expectation_exits_1
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_data}/wrong_expectation.yaml
                 -DOUT=${_out}/wrong_expectation -DEXPECT_RC=1
                 "-DEXPECT_OUTPUT=FAIL            deliberately wrong overshoot below 1 %: overshoot 8.651 %, expected < 1 %"
                 -DEXPECT_FILE=${_out}/wrong_expectation/wrong_expectation.junit.xml
                 "-DEXPECT_IN_FILE=<failure message=\"deliberately wrong overshoot below 1 %: overshoot 8.651 %, expected &lt; 1 %\">"
                 -P ${_check})

# Invalid input: exit 2 with file:line:column, nothing written.
add_test(NAME cli.invalid_input_exits_2
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_data}/bad_unit.yaml
                 -DOUT=${_out}/bad_unit -DEXPECT_RC=2
                 "-DEXPECT_OUTPUT=bad_unit.yaml:6:11: expected a time (s, ms, us, ns, min) for `duration`, got a length `10 cm`"
                 -DEXPECT_NO_FILE=${_out}/bad_unit/bad_unit.junit.xml -P ${_check})

# A firmware that crashes: exit 3, with the JUnit error testcase.
add_test(NAME cli.crashing_firmware_exits_3
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_data}/crashing_firmware.yaml
                 -DOUT=${_out}/crashing_firmware -DEXPECT_RC=3
                 -DEXPECT_FILE=${_out}/crashing_firmware/crashing_firmware.junit.xml
                 "-DEXPECT_IN_FILE=<error type=\"crashed\"" -P ${_check})

# --junit/--json put the reports where CI wants them.
add_test(NAME cli.report_paths
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_scenarios}/paper/series_cascade_falls.yaml
                 -DOUT=${_out}/report_paths -DEXPECT_RC=0
                 "-DARGS=--junit\\;${_out}/report_paths/ci/report.xml\\;--json\\;${_out}/report_paths/ci/summary.json"
                 -DEXPECT_FILE=${_out}/report_paths/ci/summary.json "-DEXPECT_IN_FILE=\"time_to_fall_s\": 0.918"
                 -P ${_check})

# A sweep writes one CSV per value and summarises all runs in one JSON.
add_test(NAME cli.sweep_writes_each_run
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_scenarios}/examples/sweep.yaml
                 -DOUT=${_out}/sweep -DEXPECT_RC=0 "-DARGS=--jobs\\;2"
                 -DEXPECT_FILE=${_out}/sweep/sweep-pole_mass_kg=0.05.csv -P ${_check})

# Without matplotlib (no usable interpreter) --plot says why and the run still passes.
add_test(NAME cli.plot_without_matplotlib
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_scenarios}/paper/series_cascade_falls.yaml
                 -DOUT=${_out}/no_matplotlib -DEXPECT_RC=0 "-DARGS=--plot" "-DENV=COSIM_PYTHON=/nonexistent/python3"
                 "-DEXPECT_OUTPUT=cosim: --plot: plotting needs python3 with matplotlib (Debian: python3-matplotlib); no figure written"
                 -DEXPECT_NO_FILE=${_out}/no_matplotlib/series_cascade_falls.png -P ${_check})

# Same scenario and seed: byte-identical files (CSV, JUnit, JSON, PNG).
add_test(NAME cli.outputs_are_deterministic
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_scenarios}/paper/fig05_07_step_10cm.yaml
                 -DOUT=${_out}/deterministic -P ${CMAKE_CURRENT_SOURCE_DIR}/check_deterministic.cmake)

# cmake --install into a temporary prefix; the installed cosim, from PATH, runs a scenario.
add_test(NAME cli.installed_cosim_runs_a_scenario
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install-prefix
                 -DSCENARIO=${_scenarios}/paper/fig05_07_step_10cm.yaml -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)

# A firmware sweep in parallel threads gives exactly what it gives run by run.
add_test(NAME cli.parallel_sweep_equals_serial
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_data}/firmware_sweep.yaml
                 -DOUT=${_out}/parallel_sweep -P ${CMAKE_CURRENT_SOURCE_DIR}/check_parallel_equals_serial.cmake)

# A bad command-line value is invalid input too: exit 2, one line naming it.
add_test(NAME cli.bad_duration_exits_2
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_scenarios}/paper/series_cascade_falls.yaml
                 -DOUT=${_out}/bad_duration -DEXPECT_RC=2 "-DARGS=--duration\\;-1"
                 "-DEXPECT_OUTPUT=--duration: expected a number of seconds > 0, got `-1`"
                 -DEXPECT_NO_FILE=${_out}/bad_duration/series_cascade_falls.junit.xml -P ${_check})
add_test(NAME cli.missing_scenario_exits_2
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_data}/no_such_file.yaml
                 -DOUT=${_out}/missing -DEXPECT_RC=2 "-DEXPECT_OUTPUT=scenario: File does not exist: ${_data}/no_such_file.yaml"
                 -P ${_check})

# Bounded memory: an hour at 100 us samples (36 million) in a 1 GB address
# space. The verdict reads the samples as they are made; keeping them took
# 272 B each (bad_alloc).
add_test(NAME cli.long_run_in_bounded_memory
         COMMAND sh -c "ulimit -v 1048576 && exec \"$0\" run \"$1\" --out \"$2\" --quiet"
                 $<TARGET_FILE:cosim> ${_data}/long_model_run.yaml ${_out}/long_model_run)
set_tests_properties(cli.long_run_in_bounded_memory PROPERTIES TIMEOUT 600)

# SIGINT/SIGTERM: the run stops at its next sync point with every file
# complete, JSON and JUnit say `interrupted`, exit 128 + the signal.
set(_interrupt "${CMAKE_CURRENT_SOURCE_DIR}/check_interrupt.sh")
add_test(NAME cli.sigint_stops_a_model_run
         COMMAND sh ${_interrupt} $<TARGET_FILE:cosim> ${_data}/interruptible_model_run.yaml
                 ${_out}/interrupt_model INT 130)
add_test(NAME cli.sigterm_stops_a_firmware_run
         COMMAND sh ${_interrupt} $<TARGET_FILE:cosim> ${_data}/interruptible_firmware_run.yaml
                 ${_out}/interrupt_firmware TERM 143)
add_test(NAME cli.sigterm_stops_every_sweep_run
         COMMAND sh ${_interrupt} $<TARGET_FILE:cosim> ${_data}/interruptible_sweep.yaml
                 ${_out}/interrupt_sweep TERM 143 --jobs 3)
set_tests_properties(cli.sigint_stops_a_model_run cli.sigterm_stops_a_firmware_run cli.sigterm_stops_every_sweep_run
                     PROPERTIES TIMEOUT 120)

# A report path that cannot be renamed into (an existing directory): exit 2
# and no <dir>.partial beside it.
file(MAKE_DIRECTORY ${_out}/junit_is_a_directory)
add_test(NAME cli.junit_on_a_directory_leaves_no_partial
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_scenarios}/paper/series_cascade_falls.yaml
                 -DOUT=${_out}/junit_on_directory -DEXPECT_RC=2 "-DARGS=--junit;${_out}/junit_is_a_directory"
                 -DEXPECT_NO_FILE=${_out}/junit_is_a_directory.partial -P ${_check})

# Stale outputs: a VCD and an ISR profile from an earlier run with other
# flags, and a partial CSV from a killed one, are gone after the next run.
add_test(NAME cli.stale_outputs_are_removed
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim>
                 -DSCENARIO=${_scenarios}/firmware/release_table3_gains.yaml -DOUT=${_out}/stale_outputs
                 "-DARGS1=--duration;0.2;--vcd;--profile" "-DARGS2=--duration;0.2"
                 "-DSTALE=release_table3_gains.vcd;release_table3_gains.profile.json"
                 -DFRESH=release_table3_gains.csv -P ${CMAKE_CURRENT_SOURCE_DIR}/check_stale.cmake)

# Bounded memory, serial: a minute of a 1 Mbaud flood in a 96 MB address
# space (the serial log streamed, the verdict reading lines as they come).
add_test(NAME cli.uart_flood_in_bounded_memory
         COMMAND sh -c "ulimit -v 98304 && exec \"$0\" run \"$1\" --out \"$2\" --quiet"
                 $<TARGET_FILE:cosim> ${_data}/uart_flood.yaml ${_out}/uart_flood)
set_tests_properties(cli.uart_flood_in_bounded_memory PROPERTIES TIMEOUT 300)
