# Runs `cosim run` as a CI system would and checks its contract: the exit
# code, and text that must appear in stdout+stderr or in an output file.
#   cmake -DCOSIM=... -DSCENARIO=... -DOUT=... -DEXPECT_RC=N
#         [-DARGS="--duration;2"] [-DEXPECT_OUTPUT=text] [-DEXPECT_FILE=path -DEXPECT_IN_FILE=text]
#         [-DEXPECT_NO_FILE=path] [-DENV="NAME=value;..."] -P check_run.cmake
file(REMOVE_RECURSE "${OUT}")
set(_command "${COSIM}" run "${SCENARIO}" --out "${OUT}" --quiet ${ARGS})
if(ENV)
  set(_command ${CMAKE_COMMAND} -E env ${ENV} ${_command})
endif()
include("${CMAKE_CURRENT_LIST_DIR}/expect_exit.cmake")
run_and_expect_exit("cosim run")
if(DEFINED EXPECT_FILE)
  if(NOT EXISTS "${EXPECT_FILE}")
    message(FATAL_ERROR "no file ${EXPECT_FILE}")
  endif()
  if(DEFINED EXPECT_IN_FILE)
    file(READ "${EXPECT_FILE}" text)
    string(FIND "${text}" "${EXPECT_IN_FILE}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${EXPECT_FILE} does not contain: ${EXPECT_IN_FILE}")
    endif()
  endif()
endif()
if(DEFINED EXPECT_NO_FILE AND EXISTS "${EXPECT_NO_FILE}")
  message(FATAL_ERROR "${EXPECT_NO_FILE} exists, expected none")
endif()
