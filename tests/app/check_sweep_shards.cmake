# A sweep run whole and as 2 shards merged with `cosim merge`: the same JSON
# and JUnit byte for byte (each in its own directory with the same relative
# --out, so the paths in the reports agree).
#   cmake -DCOSIM=... -DSCENARIO=... -DOUT=... [-DEXPECT_IN_JSON=text] -P check_sweep_shards.cmake
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}/whole" "${OUT}/sharded")
function(cosim dir)
  execute_process(COMMAND "${COSIM}" ${ARGN} WORKING_DIRECTORY "${dir}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cosim ${ARGN} exited ${rc}:\n${out}${err}")
  endif()
endfunction()
cosim("${OUT}/whole" run "${SCENARIO}" --out out --quiet)
cosim("${OUT}/sharded" run "${SCENARIO}" --out shards/1 --shard 1/2 --quiet)
cosim("${OUT}/sharded" run "${SCENARIO}" --out shards/2 --shard 2/2 --quiet)
cosim("${OUT}/sharded" merge shards/1 shards/2 --out out)
get_filename_component(stem "${SCENARIO}" NAME_WE)
foreach(f "${stem}.json" "${stem}.junit.xml")
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUT}/whole/out/${f}" "${OUT}/sharded/out/${f}"
                  RESULT_VARIABLE differ)
  if(differ)
    message(FATAL_ERROR "${f} differs between the whole and the merged sweep")
  endif()
  message("identical: ${f}")
endforeach()
if(DEFINED EXPECT_IN_JSON)
  file(READ "${OUT}/sharded/out/${stem}.json" json)
  string(FIND "${json}" "${EXPECT_IN_JSON}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the merged JSON does not contain: ${EXPECT_IN_JSON}")
  endif()
endif()
