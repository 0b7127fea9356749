# Runs one command line (COMMAND, a list) and checks its exit code
# (EXPECT_RC), a text it must print (EXPECT_OUTPUT) and more (EXPECT_ALSO, a
# list), and optionally a file it must write (EXPECT_FILE).
set(_command ${COMMAND})
include("${CMAKE_CURRENT_LIST_DIR}/../app/expect_exit.cmake")
run_and_expect_exit("${COMMAND}")
foreach(text IN LISTS EXPECT_ALSO)
  string(FIND "${out}${err}" "${text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the output does not contain: ${text}")
  endif()
endforeach()
foreach(file IN LISTS EXPECT_FILE)
  if(NOT EXISTS "${file}")
    message(FATAL_ERROR "no file ${file}")
  endif()
endforeach()
