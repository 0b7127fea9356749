# Runs `cosim run` twice into one --out: first with ARGS1 (e.g. --vcd), then
# with ARGS2; what only the first wrote (STALE: file names in OUT) must be
# gone after the second, as must a .partial a killed run left, while FRESH
# (written by both) is there.
#   cmake -DCOSIM=... -DSCENARIO=... -DOUT=... "-DARGS1=..." "-DARGS2=..." "-DSTALE=a;b" -DFRESH=c -P check_stale.cmake
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND "${COSIM}" run "${SCENARIO}" --out "${OUT}" --quiet ${ARGS1} RESULT_VARIABLE rc1 OUTPUT_QUIET ERROR_QUIET)
foreach(name IN LISTS STALE)
  if(NOT EXISTS "${OUT}/${name}")
    message(FATAL_ERROR "the first run (exit ${rc1}) wrote no ${name}")
  endif()
endforeach()
file(WRITE "${OUT}/${FRESH}.partial" "a cut row,1,2")
execute_process(COMMAND "${COSIM}" run "${SCENARIO}" --out "${OUT}" --quiet ${ARGS2} RESULT_VARIABLE rc2 OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
foreach(name IN LISTS STALE ITEMS "${FRESH}.partial")
  if(EXISTS "${OUT}/${name}")
    message(FATAL_ERROR "${name} from the first run is still in ${OUT} (second run exit ${rc2})")
  endif()
endforeach()
if(NOT EXISTS "${OUT}/${FRESH}")
  message(FATAL_ERROR "the second run (exit ${rc2}) wrote no ${FRESH}")
endif()
