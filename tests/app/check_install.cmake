# `cmake --install` into a fresh prefix, then the installed cosim, found on
# PATH, runs a scenario from outside the source and build trees: what another
# project's CI does.
#   cmake -DBUILD_DIR=... -DPREFIX=... -DSCENARIO=... -P check_install.cmake
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${PREFIX}"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install exited ${rc}")
endif()
foreach(f bin/cosim share/pendulum-cosim/plot_run.py share/pendulum-cosim/animate_run.py share/pendulum-cosim/rigs/table1.yaml
          share/pendulum-cosim/rigs/rig.yaml share/pendulum-cosim/rigs/fig12_heavy.yaml)
  if(NOT EXISTS "${PREFIX}/${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
# The installed rig files are what the installed cosim describes.
execute_process(COMMAND "${PREFIX}/bin/cosim" describe "${PREFIX}/share/pendulum-cosim/rigs/rig.yaml"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "effective_cart_mass +1\\.8009 kg")
  message(FATAL_ERROR "cosim describe of the installed rig.yaml exited ${rc}:\n${out}${err}")
endif()
# A scenario of "another project": copied next to nothing of ours.
file(MAKE_DIRECTORY "${PREFIX}/project")
configure_file("${SCENARIO}" "${PREFIX}/project/scenario.yaml" COPYONLY)
execute_process(COMMAND ${CMAKE_COMMAND} -E env "PATH=${PREFIX}/bin:$ENV{PATH}" --unset=COSIM_FIRMWARE_DIR
                        cosim run scenario.yaml --out out --quiet
                WORKING_DIRECTORY "${PREFIX}/project" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed cosim exited ${rc}")
endif()
foreach(f out/scenario.csv out/scenario.junit.xml out/scenario.json)
  if(NOT EXISTS "${PREFIX}/project/${f}")
    message(FATAL_ERROR "the installed cosim did not write ${f}")
  endif()
endforeach()
