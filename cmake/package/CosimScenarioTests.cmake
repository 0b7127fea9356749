# cosim_add_scenario_tests(<dir>... [LABELS <label>...] [TIMEOUT <seconds>]
#                          [FIRMWARE_DIR <dir>] [PREFIX <name prefix>] [ARGS <cosim run args>...])
#
# Registers every scenario file (*.yaml) directly in each <dir> as one CTest
# test, named <PREFIX><file stem> (PREFIX default "cosim."), that runs
#   cosim run <file> --out <build>/cosim/<stem> --junit <build>/cosim/<stem>/<stem>.junit.xml --quiet [ARGS]
# in the current binary directory's cosim/ folder. A test passes on exit 0;
# an expectation that fails (1), invalid input (2) and a broken firmware run
# (3) fail it. FIRMWARE_DIR sets ${COSIM_FIRMWARE_DIR} for the scenarios'
# `firmware:` paths (default: the installed paper firmware's directory).
# LABELS and TIMEOUT (default 600 s) become the tests' properties. New files
# in <dir> are picked up at the next build (CONFIGURE_DEPENDS).
#
# Needs the PendulumCosim::cosim target (find_package(PendulumCosim)).
function(cosim_add_scenario_tests)
  cmake_parse_arguments(CST "" "TIMEOUT;FIRMWARE_DIR;PREFIX" "LABELS;ARGS" ${ARGN})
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
      set_tests_properties("${_name}" PROPERTIES TIMEOUT "${CST_TIMEOUT}")
      if(CST_LABELS)
        set_tests_properties("${_name}" PROPERTIES LABELS "${CST_LABELS}")
      endif()
      if(DEFINED CST_FIRMWARE_DIR)
        get_filename_component(_fw "${CST_FIRMWARE_DIR}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
        set_tests_properties("${_name}" PROPERTIES ENVIRONMENT "COSIM_FIRMWARE_DIR=${_fw}")
      endif()
      math(EXPR _count "${_count} + 1")
    endforeach()
  endforeach()
  if(_count EQUAL 0)
    message(WARNING "cosim_add_scenario_tests: no *.yaml scenario files in ${_dirs}")
  endif()
endfunction()
