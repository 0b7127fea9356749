# cosim_add_scenario_tests(<dir>... [LABELS <label>...] [TIMEOUT <seconds>]
#                          [FIRMWARE_DIR <dir>] [PREFIX <name prefix>] [ARGS <cosim run args>...]
#                          [BASELINE_FIRMWARE <elf|hex>] [BASELINE_DIR <dir>])
#
# Registers every scenario file (*.yaml) directly in each <dir> as one CTest
# test, named <PREFIX><file stem> (PREFIX default "cosim."), that runs
#   cosim run <file> --out <build>/cosim/<stem> --junit <build>/cosim/<stem>/<stem>.junit.xml --quiet [ARGS]
# in the current binary directory's cosim/ folder. A test passes on exit 0;
# an expectation that fails (1), invalid input (2) and a broken firmware run
# (3) fail it. FIRMWARE_DIR sets ${COSIM_FIRMWARE_DIR} for the scenarios'
# `firmware:` paths (default: the installed paper firmware's directory).
# LABELS and TIMEOUT (default 600 s) become the tests' properties; a file with
# a top-level `monte_carlo:` or `sweep:` also gets the label monte_carlo or
# sweep. New files in <dir> are picked up at the next build (CONFIGURE_DEPENDS).
#
# Baseline comparisons, one more test per single-run scenario, named
# <PREFIX><stem>.vs_baseline and labelled baseline (and LABELS):
#   BASELINE_FIRMWARE <elf>  cosim run <file> --baseline-firmware <elf>: the
#                            scenario's firmware against that build (a path
#                            relative to the binary directory), same seed
#   BASELINE_DIR <dir>       cosim run <file> --baseline <dir>/<stem>: against
#                            stored outputs (e.g. the last release's; relative
#                            to the source directory)
# A comparison fails (exit 1) when a `compare:` tolerance is exceeded; its
# JUnit has a testcase per compared quantity.
#
# Needs the PendulumCosim::cosim target (find_package(PendulumCosim)).
# TIMEOUT, LABELS and ${COSIM_FIRMWARE_DIR}, from cosim_add_scenario_tests's
# arguments (read from its scope).
macro(_cosim_scenario_test_properties test labels)
  set_tests_properties("${test}" PROPERTIES TIMEOUT "${CST_TIMEOUT}")
  if(NOT "${labels}" STREQUAL "")
    set_tests_properties("${test}" PROPERTIES LABELS "${labels}")
  endif()
  if(DEFINED CST_FIRMWARE_DIR)
    get_filename_component(_fw "${CST_FIRMWARE_DIR}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
    set_tests_properties("${test}" PROPERTIES ENVIRONMENT "COSIM_FIRMWARE_DIR=${_fw}")
  endif()
endmacro()

function(cosim_add_scenario_tests)
  cmake_parse_arguments(CST "" "TIMEOUT;FIRMWARE_DIR;PREFIX;BASELINE_FIRMWARE;BASELINE_DIR" "LABELS;ARGS" ${ARGN})
  set(_dirs ${CST_UNPARSED_ARGUMENTS})
  if(NOT _dirs)
    message(FATAL_ERROR "cosim_add_scenario_tests: expected at least one directory of scenario files, got none")
  endif()
  if(NOT TARGET PendulumCosim::cosim)
    message(FATAL_ERROR "cosim_add_scenario_tests: no PendulumCosim::cosim target (call find_package(PendulumCosim) first)")
  endif()
  if(NOT DEFINED CST_PREFIX)
    set(CST_PREFIX "cosim.")
  endif()
  if(NOT DEFINED CST_TIMEOUT)
    set(CST_TIMEOUT 600)
  endif()
  if(DEFINED CST_BASELINE_FIRMWARE AND DEFINED CST_BASELINE_DIR)
    message(FATAL_ERROR "cosim_add_scenario_tests: expected one of BASELINE_FIRMWARE and BASELINE_DIR, got both")
  endif()
  if(NOT CST_TIMEOUT MATCHES "^[0-9]+(\\.[0-9]+)?$")
    message(FATAL_ERROR "cosim_add_scenario_tests: expected TIMEOUT in seconds (a number), got `${CST_TIMEOUT}`")
  endif()
  set(_count 0)
  foreach(dir IN LISTS _dirs)
    get_filename_component(_abs_dir "${dir}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    if(NOT IS_DIRECTORY "${_abs_dir}")
      message(FATAL_ERROR "cosim_add_scenario_tests: expected a directory of scenario files, got `${dir}` (no directory ${_abs_dir})")
    endif()
    file(GLOB _files CONFIGURE_DEPENDS "${_abs_dir}/*.yaml")
    list(SORT _files)
    foreach(file IN LISTS _files)
      get_filename_component(_stem "${file}" NAME_WE)
      set(_name "${CST_PREFIX}${_stem}")
      if(TEST "${_name}")
        message(FATAL_ERROR "cosim_add_scenario_tests: two scenarios give the test name ${_name} (${file})")
      endif()
      set(_out "${CMAKE_CURRENT_BINARY_DIR}/cosim/${_stem}")
      add_test(NAME "${_name}"
               COMMAND "$<TARGET_FILE:PendulumCosim::cosim>" run "${file}" --out "${_out}"
                       --junit "${_out}/${_stem}.junit.xml" --quiet ${CST_ARGS}
               WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
      # Many runs in one file: a label of its own, and no baseline comparison
      # (cosim refuses --baseline for them).
      file(STRINGS "${file}" _many REGEX "^(monte_carlo|sweep):")
      set(_labels ${CST_LABELS})
      if(_many MATCHES "^monte_carlo:")
        list(APPEND _labels monte_carlo)
      elseif(_many MATCHES "^sweep:")
        list(APPEND _labels sweep)
      endif()
      _cosim_scenario_test_properties("${_name}" "${_labels}")
      if(NOT _many)
        set(_baseline_args "")
        if(DEFINED CST_BASELINE_FIRMWARE)
          get_filename_component(_old "${CST_BASELINE_FIRMWARE}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
          set(_baseline_args --baseline-firmware "${_old}")
        elseif(DEFINED CST_BASELINE_DIR)
          get_filename_component(_old "${CST_BASELINE_DIR}/${_stem}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
          set(_baseline_args --baseline "${_old}")
        endif()
        if(_baseline_args)
          set(_vs "${_name}.vs_baseline")
          add_test(NAME "${_vs}"
                   COMMAND "$<TARGET_FILE:PendulumCosim::cosim>" run "${file}" --out "${_out}.vs_baseline"
                           --junit "${_out}.vs_baseline/${_stem}.junit.xml" --quiet ${_baseline_args} ${CST_ARGS}
                   WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
          set(_vs_labels ${CST_LABELS} baseline)
          _cosim_scenario_test_properties("${_vs}" "${_vs_labels}")
        endif()
      endif()
      math(EXPR _count "${_count} + 1")
    endforeach()
  endforeach()
  if(_count EQUAL 0)
    message(WARNING "cosim_add_scenario_tests: no *.yaml scenario files in ${_dirs}")
  endif()
endfunction()
