# Runs any cosim command line and checks its exit code and message: the
# invalid-input contract of every subcommand (exit 2, one line naming the
# file and the value). Optionally prepares bad input first.
#   cmake -DCOMMAND="cosim;run;..." -DEXPECT_RC=N [-DEXPECT_OUTPUT=text] [-DEXPECT_FILES="a;b"]
#         [-DEXPECT_NO_FILE=path] [-DCLEAN=dir] [-DENV="NAME=value;..."] [-DLIMITS="-f;16"]
#         [-DTRUNCATE="from;to;bytes"] [-DMAKE_FILE=path] [-DHUGE_SCENARIO="path;head file;MiB"]
#         [-DTIMEOUT=s] -P check_command.cmake
# ctest passes "a\;b": make those lists.
foreach(_list TRUNCATE EXPECT_FILES HUGE_SCENARIO)
  string(REPLACE "\\;" ";" ${_list} "${${_list}}")
endforeach()
if(CLEAN)
  file(REMOVE_RECURSE "${CLEAN}")
  file(MAKE_DIRECTORY "${CLEAN}")
endif()
if(TRUNCATE)  # the first `bytes` of a file: an ELF cut short
  list(GET TRUNCATE 0 _from)
  list(GET TRUNCATE 1 _to)
  list(GET TRUNCATE 2 _bytes)
  execute_process(COMMAND head -c ${_bytes} "${_from}" OUTPUT_FILE "${_to}" RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "cannot truncate ${_from}")
  endif()
endif()
if(MAKE_FILE)  # a regular file where a directory is wanted
  file(WRITE "${MAKE_FILE}" "a regular file\n")
endif()
if(HUGE_SCENARIO)  # a valid head, then an expectation list of about `MiB` MB
  list(GET HUGE_SCENARIO 0 _path)
  list(GET HUGE_SCENARIO 1 _head)
  list(GET HUGE_SCENARIO 2 _mib)
  file(READ "${_head}" _text)
  set(_list "  - {name: one of very many expectations, outcome: completed}\n")  # 62 bytes
  foreach(i RANGE 1 14)  # 62 B * 2^14: about 1 MB
    string(APPEND _list "${_list}")
  endforeach()
  file(WRITE "${_path}" "${_text}expect:\n")
  foreach(i RANGE 1 ${_mib})
    file(APPEND "${_path}" "${_list}")
  endforeach()
endif()
set(_command ${COMMAND})
if(LIMITS)
  set(_command sh "${CMAKE_CURRENT_LIST_DIR}/limited.sh" ${LIMITS} -- ${_command})
endif()
if(ENV)
  set(_command ${CMAKE_COMMAND} -E env ${ENV} ${_command})
endif()
if(NOT TIMEOUT)
  set(TIMEOUT 300)
endif()
string(TIMESTAMP _start "%s")
include("${CMAKE_CURRENT_LIST_DIR}/expect_exit.cmake")
run_and_expect_exit("the command")
foreach(f IN LISTS EXPECT_FILES)
  if(NOT EXISTS "${f}")
    message(FATAL_ERROR "no file ${f}")
  endif()
endforeach()
if(DEFINED EXPECT_NO_FILE AND EXISTS "${EXPECT_NO_FILE}")
  message(FATAL_ERROR "${EXPECT_NO_FILE} exists, expected none")
endif()
