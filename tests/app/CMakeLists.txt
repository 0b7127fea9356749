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
# The examples (scenarios/examples, the README's reference) and the rig's limits
# (scenarios/limits, the README's "Rig limits") run the same way.
file(GLOB _paper CONFIGURE_DEPENDS "${_scenarios}/paper/*.yaml" "${_scenarios}/examples/*.yaml"
     "${_scenarios}/limits/*.yaml")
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

# Wiring: a firmware scenario must say where its rig is wired (exit 2 names
# what is missing); a wired output the firmware never drives is a warning in
# the summary and the JSON notes, and the run still passes.
add_test(NAME cli.wiring_missing_exits_2
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_data}/wiring_missing.yaml
                 -DOUT=${_out}/wiring_missing -DEXPECT_RC=2
                 "-DEXPECT_OUTPUT=wiring_missing.yaml:2:1: expected a `wiring` section naming the pin of every rig signal (encoder_a, encoder_b, motor_ena, motor_in1, motor_in2, sonar_trig, sonar_echo), or `wiring: default`"
                 -DEXPECT_NO_FILE=${_out}/wiring_missing/wiring_missing.junit.xml -P ${_check})
add_test(NAME cli.wiring_warning_in_summary_and_json
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_data}/one_way_drive.yaml
                 -DOUT=${_out}/one_way_drive -DEXPECT_RC=0
                 "-DEXPECT_OUTPUT=note            wiring: motor_in2 (pin 23, PA1) is never driven: the firmware never set DDRA bit 1"
                 -DEXPECT_FILE=${_out}/one_way_drive/one_way_drive.json
                 "-DEXPECT_IN_FILE=\"notes\": [\"wiring: motor_in2 (pin 23, PA1) is never driven" -P ${_check})

# A firmware that crashes: exit 3, with the JUnit error testcase.
add_test(NAME cli.crashing_firmware_exits_3
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_data}/crashing_firmware.yaml
                 -DOUT=${_out}/crashing_firmware -DEXPECT_RC=3
                 -DEXPECT_FILE=${_out}/crashing_firmware/crashing_firmware.junit.xml
                 "-DEXPECT_IN_FILE=<error type=\"crashed\"" -P ${_check})

# The same crash from the HEX, which has no symbols: the summary gives the
# PC once (it said "PC 0x007fc 0x007fc").
add_test(NAME cli.crash_in_a_hex_names_its_pc_once
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_data}/crashing_hex.yaml
                 -DOUT=${_out}/crashing_hex -DEXPECT_RC=3
                 "-DEXPECT_OUTPUT=(t = 0.200783 s), PC 0x007fc\n" -P ${_check})

# A watchdog reset the scenario does not expect breaks the run: exit 3 and a
# JUnit error; expected (`outcome: watchdog_reset`), the expectations decide.
add_test(NAME cli.unexpected_watchdog_reset_exits_3
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_data}/watchdog_unexpected.yaml
                 -DOUT=${_out}/watchdog_unexpected -DEXPECT_RC=3
                 "-DEXPECT_OUTPUT=outcome         watchdog_reset: the watchdog reset the MCU"
                 -DEXPECT_FILE=${_out}/watchdog_unexpected/watchdog_unexpected.junit.xml
                 "-DEXPECT_IN_FILE=<error type=\"watchdog_reset\"" -P ${_check})
add_test(NAME cli.expected_watchdog_reset_exits_0
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_data}/watchdog_expected.yaml
                 -DOUT=${_out}/watchdog_expected -DEXPECT_RC=0
                 "-DEXPECT_OUTPUT=PASS            the watchdog bites: outcome watchdog_reset"
                 -DEXPECT_FILE=${_out}/watchdog_expected/watchdog_expected.junit.xml -P ${_check})
# Interrupt-driven firmware with an empty main loop is not hung.
add_test(NAME cli.isr_only_firmware_is_not_hung
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_data}/isr_only_loop.yaml
                 -DOUT=${_out}/isr_only_loop -DEXPECT_RC=0 "-DEXPECT_OUTPUT=outcome         completed: reached the end time"
                 -P ${_check})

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
                 -DEXPECT_FILE=${_out}/sweep/sweep-3-pole_mass_kg=0.05.csv -P ${_check})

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
# cmake --install writes install_manifest.txt into the build tree: one install at a time.
set_tests_properties(cli.installed_cosim_runs_a_scenario PROPERTIES RESOURCE_LOCK cmake_install)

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

# Issue 14: one taxonomy for bad input, from every subcommand: exit 2 with one
# line naming the file and the value; 3 only for what the firmware did.
set(_command "${CMAKE_CURRENT_SOURCE_DIR}/check_command.cmake")
set(_bad "${_out}/bad_input")
set(_fixture_elf "${PROJECT_BINARY_DIR}/firmware/fixtures/hello/fixture_hello.elf")
set(_cosim_run "$<TARGET_FILE:cosim>\\;run\\;--quiet")
set(_cascade "${_scenarios}/paper/series_cascade_falls.yaml")
# A truncated ELF passes the loader's header check; each run of the sweep fails to load it.
add_test(NAME cli.truncated_elf_in_a_sweep_exits_2
         COMMAND ${CMAKE_COMMAND} -DCLEAN=${_bad}/truncated "-DTRUNCATE=${_fixture_elf}\\;${_bad}/truncated/cut.elf\\;600"
                 "-DCOMMAND=${_cosim_run}\\;${_data}/bad_firmware_sweep.yaml\\;--out\\;${_bad}/truncated/out"
                 -DENV=BAD_FIRMWARE=${_bad}/truncated/cut.elf -DEXPECT_RC=2 "-DEXPECT_OUTPUT=${_bad}/truncated/cut.elf: "
                 -DEXPECT_NO_FILE=${_bad}/truncated/out/bad_firmware_sweep.json -P ${_command})
add_test(NAME cli.exec_truncated_elf_exits_2
         COMMAND ${CMAKE_COMMAND} -DCLEAN=${_bad}/exec_truncated "-DTRUNCATE=${_fixture_elf}\\;${_bad}/exec_truncated/cut.elf\\;600"
                 "-DCOMMAND=$<TARGET_FILE:cosim>\\;exec\\;${_bad}/exec_truncated/cut.elf" -DEXPECT_RC=2
                 "-DEXPECT_OUTPUT=${_bad}/exec_truncated/cut.elf: " -P ${_command})
# Corrupt HEX files: refused whole, before anything runs, naming file:line (run and exec).
foreach(hex bad_checksum garbage_record outside_flash half_file)
  set(_file ${_data}/hex/${hex}.hex)
  if(hex STREQUAL "bad_checksum")
    set(_why "${_file}:4: expected checksum 0xC0, got 0x00 `:10003000000000000000000...`")
  elseif(hex STREQUAL "garbage_record")
    set(_why "${_file}:3: expected a record starting with `:`, got `GARBAGE`")
  elseif(hex STREQUAL "outside_flash")
    set(_why "${_file}:8: expected data inside the 0x40000 bytes of atmega2560 flash or the 0x1000 bytes of atmega2560 EEPROM at 0x810000, got 2 bytes at 0x40000..0x40001")
  else()
    set(_why "${_file}:4: expected 16 data bytes (the record's length byte), got 5 `:10003000000000000000`")
  endif()
  add_test(NAME cli.hex_${hex}_exits_2
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_cosim_run}\\;${_data}/bad_firmware_sweep.yaml\\;--out\\;${_bad}/${hex}"
                   -DENV=BAD_FIRMWARE=${_file} -DEXPECT_RC=2 "-DEXPECT_OUTPUT=${_why}"
                   -DEXPECT_NO_FILE=${_bad}/${hex}/bad_firmware_sweep.json -P ${_command})
  add_test(NAME cli.exec_hex_${hex}_exits_2
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:cosim>\\;exec\\;${_file}" -DEXPECT_RC=2
                   "-DEXPECT_OUTPUT=cosim: ${_why}" -P ${_command})
endforeach()
# Output paths and resources: --out under a regular file or on /proc, a write that fails (full disk).
add_test(NAME cli.out_under_a_regular_file_exits_2
         COMMAND ${CMAKE_COMMAND} -DCLEAN=${_bad}/regular -DMAKE_FILE=${_bad}/regular/file
                 "-DCOMMAND=${_cosim_run}\\;${_cascade}\\;--out\\;${_bad}/regular/file/out" -DEXPECT_RC=2
                 "-DEXPECT_OUTPUT=${_bad}/regular/file/out" -P ${_command})
add_test(NAME cli.out_on_proc_exits_2
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_cosim_run}\\;${_cascade}\\;--out\\;/proc/cosim-test-out" -DEXPECT_RC=2
                 "-DEXPECT_OUTPUT=/proc/cosim-test-out" -P ${_command})
add_test(NAME cli.failed_write_exits_2
         COMMAND ${CMAKE_COMMAND} -DCLEAN=${_bad}/full_disk "-DLIMITS=-f\\;8"
                 "-DCOMMAND=${_cosim_run}\\;${_cascade}\\;--out\\;${_bad}/full_disk" -DEXPECT_RC=2
                 "-DEXPECT_OUTPUT=${_bad}/full_disk/series_cascade_falls.csv: write failed (File too large)"
                 -P ${_command})
# --duration has the scenario's cap (24 h) instead of failing to allocate.
add_test(NAME cli.duration_above_a_day_exits_2
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_cosim_run}\\;${_data}/firmware_sweep.yaml\\;--out\\;${_bad}/long\\;--duration\\;100000"
                 -DEXPECT_RC=2 "-DEXPECT_OUTPUT=--duration: expected at most 86400 s (24 h), got `100000`" -P ${_command})
# Seeds: nothing outside 0..2^64-1 is wrapped or clamped.
foreach(seed -1 18446744073709551616 12345678901234567890123)
  add_test(NAME cli.seed_${seed}_exits_2
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_cosim_run}\\;${_cascade}\\;--out\\;${_bad}/seed\\;--seed\\;${seed}"
                   -DEXPECT_RC=2
                   "-DEXPECT_OUTPUT=--seed: expected a whole number from 0 to 18446744073709551615, got `${seed}`"
                   -P ${_command})
endforeach()
# Sweep labels unique by construction: colliding and duplicate values, serial and parallel.
foreach(jobs 1 default)
  set(_dir ${_bad}/colliding_${jobs})
  set(_args "${_cosim_run}\\;${_data}/colliding_sweep.yaml\\;--out\\;${_dir}")
  if(jobs STREQUAL "1")
    set(_args "${_args}\\;--jobs\\;1")
  endif()
  add_test(NAME cli.sweep_labels_unique_jobs_${jobs}
           COMMAND ${CMAKE_COMMAND} -DCLEAN=${_dir} "-DCOMMAND=${_args}" -DEXPECT_RC=0
                   "-DEXPECT_FILES=${_dir}/colliding_sweep-1-kp_angle=204.26.csv\\;${_dir}/colliding_sweep-2-kp_angle=204.3.csv\\;${_dir}/colliding_sweep-3-kp_angle=204.26.csv"
                   -P ${_command})
endforeach()
# Names go into JSON and JUnit: not UTF-8 is invalid input, at its line and column.
add_test(NAME cli.non_utf8_name_exits_2
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_cosim_run}\\;${_data}/non_utf8_name.yaml\\;--out\\;${_bad}/non_utf8"
                 -DEXPECT_RC=2 "-DEXPECT_OUTPUT=non_utf8_name.yaml:2:10: expected UTF-8 text, got the byte 0xE9"
                 -DEXPECT_NO_FILE=${_bad}/non_utf8/non_utf8_name.json -P ${_command})
add_test(NAME cli.empty_scenario_exits_2
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_cosim_run}\\;${_data}/empty.yaml\\;--out\\;${_bad}/empty" -DEXPECT_RC=2
                 "-DEXPECT_OUTPUT=empty.yaml:1:1: expected a map of scenario fields (name, duration, ...), got an empty file"
                 -P ${_command})
# A 50 MB expectation list: refused within 10 s and 1 GB of address space.
add_test(NAME cli.huge_scenario_exits_2_fast
         COMMAND ${CMAKE_COMMAND} -DCLEAN=${_bad}/huge "-DHUGE_SCENARIO=${_bad}/huge/huge.yaml\\;${_data}/model_head.yaml\\;50"
                 "-DLIMITS=-v\\;1000000" -DTIMEOUT=10
                 "-DCOMMAND=${_cosim_run}\\;${_bad}/huge/huge.yaml\\;--out\\;${_bad}/huge/out" -DEXPECT_RC=2
                 "-DEXPECT_OUTPUT=huge.yaml:1:1: expected a scenario file of at most 1048576 bytes, got 50790640 bytes"
                 -P ${_command})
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

# An address-space limit (ulimit -v) cannot hold a sanitizer's shadow memory:
# these three run in the release build only.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=address")
  set_tests_properties(cli.huge_scenario_exits_2_fast cli.long_run_in_bounded_memory cli.uart_flood_in_bounded_memory
                       PROPERTIES DISABLED TRUE)
endif()

# End stops: a `max_end_stop_hits` expectation fails with the hit's time
# (a model run counts the cart crossing a track end); without one, a run
# that hit a stop still says so after its PASS lines.
add_test(NAME cli.end_stop_hits_fail_the_expectation
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_data}/end_stop_model.yaml
                 -DOUT=${_out}/end_stop_model -DEXPECT_RC=1
                 "-DEXPECT_OUTPUT=FAIL            never at a stop: 1 end-stop hit, expected at most 0; first at 0.4500 s (far stop, 1 m/s)"
                 -DEXPECT_FILE=${_out}/end_stop_model/end_stop_model.json
                 "-DEXPECT_IN_FILE=\"end_stop_hits\": {\"count\": 1, \"first\": [{\"t_s\": 0.45" -P ${_check})
add_test(NAME cli.unchecked_end_stop_hits_are_noted
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_data}/end_stop_unchecked.yaml
                 -DOUT=${_out}/end_stop_unchecked -DEXPECT_RC=0
                 "-DEXPECT_OUTPUT=NOTE            1 end-stop hit, first at 0.4500 s (far stop, 1 m/s); no expectation checks them (max_end_stop_hits)"
                 -DEXPECT_FILE=${_out}/end_stop_unchecked/end_stop_unchecked.junit.xml
                 "-DEXPECT_IN_FILE=<property name=\"end_stop_hits\" value=\"1\"/>" -P ${_check})
# A sonar pinged every 10 ms: the run notes the pings sooner than the 60 ms
# echo cycle; with a lockout, also the pings that got no echo.
add_test(NAME cli.fast_sonar_pings_are_noted
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_data}/fast_ping.yaml
                 -DOUT=${_out}/fast_ping -DEXPECT_RC=0
                 "-DEXPECT_OUTPUT=note            sonar pinged 99 times sooner than its 60 ms echo cycle (shortest interval 9.21 ms); 0 pings got no echo"
                 -DEXPECT_FILE=${_out}/fast_ping/fast_ping.json "-DEXPECT_IN_FILE=\"notes\": [\"sonar pinged " -P ${_check})
add_test(NAME cli.sonar_lockout_leaves_fast_pings_unanswered
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_data}/fast_ping_lockout.yaml
                 -DOUT=${_out}/fast_ping_lockout -DEXPECT_RC=0
                 "-DEXPECT_OUTPUT=sonar           16 echoes, 0 triggers ignored while busy, 84 sooner than its 60 ms echo cycle"
                 -DEXPECT_FILE=${_out}/fast_ping_lockout/fast_ping_lockout.json
                 "-DEXPECT_IN_FILE=84 pings got no echo (0 while ECHO was high, 84 inside the lockout)" -P ${_check})

# Issue 16: rig files and `cosim describe`. A scenario on the shipped rig
# file runs; describe names each value's source; a rig file's own error and
# an unknown subject exit 2 with one line naming the file and the value.
add_test(NAME cli.rig_file_scenario_runs
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_data}/rig_file_scenario.yaml
                 -DOUT=${_out}/rig_file_scenario -DEXPECT_RC=0
                 -DEXPECT_FILE=${_out}/rig_file_scenario/rig_file_scenario.junit.xml -P ${_check})
add_test(NAME cli.describe_rig_preset
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:cosim>\\;describe\\;rig" -DEXPECT_RC=0
                 "-DEXPECT_OUTPUT=effective_cart_mass                1.8009 kg" -P ${_command})
add_test(NAME cli.describe_names_each_source
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:cosim>\\;describe\\;${_data}/rig_file_scenario.yaml"
                 -DEXPECT_RC=0
                 "-DEXPECT_OUTPUT=plant.cart_mass                    0.8 kg                 override ${_data}/rig_file_scenario.yaml\n  plant.pole_mass                    0.0374 kg              file ${PROJECT_SOURCE_DIR}/scenarios/rigs/rig.yaml"
                 -P ${_command})
add_test(NAME cli.describe_json
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:cosim>\\;describe\\;fig12_heavy\\;--json" -DEXPECT_RC=0
                 "-DEXPECT_OUTPUT=plant.pole_mass\", \"value\": 0.6, \"unit\": \"kg\", \"source\": \"preset fig12_heavy\"}" -P ${_command})
add_test(NAME cli.describe_bad_rig_file_exits_2
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:cosim>\\;describe\\;${_data}/bad_rig_scenario.yaml"
                 -DEXPECT_RC=2
                 "-DEXPECT_OUTPUT=bad_rig.yaml:21:18: expected a length (m, cm, mm, um) for `plant.pulley_radius`, got a time `6.37 ms`"
                 -P ${_command})
add_test(NAME cli.run_bad_rig_file_exits_2
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_data}/bad_rig_scenario.yaml
                 -DOUT=${_out}/bad_rig_scenario -DEXPECT_RC=2
                 "-DEXPECT_OUTPUT=bad_rig.yaml:21:18: expected a length (m, cm, mm, um) for `plant.pulley_radius`"
                 -DEXPECT_NO_FILE=${_out}/bad_rig_scenario/bad_rig_scenario.junit.xml -P ${_check})
add_test(NAME cli.describe_unknown_subject_exits_2
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:cosim>\\;describe\\;no_such_rig" -DEXPECT_RC=2
                 "-DEXPECT_OUTPUT=describe: expected a preset (table1, rig, fig12_heavy), a rig file or a scenario file, got `no_such_rig` (no such file)"
                 -P ${_command})

# Issue 16: which cosim made a report, in the three places it is named:
# --version, the JSON summary and the JUnit properties.
add_test(NAME cli.version_flag
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:cosim>\\;--version" -DEXPECT_RC=0
                 "-DEXPECT_OUTPUT=cosim ${PROJECT_VERSION} (git " -P ${_command})
add_test(NAME cli.json_names_the_version
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_scenarios}/paper/series_cascade_falls.yaml
                 -DOUT=${_out}/version_json -DEXPECT_RC=0 -DEXPECT_FILE=${_out}/version_json/series_cascade_falls.json
                 "-DEXPECT_IN_FILE=\"cosim_version\": {\"version\": \"${PROJECT_VERSION}\", \"git_commit\": " -P ${_check})
add_test(NAME cli.junit_names_the_version
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_scenarios}/paper/series_cascade_falls.yaml
                 -DOUT=${_out}/version_junit -DEXPECT_RC=0
                 -DEXPECT_FILE=${_out}/version_junit/series_cascade_falls.junit.xml
                 "-DEXPECT_IN_FILE=<property name=\"cosim_version\" value=\"${PROJECT_VERSION}\"/>" -P ${_check})

# cosim init: the starter files; never over an existing one (exit 2, nothing written).
set(_init ${_out}/init)
add_test(NAME cli.init_writes_the_starter_files
         COMMAND ${CMAKE_COMMAND} -DCLEAN=${_init}/fresh "-DCOMMAND=$<TARGET_FILE:cosim>\\;init\\;${_init}/fresh/repo"
                 -DEXPECT_RC=0
                 "-DEXPECT_FILES=${_init}/fresh/repo/cosim/scenarios/balance.yaml\\;${_init}/fresh/repo/cosim/rigs/my_rig.yaml\\;${_init}/fresh/repo/cosim/cosim-tests.cmake\\;${_init}/fresh/repo/cosim/ci.sh"
                 -P ${_command})
add_test(NAME cli.init_never_overwrites
         COMMAND ${CMAKE_COMMAND} -DCLEAN=${_init}/existing -DMAKE_FILE=${_init}/existing/cosim/ci.sh
                 "-DCOMMAND=$<TARGET_FILE:cosim>\\;init\\;${_init}/existing" -DEXPECT_RC=2
                 "-DEXPECT_OUTPUT=cosim: ${_init}/existing/cosim/ci.sh: expected no file here (cosim init never overwrites), got one"
                 -DEXPECT_NO_FILE=${_init}/existing/cosim/scenarios/balance.yaml -P ${_command})
# The starter as a user meets it: it validates, runs and passes; its CMake
# fragment and shell script are checked by the package test's tools.
add_test(NAME cli.init_starter_checks_and_passes
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DDIR=${_init}/starter
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_init.cmake)

# cosim check: valid files exit 0 and run nothing; a bad one exits 2 with the
# loader's file:line:column message, the others still checked.
add_test(NAME cli.check_valid_scenarios_exit_0
         COMMAND ${CMAKE_COMMAND} -DCLEAN=${_out}/check_valid
                 "-DCOMMAND=$<TARGET_FILE:cosim>\\;check\\;${_scenarios}/examples/firmware_every_section.yaml\\;${_scenarios}/examples/sweep.yaml\\;${_scenarios}/paper/fig08_release.yaml"
                 -DEXPECT_RC=0 "-DEXPECT_OUTPUT=ok              ${_scenarios}/examples/sweep.yaml (" -P ${_command})
add_test(NAME cli.check_bad_scenario_exits_2
         COMMAND ${CMAKE_COMMAND}
                 "-DCOMMAND=$<TARGET_FILE:cosim>\\;check\\;${_data}/bad_unit.yaml\\;${_scenarios}/examples/sweep.yaml"
                 -DEXPECT_RC=2
                 "-DEXPECT_OUTPUT=bad_unit.yaml:6:11: expected a time (s, ms, us, ns, min) for `duration`, got a length `10 cm`"
                 -P ${_command})
add_test(NAME cli.check_missing_firmware_exits_2
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:cosim>\\;check\\;${_data}/bad_firmware_sweep.yaml"
                 -DENV=BAD_FIRMWARE=${_data}/no_such_firmware.elf -DEXPECT_RC=2
                 "-DEXPECT_OUTPUT=expected an existing firmware file" -P ${_command})

# Issue 19: --animate. The MP4's frame count and duration are what the run's
# 2 s, 25 fps and speed 2 give (round(2 * 25 / 2) + 1 = 26 frames, 1.04 s),
# counted by ffprobe; the run's CSV, JSON and JUnit are byte-identical with
# and without it (skipped, "SKIP: no ffprobe", where ffmpeg is not installed).
set(_animate ${_data}/animate_model.yaml)
add_test(NAME cli.animate_mp4_frames_and_duration
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_animate} -DOUT=${_out}/animate
                 -DSPEED=2 -DFPS=25 -DEXPECT_FRAMES=26 -DEXPECT_DURATION_MS=1040
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_animation.cmake)
set_tests_properties(cli.animate_mp4_frames_and_duration PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP: no ffprobe" TIMEOUT 300)
# Without ffmpeg a GIF, with one line saying so; without matplotlib one line
# and no movie; the run's verdict and exit code stand either way.
add_test(NAME cli.animate_without_ffmpeg_writes_a_gif
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_animate} -DOUT=${_out}/animate_gif
                 -DEXPECT_RC=0 "-DARGS=--animate\\;--animate-speed\\;4" "-DENV=COSIM_FFMPEG=/nonexistent/ffmpeg"
                 "-DEXPECT_OUTPUT=cosim: --animate: no ffmpeg (Debian: ffmpeg) for an MP4; wrote a GIF instead"
                 -DEXPECT_FILE=${_out}/animate_gif/animate_model.gif -DEXPECT_NO_FILE=${_out}/animate_gif/animate_model.mp4
                 -P ${_check})
add_test(NAME cli.animate_without_matplotlib
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_animate} -DOUT=${_out}/animate_no_python
                 -DEXPECT_RC=0 "-DARGS=--animate" "-DENV=COSIM_PYTHON=/nonexistent/python3"
                 "-DEXPECT_OUTPUT=cosim: --animate: animating needs python3 with matplotlib (Debian: python3-matplotlib); no animation written"
                 -DEXPECT_NO_FILE=${_out}/animate_no_python/animate_model.mp4 -P ${_check})
# A sweep: one movie, every run in it (their pendulums as ghosts), named in the sidecar.
add_test(NAME cli.animate_sweep_overlays_every_run
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_scenarios}/examples/sweep.yaml
                 -DOUT=${_out}/animate_sweep -DEXPECT_RC=0
                 "-DARGS=--duration\\;2\\;--animate\\;--animate-speed\\;4\\;--jobs\\;2" "-DENV=COSIM_FFMPEG=/nonexistent/ffmpeg"
                 -DEXPECT_FILE=${_out}/animate_sweep/sweep.animation.json
                 "-DEXPECT_IN_FILE=\"label\": \"3-pole_mass_kg=0.05\", \"csv\": \"sweep-3-pole_mass_kg=0.05.csv\""
                 -P ${_check})
add_test(NAME cli.animate_speed_zero_exits_2
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_animate} -DOUT=${_out}/animate_bad_speed
                 -DEXPECT_RC=2 "-DARGS=--animate\\;--animate-speed\\;0"
                 "-DEXPECT_OUTPUT=--animate-speed: expected a number > 0 and at most 1000, got `0`"
                 -DEXPECT_NO_FILE=${_out}/animate_bad_speed/animate_model.json -P ${_check})

# Monte Carlo scale-out: the example Monte Carlo whole and as 4 GNU parallel
# shards merged (byte-identical JSON, JUnit, CSVs), its worst run alone with
# --mc-run reproducing its CSV and metrics. Skipped without GNU parallel.
add_test(NAME cli.monte_carlo_shards_merge_equal_whole
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_mc_shards.sh $<TARGET_FILE:cosim>
                 ${_scenarios}/examples/monte_carlo.yaml ${_out}/mc_shards)
set_tests_properties(cli.monte_carlo_shards_merge_equal_whole PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# The same with the paper firmware: its reports carry the ELF's sizes and the
# sensors' notes, which the shard files must keep for the merge.
add_test(NAME cli.firmware_monte_carlo_shards_merge_equal_whole
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_mc_shards.sh $<TARGET_FILE:cosim>
                 ${_data}/firmware_monte_carlo.yaml ${_out}/mc_shards_firmware)
set_tests_properties(cli.firmware_monte_carlo_shards_merge_equal_whole PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# And with a firmware unlike ours (foreign_rig: other pins, Timer1 PWM at 4 kHz,
# a Timer3-driven loop, a counter from 0 with the other sign).
add_test(NAME cli.foreign_rig_monte_carlo_shards_merge_equal_whole
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_mc_shards.sh $<TARGET_FILE:cosim>
                 ${_data}/foreign_rig_monte_carlo.yaml ${_out}/mc_shards_foreign_rig)
set_tests_properties(cli.foreign_rig_monte_carlo_shards_merge_equal_whole PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# The README's Slurm recipe, with a stand-in sbatch that runs the array here.
add_test(NAME cli.slurm_array_merge_equals_whole
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_slurm_array.sh $<TARGET_FILE:cosim>
                 ${_scenarios}/examples/monte_carlo.yaml ${PROJECT_SOURCE_DIR}/scripts/slurm_array.sh ${_out}/mc_slurm)
set_tests_properties(cli.slurm_array_merge_equals_whole PROPERTIES TIMEOUT 300)
# The same recipe on a real single-node Slurm started for the test (skipped
# when Slurm is absent, not root, or the cluster is not up within a minute).
add_test(NAME cli.slurm_single_node_merge_equals_whole
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_slurm_single_node.sh $<TARGET_FILE:cosim>
                 ${_scenarios}/examples/monte_carlo.yaml ${PROJECT_SOURCE_DIR}/scripts/slurm_array.sh ${_out}/mc_slurm_node)
set_tests_properties(cli.slurm_single_node_merge_equals_whole PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 400)
# --mc-run and --shard on what they cannot apply to: exit 2, one line naming the value.
add_test(NAME cli.mc_run_out_of_range_exits_2
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_scenarios}/examples/monte_carlo.yaml
                 -DOUT=${_out}/mc_run_range -DEXPECT_RC=2 "-DARGS=--mc-run\\;13"
                 "-DEXPECT_OUTPUT=monte_carlo.yaml: expected a run number in 1..12 for --mc-run, got 13" -P ${_check})
add_test(NAME cli.mc_run_without_monte_carlo_exits_2
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_scenarios}/examples/sweep.yaml
                 -DOUT=${_out}/mc_run_sweep -DEXPECT_RC=2 "-DARGS=--mc-run\\;2"
                 "-DEXPECT_OUTPUT=sweep.yaml: expected a `monte_carlo` section for --mc-run, got none" -P ${_check})
add_test(NAME cli.bad_shard_exits_2
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_scenarios}/examples/monte_carlo.yaml
                 -DOUT=${_out}/bad_shard -DEXPECT_RC=2 "-DARGS=--shard\\;5/4"
                 "-DEXPECT_OUTPUT=--shard: expected K/N with 1 <= K <= N, got `5/4`" -P ${_check})

# Sweeps over what is not a number: firmware files, seeds, serial text.
set(_sweep_runs "${CMAKE_CURRENT_SOURCE_DIR}/check_sweep_runs.cmake")
if(TARGET pendulum_firmware_kp27)
  # Two builds that differ in the angle kp give different runs; a build of the
  # same program (the kp written out) gives the default build's run exactly.
  add_test(NAME cli.sweep_firmware_builds
           COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_data}/firmware_build_sweep.yaml
                   -DOUT=${_out}/sweep_firmware_builds "-DARGS=--jobs\\;2" -DSAME_METRICS=0,1 -DDIFFERENT_METRICS=0,2
                   "-DEXPECT_IN_JSON=\"label\": \"3-firmware=pendulum_firmware_kp27\"" -P ${_sweep_runs})
  set_tests_properties(cli.sweep_firmware_builds PROPERTIES TIMEOUT 600)
endif()
# The sonar's and encoder's noise differ per seed; the same seed again is the same CSV.
add_test(NAME cli.sweep_seeds
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_data}/seed_sweep.yaml
                 -DOUT=${_out}/sweep_seeds "-DARGS=--jobs\\;2" -DDIFFERENT_METRICS=0,1 -DSAME_CSV=0,2
                 "-DEXPECT_IN_JSON=\"sweep_value\": \"2\"" -P ${_sweep_runs})
set_tests_properties(cli.sweep_seeds PROPERTIES TIMEOUT 600)
# The example's position kd, sent over serial: each value a different run.
add_test(NAME cli.sweep_serial_gain
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_scenarios}/examples/serial_gain_sweep.yaml
                 -DOUT=${_out}/sweep_serial_gain "-DARGS=--jobs\\;2" "-DDIFFERENT_METRICS=0,1\\;1,2"
                 "-DEXPECT_IN_JSON=\"sweep_value\": \"0.1\"" -P ${_sweep_runs})
set_tests_properties(cli.sweep_serial_gain PROPERTIES TIMEOUT 600)
# A seed sweep sharded and merged reports what it reports whole.
add_test(NAME cli.sweep_seeds_shards_merge_equal_whole
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_data}/model_seed_sweep.yaml
                 -DOUT=${_out}/sweep_seed_shards "-DEXPECT_IN_JSON=\"sweep_value\": \"8\""
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_sweep_shards.cmake)
# Misuse: exit 2, one line naming the file and what is wrong.
add_test(NAME cli.sweep_unswept_placeholder_exits_2
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_data}/unswept_placeholder.yaml
                 -DOUT=${_out}/unswept_placeholder -DEXPECT_RC=2
                 "-DEXPECT_OUTPUT=unswept_placeholder.yaml:7:31: expected no `\${value}` in `steps[0].serial_write`"
                 -DEXPECT_NO_FILE=${_out}/unswept_placeholder/unswept_placeholder.json -P ${_check})
add_test(NAME cli.sweep_missing_firmware_exits_2
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_data}/missing_swept_firmware.yaml
                 -DOUT=${_out}/missing_swept_firmware -DEXPECT_RC=2
                 "-DEXPECT_OUTPUT=expected an existing firmware file (ELF or HEX) relative to the scenario for `sweep.values[1]`, got `no_such_build.elf` (no file ${_data}/no_such_build.elf)"
                 -DEXPECT_NO_FILE=${_out}/missing_swept_firmware/missing_swept_firmware.json -P ${_check})
add_test(NAME cli.sweep_seeds_refuse_seed_option
         COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_data}/model_seed_sweep.yaml
                 -DOUT=${_out}/seed_option -DEXPECT_RC=2 "-DARGS=--seed\\;3"
                 "-DEXPECT_OUTPUT=--seed: expected none for ${_data}/model_seed_sweep.yaml, whose sweep varies the seed, got 3"
                 -P ${_check})

# Every scenario in scenarios/ gives the same exit code and byte-identical
# outputs with either execution core (the fast core and simavr's
# interpreter), with its "# ci-args" as above.
file(GLOB _every_scenario CONFIGURE_DEPENDS "${_scenarios}/*/*.yaml")
list(FILTER _every_scenario EXCLUDE REGEX "/rigs/")
foreach(file IN LISTS _every_scenario)
  get_filename_component(set "${file}" DIRECTORY)
  get_filename_component(set "${set}" NAME)
  get_filename_component(stem "${file}" NAME_WE)
  file(STRINGS "${file}" _ci REGEX "^# ci-args: ")
  string(REPLACE "# ci-args: " "" _ci "${_ci}")
  separate_arguments(_ci UNIX_COMMAND "${_ci}")
  if(_ci STREQUAL "")
    set(_ci --duration 2)  # long firmware runs: the first 2 s is a full comparison too
  endif()
  add_test(NAME cores_identical.${set}.${stem}
           COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${file}
                   -DOUT=${_out}/cores/${set}/${stem} "-DARGS=${_ci}" -P
                   ${CMAKE_CURRENT_SOURCE_DIR}/check_core_identity.cmake)
  set_tests_properties(cores_identical.${set}.${stem} PROPERTIES LABELS cores TIMEOUT 900)
endforeach()

# What watches the firmware closely, on both cores, the same files: the ISR
# profiler, on the paper firmware and on a firmware unlike ours (foreign_rig:
# its loop in a timer ISR, main() asleep); the control loop timed by
# function (--profile-loop: a cycle timer after every instruction); a
# watchdog boot loop; a firmware that crashes.
foreach(_case "fig08_profile|${_scenarios}/paper/fig08_release.yaml|--duration;2.5;--profile"
              "fig08_profile_loop|${_scenarios}/paper/fig08_release.yaml|--duration;2.5;--profile-loop;serialEventRun"
              "foreign_rig_profile|${_data}/foreign_rig_monte_carlo.yaml|--mc-run;2;--profile"
              "watchdog|${_data}/watchdog_expected.yaml|--profile"
              "crash|${_data}/crashing_firmware.yaml|--profile")
  string(REPLACE "|" ";" _case "${_case}")
  list(POP_FRONT _case _name _file)
  add_test(NAME cores_identical.watching.${_name}
           COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DSCENARIO=${_file}
                   -DOUT=${_out}/cores/watching/${_name} "-DARGS=${_case}" -P
                   ${CMAKE_CURRENT_SOURCE_DIR}/check_core_identity.cmake)
  set_tests_properties(cores_identical.watching.${_name} PROPERTIES LABELS cores TIMEOUT 900)
endforeach()
