# `cosim run --animate` (issue 19): the MP4 has the frames and the duration
# the run's length, the frame rate and the speed give (frames = round(T fps /
# speed) + 1, from t = 0 through the last sample; duration = frames / fps),
# as ffprobe counts them; and animating leaves the run's own outputs (CSV,
# JSON, JUnit) byte-identical to a run without it. The same run animated
# twice gives the same MP4 bytes. Prints "SKIP: no ffprobe" without ffprobe.
#   cmake -DCOSIM=... -DSCENARIO=... -DOUT=... -DSPEED=2 -DFPS=25
#         -DEXPECT_FRAMES=26 -DEXPECT_DURATION_MS=1040 -P check_animation.cmake
find_program(FFPROBE ffprobe)
if(NOT FFPROBE)
  message("SKIP: no ffprobe (Debian: ffmpeg) to count the MP4's frames")
  return()
endif()
get_filename_component(stem "${SCENARIO}" NAME_WE)
file(REMOVE_RECURSE "${OUT}")
foreach(pass plain animated again)
  set(args)
  if(NOT pass STREQUAL "plain")
    set(args --animate --animate-speed ${SPEED} --animate-fps ${FPS})
  endif()
  execute_process(COMMAND "${COSIM}" run "${SCENARIO}" --out "${OUT}/run" --quiet ${args}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${pass}: ${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the ${pass} run exited ${rc}")
  endif()
  file(COPY "${OUT}/run/" DESTINATION "${OUT}/${pass}")
  file(REMOVE_RECURSE "${OUT}/run")
endforeach()

foreach(f ${stem}.csv ${stem}.json ${stem}.junit.xml)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUT}/plain/${f}" "${OUT}/animated/${f}" RESULT_VARIABLE differ)
  if(differ)
    message(FATAL_ERROR "${f} differs between the run with --animate and the one without")
  endif()
endforeach()
foreach(f ${stem}.mp4 ${stem}.animation.json)
  if(NOT EXISTS "${OUT}/animated/${f}")
    message(FATAL_ERROR "no ${f} after --animate")
  endif()
  if(EXISTS "${OUT}/plain/${f}")
    message(FATAL_ERROR "${f} written without --animate")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUT}/animated/${f}" "${OUT}/again/${f}" RESULT_VARIABLE differ)
  if(differ)
    message(FATAL_ERROR "${f} differs between two animations of the same run")
  endif()
endforeach()

execute_process(COMMAND "${FFPROBE}" -v error -count_frames -select_streams v:0
                        -show_entries stream=nb_read_frames,duration,avg_frame_rate -of default=noprint_wrappers=1
                        "${OUT}/animated/${stem}.mp4"
                RESULT_VARIABLE rc OUTPUT_VARIABLE probe ERROR_VARIABLE err)
message("ffprobe: ${probe}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ffprobe exited ${rc}")
endif()
string(REGEX MATCH "nb_read_frames=([0-9]+)" _ "${probe}")
set(frames "${CMAKE_MATCH_1}")
string(REGEX MATCH "duration=([0-9]+)\\.([0-9][0-9][0-9])" _ "${probe}")
math(EXPR duration_ms "${CMAKE_MATCH_1} * 1000 + 1${CMAKE_MATCH_2} - 1000")
if(NOT frames EQUAL EXPECT_FRAMES)
  message(FATAL_ERROR "the MP4 has ${frames} frames, expected ${EXPECT_FRAMES}")
endif()
math(EXPR off "${duration_ms} - ${EXPECT_DURATION_MS}")
if(off LESS -1 OR off GREATER 1)
  message(FATAL_ERROR "the MP4 lasts ${duration_ms} ms, expected ${EXPECT_DURATION_MS} ms")
endif()
string(REGEX MATCH "avg_frame_rate=([0-9]+)/1" _ "${probe}")
if(NOT CMAKE_MATCH_1 EQUAL FPS)
  message(FATAL_ERROR "the MP4 runs at ${CMAKE_MATCH_1} fps, expected ${FPS}")
endif()
message("${frames} frames, ${duration_ms} ms at ${FPS} fps: as the run's length implies")
